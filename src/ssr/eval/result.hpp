// SPDX-License-Identifier: Apache-2.0
#pragma once
// The outcome of one planner on one episode: a line of DIR/episodes.jsonl. Self-contained (it
// repeats the episode's fields) so reports, plots and paired comparisons need nothing else.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ssr/eval/metrics.hpp"

namespace ssr::eval {

/// Why an episode ended.
enum class Termination {
  kStopped,     ///< the policy said stop
  kMaxSteps,    ///< the step budget ran out
  kParseError,  ///< the instruction named no known object: the planner never ran
};
const char* to_string(Termination t);
Termination termination_from_string(const std::string& s);  ///< throws ssr::Error

/// Why an episode ended as it did, from ground truth (episode_outcome.hpp defines each class).
/// kUnclassified: a result written before failure classes were recorded.
enum class FailureClass { kSuccess, kWrongObject, kPhantom, kNearMiss, kGaveUp, kBudget, kStuck, kParseError, kUnclassified };
const char* to_string(FailureClass f);
FailureClass failure_class_from_string(const std::string& s);  ///< throws ssr::Error
/// Every class, in the order tables list them.
const std::vector<FailureClass>& all_failure_classes();

/// When the robot first reached a milestone: the step (-1 = never) and its path length then (m).
struct FirstSight {
  int step = -1;
  double path_length = 0;
  bool reached() const { return step >= 0; }
};

/// The ground-truth account of an episode (episode_outcome.hpp): failure class, what the robot
/// stopped at, and when it first found the goal (exploration apart from stopping).
struct EpisodeOutcome {
  FailureClass failure = FailureClass::kUnclassified;
  std::string stopped_at;            ///< true category of what it stopped at ("" = nothing)
  double stopped_at_distance = 0;    ///< m from the final position to it
  FirstSight true_sighting;          ///< first detection of a goal instance with its true label
  FirstSight near_goal;              ///< first time within 2 m (geodesic) of a goal view point
  FirstSight goal_room;              ///< first time inside a room holding a goal instance
};

/// The three milestones of `t` (an EpisodeOutcome or a summary of them) under their keys in result
/// lines and summary.json.
template <typename T>
auto milestones_by_key(T& t) {
  return std::array{std::pair{"first_true_sighting", &t.true_sighting}, std::pair{"first_near_goal", &t.near_goal},
                    std::pair{"first_goal_room", &t.goal_room}};
}

struct EpisodeResult {
  std::string planner;           ///< planner label as given to eval (name, or name@variant)
  std::string episode_id;
  std::string scene;
  std::string goal_category;     ///< what the episode is scored against
  std::string instruction;
  std::string parsed_category;   ///< what the instruction parser made of it ("" on a parse error)
  bool parse_ok = false;         ///< parsed_category == goal_category
  std::uint64_t seed = 0;
  double geodesic_distance = 0;  ///< from the episode file
  Termination termination = Termination::kMaxSteps;
  std::string stop_reason;       ///< the policy's reason text at the last step
  int invalid_commands = 0;      ///< commands with NaN/inf waypoints (robot stayed)
  EpisodeMetrics metrics;
  double wall_s = 0;             ///< wall time of the whole episode (sensors + planner)
  std::map<std::string, std::int64_t> counters;  ///< planner counters (reasoning calls, cache hits, ...)
  EpisodeOutcome outcome;        ///< ground truth, computed by the evaluation only
};

std::string result_to_json_line(const EpisodeResult& r);
/// Throws ssr::Error naming `source` on malformed input, metrics outside the range an episode
/// can produce included (SPL 7, negative steps, ...).
EpisodeResult result_from_json_line(const std::string& line, const std::string& source);

/// Reads DIR/episodes.jsonl. A malformed last line without its '\n' (a run killed mid-write) is
/// dropped and reported through `torn_lines`; a malformed line anywhere else throws.
/// `needs_repair` is set when the file does not end in '\n' (so an append would glue onto it).
std::vector<EpisodeResult> read_results(const std::filesystem::path& path, int* torn_lines = nullptr,
                                        bool* needs_repair = nullptr);

/// Orders results by (episode id, planner): the order every summary and bootstrap is computed
/// in, so they do not depend on --jobs, completion order or resumes.
void sort_canonically(std::vector<EpisodeResult>& results);

/// Key used for resume and merge: "planner\tepisode_id".
std::string result_key(const std::string& planner, const std::string& episode_id);

}  // namespace ssr::eval
