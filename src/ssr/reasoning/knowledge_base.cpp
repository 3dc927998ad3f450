// SPDX-License-Identifier: Apache-2.0
// The knowledge base's queries and where its files come from; reading them is
// knowledge_base_loader.cpp.
#include "ssr/reasoning/knowledge_base.hpp"

#include <algorithm>

#include "ssr/core/config.hpp"
#include "ssr/core/error.hpp"
#include "ssr/core/file_io.hpp"
#include "ssr/reasoning/embedded_data.hpp"
#include "ssr/reasoning/text_normalize.hpp"

namespace ssr::reasoning {

const std::vector<std::pair<std::size_t, double>>& KnowledgeBase::look_alikes(std::size_t target) const {
  static const std::vector<std::pair<std::size_t, double>> none;
  const auto it = look_alikes_.find(target);
  return it == look_alikes_.end() ? none : it->second;
}

KnowledgeBase KnowledgeBase::load_embedded() {
  std::vector<SourceFile> files;
  for (const auto name : embedded_reasoning_data_names()) {
    if (name.substr(0, 10) != "knowledge/" || name.size() < 5 || name.substr(name.size() - 5) != ".yaml") continue;
    files.push_back({std::string(name), std::string(*embedded_reasoning_data(name))});
  }
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  if (files.empty()) throw Error("knowledge base: no data/knowledge/*.yaml compiled into the library (re-run cmake)");
  return from_files(files);
}

KnowledgeBase KnowledgeBase::load_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw Error(dir.string() + ": knowledge directory not found");
  std::vector<SourceFile> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      files.push_back({entry.path().string(), read_file(entry.path())});
  }
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  if (files.empty()) throw Error(dir.string() + ": no *.yaml knowledge files");
  return from_files(files);
}

std::shared_ptr<const KnowledgeBase> KnowledgeBase::embedded() {
  static const std::shared_ptr<const KnowledgeBase> kb = std::make_shared<const KnowledgeBase>(load_embedded());
  return kb;
}

std::vector<std::string> KnowledgeBase::category_names() const {
  std::vector<std::string> out;
  out.reserve(categories_.size());
  for (const auto& c : categories_) out.push_back(c.name);
  return out;
}

std::optional<std::size_t> KnowledgeBase::category_index(std::string_view canonical_name) const {
  const auto it = category_by_name_.find(std::string(canonical_name));
  if (it == category_by_name_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> KnowledgeBase::resolve(std::string_view text) const {
  return resolve_normalized(normalize_phrase(text));
}

std::optional<std::size_t> KnowledgeBase::resolve_normalized(const std::string& phrase) const {
  const auto it = object_phrase_.find(phrase);
  if (it == object_phrase_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> KnowledgeBase::read_label(std::string_view label) const {
  const auto words = normalize_words(label);
  std::size_t first = 0;
  while (first < words.size()) {
    if (const auto c = resolve_normalized(join_words(words, first, words.size()))) return c;
    if (!modifiers_.count(words[first])) return std::nullopt;  // "dog bed" is not a kind of bed
    ++first;
  }
  return std::nullopt;
}

std::optional<std::size_t> KnowledgeBase::resolve_intent(const std::string& phrase) const {
  const auto it = intent_phrase_.find(phrase);
  if (it == intent_phrase_.end()) return std::nullopt;
  return it->second;
}

bool KnowledgeBase::is_meaningless(std::string_view label) const {
  return is_meaningless_normalized(normalize_phrase(label));
}

bool KnowledgeBase::is_meaningless_normalized(const std::string& phrase) const {
  return meaningless_.count(phrase) > 0;
}

namespace {

// Optimal string alignment distance: Levenshtein plus adjacent transpositions ("chiar" -> "chair" is 1).
std::size_t osa_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// Typos tolerated: one edit in short words, two from this length on.
constexpr std::size_t kMinSpellCheckLength = 4;
constexpr std::size_t kTwoEditLength = 7;

}  // namespace

std::vector<std::string> KnowledgeBase::suggestions(std::string_view text, std::size_t max_results) const {
  auto words = normalize_words(text);
  if (words.size() > 1) words.push_back(normalize_phrase(text));  // a whole misspelt label
  std::vector<std::pair<std::size_t, std::string>> scored;  // (distance, category)
  const auto phrases = object_phrases();
  for (const auto& w : words) {
    if (w.size() < kMinSpellCheckLength) continue;
    const std::size_t limit = w.size() >= kTwoEditLength ? 2 : 1;
    for (const auto& p : closest_matches(w, phrases, phrases.size())) {
      const std::size_t d = osa_distance(w, p);
      if (d <= limit) scored.emplace_back(d, categories_[object_phrase_.at(p)].name);
    }
  }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (const auto& [d, name] : scored)
    if (out.size() < max_results && std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  return out;
}

std::vector<std::string> KnowledgeBase::object_phrases() const {
  std::vector<std::string> out;
  out.reserve(object_phrase_.size());
  for (const auto& [p, i] : object_phrase_) out.push_back(p);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ssr::reasoning
