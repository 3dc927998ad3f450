// SPDX-License-Identifier: Apache-2.0
#include "params.hpp"

#include <cmath>

#include <utility>

#include "ssr/core/config.hpp"
#include "ssr/core/error.hpp"

namespace ssr::ros2 {
namespace {

/// The parameters of `node_name` in a ROS 2 parameter file: its `ros__parameters` map, merged
/// with the wildcard `/**` one (the node's own win).
void collect(const YAML::Node& file, const std::string& node_name, const std::string& source,
             std::map<std::string, YAML::Node>& out) {
  if (!file.IsMap()) throw Error(source + ": expected a map of node names");
  for (const std::string& key : {std::string("/**"), node_name, "/" + node_name}) {
    const YAML::Node node = file[key];
    if (!node) continue;
    const YAML::Node params = node["ros__parameters"];
    if (!params || !params.IsMap()) throw Error(source + ": " + key + ": expected ros__parameters");
    for (const auto& kv : params) out[kv.first.as<std::string>()] = kv.second;
  }
}

template <class T>
void get(std::map<std::string, YAML::Node>& params, const std::string& name, T& value) {
  const auto it = params.find(name);
  if (it == params.end()) return;
  try {
    value = it->second.as<T>();
  } catch (const YAML::Exception&) {
    throw Error(name + ": wrong type");
  }
  params.erase(it);
}

}  // namespace

Ros2Settings read_ros2_settings(const std::vector<std::string>& files,
                                const std::vector<std::string>& overrides,
                                const std::string& node_name) {
  std::map<std::string, YAML::Node> params;
  for (const std::string& path : files) collect(load_yaml_file(path), node_name, path, params);
  for (const std::string& o : overrides) {
    const auto at = o.find(":=");
    if (at == std::string::npos || at == 0) throw Error("-p " + o + ": expected name:=value");
    try {
      params[o.substr(0, at)] = YAML::Load(o.substr(at + 2));
    } catch (const YAML::Exception& e) {
      throw Error("-p " + o + ": " + e.what());
    }
  }
  const std::string source = files.empty() ? std::string("parameters") : files.back();
  try {
    Ros2Settings r;
    rosio::NodeSettings& s = r.node;
    get(params, "planner", s.planner);
    std::string config;
    std::vector<std::string> set;
    get(params, "config", config);
    get(params, "set", set);
    s.planner_config = rosio::planner_config(s.planner, config, set);
    get(params, "backend", s.reasoning.backend);
    get(params, "llm_url", s.reasoning.llm_url);
    get(params, "llm_model", s.reasoning.llm_model);
    get(params, "world_frame", s.world_frame);
    get(params, "cycle_hz", s.cycle_hz);
    get(params, "lookahead_distance", s.lookahead.distance);
    get(params, "lookahead_tolerance", s.lookahead.tolerance);
    get(params, "class_names", s.class_names);
    get(params, "lidar_range", s.sensor.range);
    get(params, "lidar_fov_deg", s.sensor.horizontal_fov_deg);
    s.sensor.all_around = s.sensor.horizontal_fov_deg >= 360;
    get(params, "camera_range", s.sensor.camera_range);
    get(params, "camera_fov_deg", s.sensor.camera_fov_deg);
    std::vector<double> offset, polygon, centre;
    get(params, "lidar_offset", offset);
    if (!offset.empty()) {
      if (offset.size() != 3) throw Error("lidar_offset: expected [x, y, z] in metres");
      s.lidar_offset = {offset[0], offset[1], offset[2]};
    }
    double radius = 0;
    get(params, "geofence_polygon", polygon);
    get(params, "geofence_radius", radius);
    get(params, "geofence_centre", centre);
    s.geofence = rosio::read_geofence(polygon, radius, centre);
    get(params, "terrain_threshold", s.terrain_threshold);
    long long max_points = static_cast<long long>(s.max_scan_points);
    get(params, "max_scan_points", max_points);
    if (max_points <= 0) throw Error("max_scan_points: must be > 0");
    s.max_scan_points = static_cast<std::size_t>(max_points);
    get(params, "lockstep", s.lockstep);
    get(params, "budget_cycles", r.budget.cycles);
    get(params, "budget_seconds", r.budget.seconds);
    if (r.budget.cycles < 0) throw Error("budget_cycles: must be >= 0");
    if (!(r.budget.seconds >= 0) || !std::isfinite(r.budget.seconds)) throw Error("budget_seconds: must be >= 0");
    std::string scan_qos = "sensor_data";
    get(params, "scan_qos", scan_qos);
    try {
      r.scan_qos = parse_qos(scan_qos);
    } catch (const Error& e) {
      throw Error(std::string("scan_qos: ") + e.what());
    }
    std::string seed;
    get(params, "seed", seed);
    if (!seed.empty()) {
      std::size_t used = 0;
      try {
        r.seed = std::stoull(seed, &used);
      } catch (const std::exception&) {
      }
      if (!r.seed || used != seed.size()) throw Error("seed: expected an unsigned integer");
    }
    Topics& t = r.topics;
    const std::pair<const char*, std::string*> topics[] = {
        {"topics.odometry", &t.odometry},     {"topics.scan", &t.scan},
        {"topics.detections", &t.detections}, {"topics.instruction", &t.instruction},
        {"topics.terrain", &t.terrain},       {"topics.seed", &t.seed},
        {"topics.way_point", &t.way_point},   {"topics.way_pose", &t.way_pose},
        {"topics.path", &t.path},
        {"topics.goal_reached", &t.goal_reached}, {"topics.finish", &t.finish},
        {"topics.runtime", &t.runtime},       {"topics.status", &t.status},
        {"topics.markers", &t.markers},       {"topics.command", &t.command}};
    // ROS 2 writes nested parameters as maps in the file and as dotted names on the command line.
    if (const auto it = params.find("topics"); it != params.end()) {
      if (!it->second.IsMap()) throw Error("topics: expected a map of role: topic name");
      for (const auto& kv : it->second) params["topics." + kv.first.as<std::string>()] = kv.second;
      params.erase(it);
    }
    for (const auto& [name, topic] : topics) get(params, name, *topic);
    if (!params.empty()) throw Error(params.begin()->first + ": unknown parameter (docs/ros2.md lists them)");
    rosio::check_node_settings(s);
    return r;
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
}

}  // namespace ssr::ros2
