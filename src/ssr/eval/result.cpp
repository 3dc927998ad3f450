// SPDX-License-Identifier: Apache-2.0
#include "ssr/eval/result.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <sstream>

#include "ssr/core/error.hpp"
#include "ssr/core/file_io.hpp"
#include "ssr/core/text_limits.hpp"

namespace ssr::eval {
namespace {

using Json = nlohmann::ordered_json;

// JSON has no infinity: an unreachable end is written as null and read back as +inf.
Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
double number_or_inf(const Json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

// The first metric outside the range an episode can produce, or nullptr.
const char* out_of_range(const EpisodeResult& r) {
  const auto& m = r.metrics;
  const auto unit = [](double v) { return v >= 0.0 && v <= 1.0; };
  const auto length = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!unit(m.spl)) return "spl must be in [0, 1]";
  if (!unit(m.soft_spl)) return "soft_spl must be in [0, 1]";
  if (!(m.dts >= 0.0)) return "dts must be >= 0 (or null)";
  if (!length(m.start_distance) || !length(m.path_length) || !length(r.geodesic_distance)) {
    return "distances must be finite and >= 0";
  }
  if (m.steps < 0 || m.collisions < 0 || r.invalid_commands < 0) return "counts must be >= 0";
  const auto& o = r.outcome;
  if (!length(o.stopped_at_distance)) return "stopped_at_distance must be finite and >= 0";
  for (const FirstSight* sight : {&o.true_sighting, &o.near_goal, &o.goal_room}) {
    if (sight->step < -1 || sight->step > m.steps || !length(sight->path_length)) {
      return "first-sight fields need a step in [0, steps] and a finite path_length >= 0";
    }
  }
  if (!length(r.wall_s) || !length(m.planning_ms.mean) || !length(m.planning_ms.p95) || !length(m.planning_ms.max) ||
      !length(m.llm_wait_ms.mean) || !length(m.llm_wait_ms.p95) || !length(m.llm_wait_ms.max)) {
    return "times must be finite and >= 0";
  }
  return nullptr;
}

}  // namespace

const char* to_string(Termination t) {
  switch (t) {
    case Termination::kStopped: return "stopped";
    case Termination::kMaxSteps: return "max_steps";
    case Termination::kParseError: return "parse_error";
  }
  return "?";
}

Termination termination_from_string(const std::string& s) {
  for (auto t : {Termination::kStopped, Termination::kMaxSteps, Termination::kParseError}) {
    if (s == to_string(t)) return t;
  }
  throw Error("unknown termination '" + s + "' (expected stopped, max_steps or parse_error)");
}

const std::vector<FailureClass>& all_failure_classes() {
  static const std::vector<FailureClass> all{FailureClass::kSuccess, FailureClass::kWrongObject, FailureClass::kPhantom,
                                            FailureClass::kNearMiss,  FailureClass::kGaveUp,      FailureClass::kBudget,
                                            FailureClass::kStuck,     FailureClass::kParseError,  FailureClass::kUnclassified};
  return all;
}

const char* to_string(FailureClass f) {
  switch (f) {
    case FailureClass::kSuccess: return "success";
    case FailureClass::kWrongObject: return "wrong_object";
    case FailureClass::kPhantom: return "phantom";
    case FailureClass::kNearMiss: return "near_miss";
    case FailureClass::kGaveUp: return "gave_up";
    case FailureClass::kBudget: return "budget";
    case FailureClass::kStuck: return "stuck";
    case FailureClass::kParseError: return "parse_error";
    case FailureClass::kUnclassified: return "unclassified";
  }
  return "?";
}

FailureClass failure_class_from_string(const std::string& s) {
  for (const auto f : all_failure_classes()) {
    if (s == to_string(f)) return f;
  }
  throw Error("unknown failure class '" + s + "'");
}

std::string result_key(const std::string& planner, const std::string& episode_id) {
  return planner + "\t" + episode_id;
}

std::string result_to_json_line(const EpisodeResult& r) {
  const auto& m = r.metrics;
  Json j;
  j["planner"] = r.planner;
  j["episode_id"] = r.episode_id;
  j["scene"] = r.scene;
  j["goal_category"] = r.goal_category;
  j["instruction"] = r.instruction;
  j["parsed_category"] = r.parsed_category;
  j["parse_ok"] = r.parse_ok;
  j["seed"] = r.seed;
  j["geodesic_distance"] = r.geodesic_distance;
  j["success"] = m.success;
  j["spl"] = m.spl;
  j["soft_spl"] = m.soft_spl;
  j["dts"] = number_or_null(m.dts);
  j["start_distance"] = m.start_distance;
  j["path_length"] = m.path_length;
  j["steps"] = m.steps;
  j["collisions"] = m.collisions;
  j["invalid_commands"] = r.invalid_commands;
  j["termination"] = to_string(r.termination);
  j["stop_reason"] = r.stop_reason;
  j["planning_ms"] = {{"mean", m.planning_ms.mean}, {"p95", m.planning_ms.p95}, {"max", m.planning_ms.max}};
  j["llm_wait_ms"] = {{"mean", m.llm_wait_ms.mean}, {"p95", m.llm_wait_ms.p95}, {"max", m.llm_wait_ms.max}};
  j["wall_s"] = r.wall_s;
  j["counters"] = r.counters;
  const auto& o = r.outcome;
  j["failure"] = to_string(o.failure);
  j["stopped_at"] = o.stopped_at;
  j["stopped_at_distance"] = o.stopped_at_distance;
  for (const auto& [key, sight] : milestones_by_key(o)) {
    j[key] = sight->reached() ? Json{{"step", sight->step}, {"path_length", sight->path_length}} : Json(nullptr);
  }
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

EpisodeResult result_from_json_line(const std::string& line, const std::string& source) {
  require_bounded_nesting(line, source);
  try {
    const Json j = Json::parse(line);
    EpisodeResult r;
    auto& m = r.metrics;
    r.planner = j.at("planner").get<std::string>();
    r.episode_id = j.at("episode_id").get<std::string>();
    r.scene = j.at("scene").get<std::string>();
    r.goal_category = j.at("goal_category").get<std::string>();
    r.instruction = j.at("instruction").get<std::string>();
    r.parsed_category = j.at("parsed_category").get<std::string>();
    r.parse_ok = j.at("parse_ok").get<bool>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.geodesic_distance = j.at("geodesic_distance").get<double>();
    m.success = j.at("success").get<bool>();
    m.spl = j.at("spl").get<double>();
    m.soft_spl = j.at("soft_spl").get<double>();
    m.dts = number_or_inf(j.at("dts"));
    m.start_distance = j.at("start_distance").get<double>();
    m.path_length = j.at("path_length").get<double>();
    m.steps = j.at("steps").get<int>();
    m.collisions = j.at("collisions").get<int>();
    r.invalid_commands = j.at("invalid_commands").get<int>();
    r.termination = termination_from_string(j.at("termination").get<std::string>());
    r.stop_reason = j.at("stop_reason").get<std::string>();
    m.planning_ms.mean = j.at("planning_ms").at("mean").get<double>();
    m.planning_ms.p95 = j.at("planning_ms").at("p95").get<double>();
    m.planning_ms.max = j.at("planning_ms").at("max").get<double>();
    if (j.contains("llm_wait_ms")) {  // absent in results written before it was recorded: no wait
      m.llm_wait_ms.mean = j.at("llm_wait_ms").at("mean").get<double>();
      m.llm_wait_ms.p95 = j.at("llm_wait_ms").at("p95").get<double>();
      m.llm_wait_ms.max = j.at("llm_wait_ms").at("max").get<double>();
    }
    r.wall_s = j.at("wall_s").get<double>();
    r.counters = j.at("counters").get<std::map<std::string, std::int64_t>>();
    if (j.contains("failure")) {  // absent in results written before failure classes: unclassified
      auto& o = r.outcome;
      o.failure = failure_class_from_string(j.at("failure").get<std::string>());
      o.stopped_at = j.at("stopped_at").get<std::string>();
      o.stopped_at_distance = j.at("stopped_at_distance").get<double>();
      for (const auto& [key, sight] : milestones_by_key(o)) {
        const Json& v = j.at(key);
        if (v.is_null()) continue;
        sight->step = v.at("step").get<int>();
        sight->path_length = v.at("path_length").get<double>();
      }
    }
    if (const char* bad = out_of_range(r)) throw Error(source + ": malformed result line: " + bad);
    return r;
  } catch (const Json::exception& e) {
    throw Error(source + ": malformed result line: " + e.what());
  }
}

void sort_canonically(std::vector<EpisodeResult>& results) {
  std::stable_sort(results.begin(), results.end(), [](const EpisodeResult& a, const EpisodeResult& b) {
    return std::tie(a.episode_id, a.planner) < std::tie(b.episode_id, b.planner);
  });
}

std::vector<EpisodeResult> read_results(const std::filesystem::path& path, int* torn_lines, bool* needs_repair) {
  if (torn_lines) *torn_lines = 0;
  if (needs_repair) *needs_repair = false;
  std::vector<EpisodeResult> out;
  if (!std::filesystem::exists(path)) return out;
  const std::string text = read_file(path);
  // Each record is one write(2) of "line\n"; a kill can only cut the last one short, and then
  // the file does not end in '\n'. A complete record that lost just its '\n' is kept.
  const bool unterminated = !text.empty() && text.back() != '\n';
  if (needs_repair) *needs_repair = unterminated;
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string source = path.string() + ":" + std::to_string(i + 1);
    try {
      out.push_back(result_from_json_line(lines[i], source));
    } catch (const Error&) {
      const bool torn = i + 1 == lines.size() && unterminated;
      if (!torn) throw;
      if (torn_lines) ++*torn_lines;  // a run killed mid-write: that episode simply runs again
    }
  }
  return out;
}

}  // namespace ssr::eval
