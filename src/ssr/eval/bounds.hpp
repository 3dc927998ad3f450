// SPDX-License-Identifier: Apache-2.0
#pragma once
// Planners that read ground truth are bounds, not peers: every table and plot names them so, and
// plots draw them hatched in the oracle's colour. A variant (name+key=value) is the same bound.
#include <string>

namespace ssr::eval {

inline constexpr const char* kOracle = "oracle";  ///< knows the goal (eval/oracle_policy.hpp)
inline constexpr const char* kRoomOracle = "room_oracle";  ///< knows the room types (room_oracle.hpp)
/// The same, told the true room type only at points its own map has seen (free or occupied):
/// perfect room recognition of observed space, nothing about space not yet seen.
inline constexpr const char* kRoomOracleSeen = "room_oracle_seen";
/// The same, and where no seen point is in any room, the room beliefs' next-door prior from the
/// true types of the neighbouring regions: perfect recognition plus the layout prior.
inline constexpr const char* kRoomOracleSeenNextDoor = "room_oracle_seen_next_door";

/// `planner` is `base` or a variant of it (`base+key=value...`).
inline bool is_variant_of(const std::string& planner, const std::string& base) {
  return planner == base || planner.rfind(base + "+", 0) == 0;
}

/// What a bound knows, as its label says it: "upper bound", "bound: true rooms", "bound: true
/// rooms where seen"; "" for every planner that is no bound.
inline std::string bound_kind(const std::string& planner) {
  if (is_variant_of(planner, kOracle)) return "upper bound";
  if (is_variant_of(planner, kRoomOracle)) return "bound: true rooms";
  if (is_variant_of(planner, kRoomOracleSeen)) return "bound: true rooms where seen";
  if (is_variant_of(planner, kRoomOracleSeenNextDoor)) return "bound: true rooms where seen, layout next door";
  return "";
}

inline bool is_bound(const std::string& planner) { return !bound_kind(planner).empty(); }

/// The name with its bound kind in brackets: "room_oracle (bound: true rooms)".
inline std::string bound_label(const std::string& planner) {
  const std::string kind = bound_kind(planner);
  return kind.empty() ? planner : planner + " (" + kind + ")";
}

}  // namespace ssr::eval
