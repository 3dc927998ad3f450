// SPDX-License-Identifier: Apache-2.0
#pragma once
// "(x, y)" with one decimal: how `ssr`'s command reasons name a place.
#include <cstdio>
#include <string>

#include "ssr/core/geometry.hpp"

namespace ssr::planning::ssr_planner {

inline std::string fmt_point(const Vec2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.1f, %.1f)", p.x, p.y);
  return buf;
}

}  // namespace ssr::planning::ssr_planner
