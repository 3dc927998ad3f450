// SPDX-License-Identifier: Apache-2.0
#pragma once
// The `kb` backend's commonsense knowledge (data/knowledge/*.yaml): room types, which open onto
// which and their typical areas, P(room | object) for every object category, the typical sizes of
// furniture, object-object functional coupling, look-alikes a detector confuses with a category,
// names for parsing (synonyms, plurals, multi-word names), modifiers, intent phrases and labels with
// no navigational meaning.
// Loading validates everything and throws ssr::Error "file:line: field: problem"; a loaded
// KnowledgeBase is immutable and safe to share between threads.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace ssr::reasoning {

/// A small and a large example of a quantity, as the files give them: a room type's floor area
/// (key `areas`, m²) or one dimension of an object (key `sizes`, m).
struct TypicalRange {
  double small = 0;
  double large = 0;
};

/// Typical dimensions of an object category (key `sizes`): its footprint's longer side (length) and
/// shorter side (width), and the height of its top above the floor.
struct ObjectSize {
  TypicalRange length, width, height;
};

struct ObjectCategory {
  std::string name;                    ///< canonical lower_snake_case, e.g. "tv_monitor"
  std::vector<double> room_probability;  ///< P(room | object), indexed like KnowledgeBase::rooms(); sums to 1
  std::vector<std::string> synonyms;   ///< as written in the file (normalized forms are indexed)
};

class KnowledgeBase {
 public:
  struct SourceFile {
    std::string name;  ///< for error messages, e.g. "knowledge/objects.yaml"
    std::string text;  ///< YAML
  };

  /// Relative tolerance on a room distribution's sum: within it the distribution is normalised,
  /// outside it the file is rejected (a typo, not rounding).
  static constexpr double kSumTolerance = 0.05;

  /// Builds from YAML documents (merged; each needs an `about:` line saying how it was made).
  static KnowledgeBase from_files(const std::vector<SourceFile>& files);
  /// The knowledge base compiled into the library (data/knowledge/*.yaml).
  static KnowledgeBase load_embedded();
  /// Every *.yaml file in `dir` (sorted by name), for users who extend the knowledge base.
  static KnowledgeBase load_directory(const std::filesystem::path& dir);
  /// The embedded knowledge base, parsed once per process.
  static std::shared_ptr<const KnowledgeBase> embedded();

  const std::vector<std::string>& rooms() const { return rooms_; }
  const std::vector<ObjectCategory>& categories() const { return categories_; }
  std::vector<std::string> category_names() const;

  /// Index of a canonical category name, exactly as spelled in categories().
  std::optional<std::size_t> category_index(std::string_view canonical_name) const;
  /// Category named by a whole label or phrase ("Couches", "tv_monitor", "fire extinguisher").
  std::optional<std::size_t> resolve(std::string_view text) const;
  /// Like resolve() but on an already normalized phrase (normalize_phrase()).
  std::optional<std::size_t> resolve_normalized(const std::string& phrase) const;
  /// Category a detector label stands for: its whole name (a category, synonym or plural), else
  /// that name after leading modifiers ("red pillow" -> pillow, "wooden dining table" -> table).
  /// Any other compound is not its last word: "dog_bed" is unknown unless a category names it.
  std::optional<std::size_t> read_label(std::string_view label) const;
  bool is_modifier(const std::string& word) const { return modifiers_.count(word) > 0; }
  /// Category meant by a normalized intent phrase ("wash my hands" -> sink).
  std::optional<std::size_t> resolve_intent(const std::string& phrase) const;
  bool is_meaningless(std::string_view label) const;
  bool is_meaningless_normalized(const std::string& phrase) const;

  /// Functional coupling in [-1, 1] between two categories (symmetric); 0 when not listed.
  double coupling(std::size_t a, std::size_t b) const { return coupling_[a * categories_.size() + b]; }

  /// Categories a detector often reports as `target` (key `confusable`: a stool for a chair), with
  /// the rate in (0, 1] at which it does; empty when none are listed.
  const std::vector<std::pair<std::size_t, double>>& look_alikes(std::size_t target) const;

  /// How often room type `a` opens onto room type `b` (adjacency facts, symmetric): a weight in
  /// (0, 1], 0 when not listed. Indexed like rooms().
  double room_adjacency(std::size_t a, std::size_t b) const { return adjacency_[a * rooms_.size() + b]; }

  /// Rooms of type `r` counted in annotated homes (key `counted_rooms`); 0 when not listed.
  double counted_rooms(std::size_t r) const { return counted_rooms_[r].value_or(0.0); }
  /// Connections counted between rooms of types `a` and `b` in annotated homes (key
  /// `counted_connections`, symmetric); 0 when not listed.
  double counted_connections(std::size_t a, std::size_t b) const { return counted_connections_[a * rooms_.size() + b]; }

  /// Typical floor area of room type `r` (key `areas`); none for a type the files give no area.
  const std::optional<TypicalRange>& room_area(std::size_t r) const { return areas_[r]; }

  /// Typical dimensions of category `c` (key `sizes`); none for a category the files give no size.
  const std::optional<ObjectSize>& object_size(std::size_t c) const { return sizes_[c]; }

  /// Longest object name or intent phrase, in words (bounds the parser's phrase search).
  std::size_t max_phrase_words() const { return max_phrase_words_; }
  /// Every normalized object name (categories, synonyms, plurals), for "did you mean" suggestions.
  std::vector<std::string> object_phrases() const;
  /// Categories whose names are closest to the words of `text` (typos, at most `max_results`),
  /// for "did you mean" messages. Words shorter than 4 letters are not spell-checked.
  std::vector<std::string> suggestions(std::string_view text, std::size_t max_results = 3) const;
  /// Content hash of the source files: part of every cache key, so editing the KB invalidates it.
  const std::string& version() const { return version_; }

 private:
  friend class KnowledgeBaseLoader;
  std::vector<std::string> rooms_;
  std::vector<ObjectCategory> categories_;
  std::unordered_map<std::string, std::size_t> category_by_name_;
  std::unordered_map<std::string, std::size_t> object_phrase_;  ///< normalized name -> category
  std::unordered_map<std::string, std::size_t> intent_phrase_;  ///< normalized intent -> category
  std::unordered_set<std::string> meaningless_;                 ///< normalized labels
  std::unordered_set<std::string> modifiers_;                   ///< normalized single words
  std::vector<double> adjacency_;                               ///< dense rooms x rooms
  std::vector<std::optional<double>> counted_rooms_;            ///< by room type; none: not listed
  std::vector<double> counted_connections_;                     ///< dense rooms x rooms
  std::vector<std::optional<TypicalRange>> areas_;              ///< by room type
  std::vector<std::optional<ObjectSize>> sizes_;                ///< by category
  std::vector<double> coupling_;                                ///< dense n x n
  std::unordered_map<std::size_t, std::vector<std::pair<std::size_t, double>>> look_alikes_;  ///< by target
  std::size_t max_phrase_words_ = 1;
  std::string version_;
};

}  // namespace ssr::reasoning
