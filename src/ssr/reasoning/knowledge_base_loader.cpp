// SPDX-License-Identifier: Apache-2.0
// Reading the knowledge base's YAML files (docs/reasoning.md, "The knowledge base"): the file
// format, its checks and error messages, and KnowledgeBase::from_files. The queries are in
// knowledge_base.cpp.
#include "ssr/reasoning/knowledge_base.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>

#include "ssr/core/config.hpp"
#include "ssr/core/error.hpp"
#include "ssr/reasoning/text_normalize.hpp"

namespace ssr::reasoning {

namespace {

const std::set<std::string> kTopLevelKeys = {"about",   "rooms",       "objects",   "coupling",
                                             "intents", "meaningless", "confusable", "modifiers",
                                             "adjacency", "areas", "sizes", "counted_rooms",
                                             "counted_connections"};
// A room larger than a hectare is a typo, not a room type.
constexpr double kMaxRoomArea = 10000.0;
// A piece of furniture longer than this is a typo in centimetres, not a size in metres.
constexpr double kMaxObjectSide = 20.0;
const std::set<std::string> kSizeKeys = {"length", "width", "height", "source"};
const std::set<std::string> kObjectKeys = {"rooms", "synonyms", "plurals", "note"};

struct Located {
  std::string file;
  YAML::Node node;
};

std::string at(const std::string& file, const YAML::Node& node) {
  const auto mark = node.Mark();
  if (mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1);
}

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& message) {
  throw Error(at(file, node) + ": " + message);
}

bool is_snake_case(const std::string& s) {
  if (s.empty() || !(std::islower(static_cast<unsigned char>(s[0])) != 0)) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) != 0 || std::isdigit(static_cast<unsigned char>(c)) != 0 ||
           c == '_';
  });
}

std::string scalar(const std::string& file, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) fail(file, node, field + ": expected a string");
  return node.Scalar();
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const auto close = closest_matches(word, candidates, 1);
  return close.empty() ? "" : " (did you mean " + close.front() + "?)";
}

std::string fnv1a_hex(const std::vector<KnowledgeBase::SourceFile>& files) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&](std::string_view s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 1099511628211ULL;
    }
    h ^= 0xff;
    h *= 1099511628211ULL;
  };
  for (const auto& f : files) {
    mix(f.name);
    mix(f.text);
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

// Builds a KnowledgeBase in passes: rooms, objects (+ names), meaningless labels, intents, coupling.
class KnowledgeBaseLoader {
 public:
  explicit KnowledgeBaseLoader(const std::vector<KnowledgeBase::SourceFile>& files) {
    if (files.empty()) throw Error("knowledge base: no files to load");
    for (const auto& f : files) split(f);
    for (const auto& r : rooms_) load_rooms(r);
    for (const auto& o : objects_) load_objects(o);
    add_generated_plurals();
    for (const auto& m : meaningless_) load_meaningless(m);
    for (const auto& i : intents_) load_intents(i);
    for (const auto& m : modifiers_) load_modifiers(m);
    kb_.coupling_.assign(kb_.categories_.size() * kb_.categories_.size(), 0.0);
    for (const auto& c : coupling_) load_coupling(c);
    for (const auto& c : confusable_) load_confusable(c);
    kb_.adjacency_.assign(kb_.rooms_.size() * kb_.rooms_.size(), 0.0);
    for (const auto& a : adjacency_) load_adjacency(a);
    kb_.areas_.assign(kb_.rooms_.size(), std::nullopt);
    for (const auto& a : areas_) load_areas(a);
    kb_.sizes_.assign(kb_.categories_.size(), std::nullopt);
    for (const auto& z : sizes_) load_sizes(z);
    kb_.counted_rooms_.assign(kb_.rooms_.size(), std::nullopt);
    for (const auto& c : counted_rooms_) load_counted_rooms(c);
    kb_.counted_connections_.assign(kb_.rooms_.size() * kb_.rooms_.size(), 0.0);
    for (const auto& c : counted_connections_) load_counted_connections(c);
    if (kb_.rooms_.empty()) throw Error("knowledge base: no room types defined (key `rooms`)");
    if (kb_.categories_.empty()) throw Error("knowledge base: no object categories defined (key `objects`)");
    kb_.version_ = fnv1a_hex(files);
  }
  KnowledgeBase take() { return std::move(kb_); }

 private:
  void split(const KnowledgeBase::SourceFile& f) {
    const YAML::Node root = load_yaml_text(f.text, f.name);
    if (!root.IsMap()) throw Error(f.name + ": expected a mapping at the top level");
    bool has_about = false;
    for (const auto& kv : root) {
      const std::string key = scalar(f.name, kv.first, "top-level key");
      if (!kTopLevelKeys.count(key))
        fail(f.name, kv.first, "unknown key `" + key + "`" +
                                   did_you_mean(key, {kTopLevelKeys.begin(), kTopLevelKeys.end()}));
      if (key == "about") has_about = kv.second.IsScalar() && !kv.second.Scalar().empty();
      if (key == "rooms") rooms_.push_back({f.name, kv.second});
      if (key == "objects") objects_.push_back({f.name, kv.second});
      if (key == "coupling") coupling_.push_back({f.name, kv.second});
      if (key == "intents") intents_.push_back({f.name, kv.second});
      if (key == "meaningless") meaningless_.push_back({f.name, kv.second});
      if (key == "confusable") confusable_.push_back({f.name, kv.second});
      if (key == "modifiers") modifiers_.push_back({f.name, kv.second});
      if (key == "adjacency") adjacency_.push_back({f.name, kv.second});
      if (key == "areas") areas_.push_back({f.name, kv.second});
      if (key == "sizes") sizes_.push_back({f.name, kv.second});
      if (key == "counted_rooms") counted_rooms_.push_back({f.name, kv.second});
      if (key == "counted_connections") counted_connections_.push_back({f.name, kv.second});
    }
    if (!has_about) throw Error(f.name + ": missing `about:` (say how this knowledge was made)");
  }

  void load_rooms(const Located& l) {
    if (!l.node.IsMap()) fail(l.file, l.node, "rooms: expected a mapping room_type -> description");
    for (const auto& kv : l.node) {
      const std::string name = scalar(l.file, kv.first, "rooms");
      if (!is_snake_case(name)) fail(l.file, kv.first, "rooms." + name + ": room types are lower_snake_case");
      if (std::find(kb_.rooms_.begin(), kb_.rooms_.end(), name) != kb_.rooms_.end())
        fail(l.file, kv.first, "rooms." + name + ": defined twice");
      kb_.rooms_.push_back(name);
    }
  }

  void load_objects(const Located& l) {
    if (!l.node.IsMap()) fail(l.file, l.node, "objects: expected a mapping category -> {rooms, synonyms}");
    for (const auto& kv : l.node) {
      const std::string name = scalar(l.file, kv.first, "objects");
      const std::string field = "objects." + name;
      if (!is_snake_case(name)) fail(l.file, kv.first, field + ": categories are lower_snake_case");
      if (kb_.category_by_name_.count(name)) fail(l.file, kv.first, field + ": defined twice");
      const YAML::Node& body = kv.second;
      if (!body.IsMap()) fail(l.file, body, field + ": expected a mapping with `rooms`");
      for (const auto& k : body) {
        const std::string key = scalar(l.file, k.first, field);
        if (!kObjectKeys.count(key))
          fail(l.file, k.first, field + ": unknown key `" + key + "`" +
                                    did_you_mean(key, {kObjectKeys.begin(), kObjectKeys.end()}));
      }
      ObjectCategory cat;
      cat.name = name;
      cat.room_probability = read_distribution(l.file, body["rooms"], field + ".rooms", body);
      const std::size_t index = kb_.categories_.size();
      kb_.category_by_name_[name] = index;
      add_explicit_phrase(l.file, kv.first, field, name, index);
      for (const char* list : {"synonyms", "plurals"}) {
        if (!body[list]) continue;
        if (!body[list].IsSequence()) fail(l.file, body[list], field + "." + list + ": expected a list");
        for (const auto& s : body[list]) {
          const std::string text = scalar(l.file, s, field + "." + list);
          add_explicit_phrase(l.file, s, field + "." + list, text, index);
          if (std::string(list) == "synonyms") cat.synonyms.push_back(text);
        }
      }
      kb_.categories_.push_back(std::move(cat));
    }
  }

  // The index of room type `name`; else fails at `node` with `unknown` and a "did you mean".
  std::size_t room_index(const std::string& file, const YAML::Node& node, const std::string& name,
                         const std::string& unknown) const {
    const auto it = std::find(kb_.rooms_.begin(), kb_.rooms_.end(), name);
    if (it == kb_.rooms_.end()) fail(file, node, unknown + did_you_mean(name, kb_.rooms_));
    return static_cast<std::size_t>(it - kb_.rooms_.begin());
  }

  std::vector<double> read_distribution(const std::string& file, const YAML::Node& node, const std::string& field,
                                        const YAML::Node& parent) {
    if (!node) fail(file, parent, field + ": missing (P(room | object) over room types)");
    if (!node.IsMap() || node.size() == 0) fail(file, node, field + ": expected a mapping room_type -> probability");
    std::vector<double> p(kb_.rooms_.size(), 0.0);
    double sum = 0;
    for (const auto& kv : node) {
      const std::string room = scalar(file, kv.first, field);
      const std::size_t r = room_index(file, kv.first, room, field + "." + room + ": unknown room type");
      double v = 0;
      try {
        v = kv.second.as<double>();
      } catch (const YAML::Exception&) {
        fail(file, kv.second, field + "." + room + ": expected a probability");
      }
      if (!std::isfinite(v) || v < 0 || v > 1)
        fail(file, kv.second, field + "." + room + ": probability must be in [0, 1], got " + kv.second.Scalar());
      p[r] = v;
      sum += v;
    }
    if (std::abs(sum - 1.0) > KnowledgeBase::kSumTolerance) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3f", sum);
      fail(file, node, field + ": probabilities sum to " + std::string(buf) + ", expected 1 (within " +
                           std::to_string(KnowledgeBase::kSumTolerance).substr(0, 4) + ")");
    }
    for (auto& v : p) v /= sum;
    return p;
  }

  void add_explicit_phrase(const std::string& file, const YAML::Node& node, const std::string& field,
                           const std::string& text, std::size_t index) {
    const std::string phrase = normalize_phrase(text);
    if (phrase.empty()) fail(file, node, field + ": \"" + text + "\" has no words");
    const auto [it, inserted] = kb_.object_phrase_.emplace(phrase, index);
    if (!inserted && it->second != index)
      fail(file, node, field + ": \"" + text + "\" already names " + category_name(it->second));
    explicit_.insert(phrase);
    note_length(phrase);
  }

  // Regular plurals of every name; an explicit name always wins, and a plural two categories
  // would generate (e.g. "glasses") is left out rather than guessed.
  void add_generated_plurals() {
    std::map<std::string, std::set<std::size_t>> generated;
    for (const auto& [phrase, index] : kb_.object_phrase_)
      for (const auto& p : plural_forms(phrase)) generated[p].insert(index);
    for (const auto& [phrase, owners] : generated) {
      if (explicit_.count(phrase) || owners.size() != 1) continue;
      kb_.object_phrase_.emplace(phrase, *owners.begin());
      note_length(phrase);
    }
  }

  void load_meaningless(const Located& l) {
    if (!l.node.IsSequence()) fail(l.file, l.node, "meaningless: expected a list of labels");
    for (const auto& s : l.node) {
      const std::string text = scalar(l.file, s, "meaningless");
      const std::string phrase = normalize_phrase(text);
      if (phrase.empty()) fail(l.file, s, "meaningless: \"" + text + "\" has no words");
      if (const auto it = kb_.object_phrase_.find(phrase); it != kb_.object_phrase_.end() && explicit_.count(phrase))
        fail(l.file, s, "meaningless: \"" + text + "\" is also a name of " + category_name(it->second));
      kb_.meaningless_.insert(phrase);
      for (const auto& p : plural_forms(phrase))
        if (!kb_.object_phrase_.count(p)) kb_.meaningless_.insert(p);
    }
    // A generated plural that is also meaningless is dropped from the object names.
    for (const auto& m : kb_.meaningless_) kb_.object_phrase_.erase(m);
  }

  void load_intents(const Located& l) {
    if (!l.node.IsMap()) fail(l.file, l.node, "intents: expected a mapping category -> [phrases]");
    for (const auto& kv : l.node) {
      const std::string name = scalar(l.file, kv.first, "intents");
      const auto cat = kb_.category_by_name_.find(name);
      if (cat == kb_.category_by_name_.end())
        fail(l.file, kv.first, "intents." + name + ": unknown category" + did_you_mean(name, names()));
      if (!kv.second.IsSequence()) fail(l.file, kv.second, "intents." + name + ": expected a list of phrases");
      for (const auto& s : kv.second) {
        const std::string text = scalar(l.file, s, "intents." + name);
        const std::string phrase = normalize_phrase(text);
        if (phrase.empty()) fail(l.file, s, "intents." + name + ": \"" + text + "\" has no words");
        if (const auto it = kb_.object_phrase_.find(phrase); it != kb_.object_phrase_.end())
          fail(l.file, s, "intents." + name + ": \"" + text + "\" is an object name of " + category_name(it->second));
        const auto [it, inserted] = kb_.intent_phrase_.emplace(phrase, cat->second);
        if (!inserted && it->second != cat->second)
          fail(l.file, s, "intents." + name + ": \"" + text + "\" is already an intent of " + category_name(it->second));
        note_length(phrase);
      }
    }
  }

  // What one list of symmetric [a, b, value] facts is made of (coupling, adjacency).
  struct PairFacts {
    std::string key;    ///< "coupling"
    std::string names;  ///< "category"
    std::string range;  ///< "[-1, 1] and non-zero"
    bool (*valid)(double);
    bool allow_self;
    bool symmetric = true;  ///< [a, b] is also [b, a] (coupling, adjacency; not confusable)
  };

  // The facts of `l` into the dense symmetric matrix `out` (n x n); `index` finds a name or fails.
  // `listed`, if given, gets every (a, b) in the order written.
  template <typename Index>
  void load_pairs(const Located& l, const PairFacts& f, std::size_t n, std::vector<double>& out, Index index,
                  std::vector<std::pair<std::size_t, std::size_t>>* listed = nullptr) {
    const std::string shape = "[" + f.names + ", " + f.names + ", value]";
    if (!l.node.IsSequence()) fail(l.file, l.node, f.key + ": expected a list of " + shape);
    for (const auto& entry : l.node) {
      if (!entry.IsSequence() || entry.size() != 3)
        fail(l.file, entry, f.key + ": each entry is " + shape + ", value in " + f.range);
      std::size_t ids[2];
      std::string pair;
      for (std::size_t k = 0; k < 2; ++k) {
        const std::string name = scalar(l.file, entry[k], f.key);
        ids[k] = index(entry[k], name);
        pair += (k ? "-" : "") + name;
      }
      if (ids[0] == ids[1] && !f.allow_self)
        fail(l.file, entry, f.key + ": " + pair + ": a " + f.names + " is not paired with itself");
      double v = 0;
      try {
        v = entry[2].as<double>();
      } catch (const YAML::Exception&) {
        fail(l.file, entry[2], f.key + ": " + pair + ": expected a number");
      }
      if (!f.valid(v))
        fail(l.file, entry[2], f.key + ": " + pair + ": value must be in " + f.range + ", got " + entry[2].Scalar());
      double& slot = out[ids[0] * n + ids[1]];
      if (slot != 0) fail(l.file, entry, f.key + ": " + pair + ": listed twice");
      slot = v;
      if (f.symmetric) out[ids[1] * n + ids[0]] = v;
      if (listed) listed->emplace_back(ids[0], ids[1]);
    }
  }

  // Finds a category named in `key`'s facts of `l`, or fails naming it.
  auto category_index(const Located& l, const std::string& key) {
    return [this, &l, key](const YAML::Node& node, const std::string& name) {
      const auto it = kb_.category_by_name_.find(name);
      if (it == kb_.category_by_name_.end())
        fail(l.file, node, key + ": unknown category \"" + name + "\"" + did_you_mean(name, names()));
      return it->second;
    };
  }

  void load_coupling(const Located& l) {
    const PairFacts facts{"coupling", "category", "[-1, 1] and non-zero",
                          [](double v) { return std::isfinite(v) && v >= -1 && v <= 1 && v != 0; }, false};
    load_pairs(l, facts, kb_.categories_.size(), kb_.coupling_, category_index(l, "coupling"));
  }

  // [look-alike, target, rate]: directed (a stool is taken for a chair more often than the
  // reverse), so the pairs are read into a matrix of their own and only its [a, b] half is kept.
  void load_confusable(const Located& l) {
    const std::size_t n = kb_.categories_.size();
    std::vector<double> rates(n * n, 0.0);
    const PairFacts facts{"confusable", "category", "(0, 1]", [](double v) { return std::isfinite(v) && v > 0 && v <= 1; },
                          false, false};
    std::vector<std::pair<std::size_t, std::size_t>> listed;
    load_pairs(l, facts, n, rates, category_index(l, "confusable"), &listed);
    for (const auto& [look_alike, target] : listed) {
      auto& list = kb_.look_alikes_[target];
      for (const auto& [other, rate] : list) {
        if (other == look_alike) fail(l.file, l.node, "confusable: " + category_name(look_alike) + "-" + category_name(target) + ": listed twice");
      }
      list.emplace_back(look_alike, rates[look_alike * n + target]);
    }
  }

  // Symmetric [room, room, value] facts of `l` into the dense matrix `out` (rooms x rooms).
  void load_room_pairs(const Located& l, const PairFacts& facts, std::vector<double>& out) {
    load_pairs(l, facts, kb_.rooms_.size(), out, [&](const YAML::Node& node, const std::string& name) {
      return room_index(l.file, node, name, facts.key + ": unknown room type \"" + name + "\"");
    });
  }

  // Which room types open onto which (a room type may open onto another of its kind).
  void load_adjacency(const Located& l) {
    load_room_pairs(l, {"adjacency", "room", "(0, 1]", [](double v) { return std::isfinite(v) && v > 0 && v <= 1; }, true},
                    kb_.adjacency_);
  }

  // A mapping room_type -> value of `l` (key `key`, values described as `shape`) into `out`, by
  // room type; `read(value node, "key.room")` checks and converts one value.
  template <typename T, typename Read>
  void load_by_room(const Located& l, const std::string& key, const std::string& shape, std::vector<std::optional<T>>& out,
                    Read read) {
    if (!l.node.IsMap()) fail(l.file, l.node, key + ": expected a mapping room_type -> " + shape);
    for (const auto& kv : l.node) {
      const std::string name = scalar(l.file, kv.first, key);
      auto& value = out[room_index(l.file, kv.first, name, key + ": unknown room type \"" + name + "\"")];
      if (value) fail(l.file, kv.first, key + "." + name + ": listed twice");
      value = read(kv.second, key + "." + name);
    }
  }

  // Rooms of each type counted in annotated homes: room type -> a count >= 0.
  void load_counted_rooms(const Located& l) {
    load_by_room(l, "counted_rooms", "count", kb_.counted_rooms_, [&](const YAML::Node& v, const std::string& field) {
      double count = 0;
      try {
        count = v.as<double>();
      } catch (const YAML::Exception&) {
        fail(l.file, v, field + ": expected a number");
      }
      if (!std::isfinite(count) || count < 0) fail(l.file, v, field + ": must be a finite count >= 0, got " + v.Scalar());
      return count;
    });
  }

  // Connections counted between rooms of two types in annotated homes (a type may connect to its own).
  void load_counted_connections(const Located& l) {
    load_room_pairs(l, {"counted_connections", "room", "(0, inf)", [](double v) { return std::isfinite(v) && v > 0; }, true},
                    kb_.counted_connections_);
  }

  // Typical floor areas: room type -> [small, large] in m², 0 < small < large.
  void load_areas(const Located& l) {
    load_by_room(l, "areas", "[small, large] (m²)", kb_.areas_, [&](const YAML::Node& v, const std::string& field) {
      return typical_range(l.file, v, field, {"m²", kMaxRoomArea, true});
    });
  }

  // Typical dimensions: category -> {length, width, height: [small, large] in m, source}.
  void load_sizes(const Located& l) {
    if (!l.node.IsMap()) fail(l.file, l.node, "sizes: expected a mapping category -> {length, width, height, source}");
    for (const auto& kv : l.node) {
      const std::string name = scalar(l.file, kv.first, "sizes");
      const std::string field = "sizes." + name;
      auto& size = kb_.sizes_[category_index(l, "sizes")(kv.first, name)];
      if (size) fail(l.file, kv.first, field + ": listed twice");
      const YAML::Node& body = kv.second;
      if (!body.IsMap()) fail(l.file, body, field + ": expected a mapping with length, width, height and source");
      for (const auto& k : body) {
        const std::string key = scalar(l.file, k.first, field);
        if (!kSizeKeys.count(key))
          fail(l.file, k.first, field + ": unknown key `" + key + "`" + did_you_mean(key, {kSizeKeys.begin(), kSizeKeys.end()}));
      }
      if (!body["source"] || scalar(l.file, body["source"], field + ".source").empty())
        fail(l.file, body, field + ": missing `source` (say where these dimensions come from)");
      ObjectSize z;
      z.length = size_range(l.file, body, field + ".length", "length");
      z.width = size_range(l.file, body, field + ".width", "width");
      z.height = size_range(l.file, body, field + ".height", "height");
      if (z.width.large > z.length.large) fail(l.file, body, field + ": width is the shorter side, length the longer");
      size = z;
    }
  }
  TypicalRange size_range(const std::string& file, const YAML::Node& body, const std::string& field, const char* key) {
    if (!body[key]) fail(file, body, field + ": missing [small, large] in m");
    return typical_range(file, body[key], field, {"m", kMaxObjectSide, false});
  }

  // What a [small, large] pair may hold: its unit, its largest value, and whether small must be
  // strictly below large.
  struct RangeRule {
    const char* unit;
    double max;
    bool strict;
  };
  TypicalRange typical_range(const std::string& file, const YAML::Node& v, const std::string& field, const RangeRule& rule) {
    const std::string unit = rule.unit;
    if (!v.IsSequence() || v.size() != 2 || !v[0].IsScalar() || !v[1].IsScalar())
      fail(file, v, field + ": expected [small, large] in " + unit);
    TypicalRange r;
    try {
      r.small = v[0].as<double>();
      r.large = v[1].as<double>();
    } catch (const YAML::Exception&) {
      fail(file, v, field + ": expected two numbers [small, large] in " + unit);
    }
    const bool ordered = rule.strict ? r.large > r.small : r.large >= r.small;
    if (!(r.small > 0 && ordered && std::isfinite(r.large) && r.large <= rule.max)) {
      char max[32];
      std::snprintf(max, sizeof max, "%g", rule.max);
      fail(file, v, field + ": need 0 < small " + (rule.strict ? "<" : "<=") + " large <= " + max + " " + unit);
    }
    return r;
  }

  // Words that describe an object without changing what it is ("red", "wooden"): a label made of
  // them and a known name reads as that name. A modifier may not be a name itself.
  void load_modifiers(const Located& l) {
    if (!l.node.IsSequence()) fail(l.file, l.node, "modifiers: expected a list of single words");
    for (const auto& s : l.node) {
      const std::string text = scalar(l.file, s, "modifiers");
      const std::string word = normalize_phrase(text);
      if (word.empty() || word.find(' ') != std::string::npos)
        fail(l.file, s, "modifiers: \"" + text + "\" must be a single word");
      if (const auto it = kb_.object_phrase_.find(word); it != kb_.object_phrase_.end())
        fail(l.file, s, "modifiers: \"" + text + "\" is an object name of " + category_name(it->second));
      kb_.modifiers_.insert(word);
    }
  }

  void note_length(const std::string& phrase) {
    const auto words = static_cast<std::size_t>(std::count(phrase.begin(), phrase.end(), ' ')) + 1;
    kb_.max_phrase_words_ = std::max(kb_.max_phrase_words_, words);
  }
  const std::string& category_name(std::size_t i) const {
    static const std::string pending = "(this category)";
    return i < kb_.categories_.size() ? kb_.categories_[i].name : pending;
  }
  std::vector<std::string> names() const { return kb_.category_names(); }

  KnowledgeBase kb_;
  std::vector<Located> rooms_, objects_, coupling_, intents_, meaningless_, confusable_, modifiers_, adjacency_, areas_,
      counted_rooms_, counted_connections_,
      sizes_;
  std::set<std::string> explicit_;
};

KnowledgeBase KnowledgeBase::from_files(const std::vector<SourceFile>& files) {
  return KnowledgeBaseLoader(files).take();
}

}  // namespace ssr::reasoning
