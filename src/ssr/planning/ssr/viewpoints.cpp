// SPDX-License-Identifier: Apache-2.0
#include "ssr/planning/ssr/viewpoints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssr/core/error.hpp"
#include "ssr/mapping/centred_walks.hpp"
#include "ssr/mapping/grid_raytrace.hpp"

namespace ssr::planning::ssr_planner {
namespace {

// The cells S_cov's rays counted, ray by ray: ray k's keys are keys[begin(k), end[k]), and local[i]
// is key i's place in the square window around the viewpoint (RayScratch), for deduplication.
struct RayCells {
  std::vector<std::uint64_t> keys;
  std::vector<std::uint32_t> local;
  std::vector<std::uint32_t> end;
  std::uint32_t begin(int k) const { return k == 0 ? 0 : end[static_cast<std::size_t>(k - 1)]; }
};

// S_cov's rule at one cell of a ray, entered `along` metres from the viewpoint: whether the cell
// counts ("unobserved": unknown up to unknown_depth into unknown space, or known and not yet
// covered by the camera, per the camera mode) and whether the ray goes on (it stops after an
// occupied cell or unknown_depth into unknown space). Inline: it runs for every cell of every ray.
struct CoverageRule {
  double unknown_depth;
  CameraCoverageMode camera_mode;
  // `unknown_start`: metres along the ray where unknown space began (< 0: not yet). `covered()`
  // is asked only for a known cell the mode would count.
  template <typename Covered>
  bool visit(mapping::CellState s, Covered&& covered, double along, double& unknown_start, bool& counts) const {
    if (s == mapping::CellState::kUnknown) {
      if (unknown_start < 0) unknown_start = along;
      counts = !(along - unknown_start > unknown_depth);
      return counts;
    }
    counts = (camera_mode == CameraCoverageMode::kCells ||
              (camera_mode == CameraCoverageMode::kSurfaces && s == mapping::CellState::kOccupied)) &&
             !covered();
    return s != mapping::CellState::kOccupied;
  }
};

// Room for every cell of a ray is made before it is walked: the walk runs for every cell of 120
// rays of about 100 viewpoints per replan, and with no call in the loop (a vector's growth) its
// state stays in registers.
void make_room(RayCells& out, std::uint32_t used, std::size_t cells) {
  if (out.keys.size() < used + cells) {
    out.keys.resize(used + cells);
    out.local.resize(used + cells);
  }
}

// Cells of the square window of half-width `half` around the viewpoint, row-major.
struct Window {
  CellIndex centre;
  int half;
  std::uint32_t index(int dx, int dy) const {
    return static_cast<std::uint32_t>((dy + half) * (2 * half + 1) + dx + half);
  }
};

// The grid and the camera layer as raw arrays, for reading a walk's cells at fixed offsets without
// bounds checks where the walk stays inside them. A null `camera` means no camera: every known
// cell counts as covered.
struct RawLayers {
  mapping::OccupancyGrid::StateView grid;
  const CameraCoverage* camera;
};

// Casts the S_cov rays from v into `out`; ray k ends at v + reach[k]. state(c) gives the occupancy
// state, covered(c) whether the camera has already looked at a known cell. A cell may be counted
// by several rays. With `walks` (v is the centre of cell `start`), walkable rays follow the
// precomputed offsets instead of stepping, reading `raw` without bounds checks where a ray stays
// inside it; a ray that meets a tie of its distances (CentredWalks::gap_tie) is walked again with
// SegmentWalk.
template <typename StateFn, typename CoveredFn>
void cast_coverage_rays(const Vec2& v, const std::vector<Vec2>& reach, const mapping::CentredWalks* walks,
                        const Window& window, const RawLayers& raw, const ViewpointParams& params,
                        double resolution, StateFn&& state, CoveredFn&& covered, RayCells& out) {
  const CellIndex start = window.centre;
  const CoverageRule rule{params.unknown_depth, params.camera_mode};
  const double sensor_range = params.sensor_range;
  out.end.resize(static_cast<std::size_t>(params.rays));
  std::uint32_t n = 0;
  // Ray k along the offsets, reading cells with cell_state(w) and cell_covered(w); false (and
  // nothing counted) at a tie.
  auto walk_offsets = [&](std::size_t k, auto&& cell_state, auto&& cell_covered) __attribute__((always_inline)) {
    const auto cells = walks->cells(k);
    make_room(out, n, cells.size());
    std::uint64_t* const keys = out.keys.data();
    std::uint32_t* const local = out.local.data();
    const std::uint32_t first = n;
    double unknown_start = -1.0;
    int tie = -1;  // the cell whose comparison with unknown_start rounding decides
    bool counts = false;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const mapping::WalkCell& w = cells[i];
      const mapping::CellState s = cell_state(w);
      if (s == mapping::CellState::kUnknown) {
        if (unknown_start < 0) tie = walks->gap_tie(k, i);
        if (tie == static_cast<int>(i) || tie == mapping::CentredWalks::kAnyTie) {
          n = first;
          return false;
        }
      }
      const bool more = rule.visit(s, [&] { return cell_covered(w); }, w.along, unknown_start, counts);
      if (counts) {
        keys[n] = pack_cell({start.x + w.dx, start.y + w.dy});
        local[n++] = window.index(w.dx, w.dy);
      }
      if (!more) break;
    }
    return true;
  };
  // Whether ray k's cells lie inside [lo, hi].
  auto inside = [&](std::size_t k, const CellIndex& lo, const CellIndex& hi) {
    const CellIndex a = walks->low(k), b = walks->high(k);
    return start.x + a.x >= lo.x && start.y + a.y >= lo.y && start.x + b.x <= hi.x && start.y + b.y <= hi.y;
  };
  const auto grid_width = static_cast<std::ptrdiff_t>(raw.grid.width);
  // The start cell's place in the grid's array (it may lie outside it: only offsets that land
  // inside are read).
  const std::ptrdiff_t grid_start = (start.y - raw.grid.min.y) * grid_width + (start.x - raw.grid.min.x);
  for (std::size_t k = 0; k < out.end.size(); ++k) {
    bool walked = false;
    if (walks != nullptr && walks->walkable(k)) {
      auto at_offset = [&](const mapping::WalkCell& w) { return CellIndex{start.x + w.dx, start.y + w.dy}; };
      if (inside(k, raw.grid.min, raw.grid.max)) {
        auto grid_state = [&](const mapping::WalkCell& w) { return raw.grid.cells[grid_start + w.dy * grid_width + w.dx]; };
        const CameraCoverage* camera = raw.camera;
        if (camera == nullptr) {
          walked = walk_offsets(k, grid_state, [](const mapping::WalkCell&) { return true; });
        } else if (inside(k, camera->min_index(), camera->max_index())) {
          const std::ptrdiff_t width = camera->width();
          const std::ptrdiff_t seen_start = (start.y - camera->min_index().y) * width + (start.x - camera->min_index().x);
          const std::uint8_t* const seen = camera->data();
          walked = walk_offsets(k, grid_state,
                                [&](const mapping::WalkCell& w) { return seen[seen_start + w.dy * width + w.dx] != 0; });
        } else {
          walked = walk_offsets(k, grid_state, [&](const mapping::WalkCell& w) { return covered(at_offset(w)); });
        }
      } else {
        walked = walk_offsets(
            k, [&](const mapping::WalkCell& w) { return state(at_offset(w)); },
            [&](const mapping::WalkCell& w) { return covered(at_offset(w)); });
      }
    }
    if (!walked) {
      mapping::SegmentWalk w(v, v + reach[k], resolution);
      make_room(out, n, static_cast<std::size_t>(w.cells_left()));
      std::uint64_t* const keys = out.keys.data();
      std::uint32_t* const local = out.local.data();
      double unknown_start = -1.0;
      bool counts = false;
      for (;;) {
        const CellIndex c{w.x, w.y};
        const bool more = rule.visit(state(c), [&] { return covered(c); }, w.t_enter * sensor_range, unknown_start, counts);
        if (counts) {
          keys[n] = pack_cell(c);
          local[n++] = window.index(c.x - start.x, c.y - start.y);
        }
        if (!more || !w.advance()) break;
      }
    }
    out.end[k] = n;
  }
}

// Per-thread stamps over the square window of cells a viewpoint's rays can reach, so each
// evaluation deduplicates its cells in O(1) per visit without sorting or clearing.
struct RayScratch {
  std::vector<std::uint32_t> stamp;
  std::uint32_t id = 0;
  int half = 0;
};

RayScratch& scratch_for(int half) {
  thread_local RayScratch s;
  if (s.half != half) {
    s.half = half;
    s.stamp.assign(static_cast<std::size_t>(2 * half + 1) * static_cast<std::size_t>(2 * half + 1), 0);
    s.id = 0;
  }
  if (++s.id == 0) {  // wrapped: clear once every 2^32 evaluations
    std::fill(s.stamp.begin(), s.stamp.end(), 0);
    s.id = 1;
  }
  return s;
}

void sort_unique(std::vector<std::uint64_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Sorts `keys`, distinct cells inside `window`, into pack_cell order (unsigned x, then unsigned y)
// by two stable counting passes, by row and then by column: O(n + window side). std::sort of the
// best sector's keys took about a quarter of a narrow camera's evaluation (viewpoint_bench Camera79).
void sort_window_keys(std::vector<std::uint64_t>& keys, const Window& window) {
  const int side = 2 * window.half + 1;
  // A coordinate's place among the window's `side` values in unsigned order: where the window
  // spans 0, the negative coordinates (large unsigned values) come after the non-negative ones.
  struct Rank {
    int lo, side, shift;
    int operator()(int x) const {
      const int r = x - lo + shift;
      return r >= side ? r - side : r;
    }
  };
  auto rank_from = [side](int lo) { return Rank{lo, side, lo < 0 && lo + side > 0 ? lo + side : 0}; };
  const Rank rank_x = rank_from(window.centre.x - window.half), rank_y = rank_from(window.centre.y - window.half);
  thread_local std::vector<std::uint64_t> sorted_by_y;
  thread_local std::vector<std::uint32_t> start;
  auto pass = [&](const std::vector<std::uint64_t>& from, std::vector<std::uint64_t>& to, auto&& rank) {
    start.assign(static_cast<std::size_t>(side) + 1, 0);
    for (const auto key : from) ++start[static_cast<std::size_t>(rank(unpack_cell(key))) + 1];
    for (std::size_t r = 1; r < start.size(); ++r) start[r] += start[r - 1];
    for (const auto key : from) to[start[static_cast<std::size_t>(rank(unpack_cell(key)))]++] = key;
  };
  sorted_by_y.resize(keys.size());
  pass(keys, sorted_by_y, [&](const CellIndex& c) { return rank_y(c.y); });
  pass(sorted_by_y, keys, [&](const CellIndex& c) { return rank_x(c.x); });
}

bool all_around(const ViewpointParams& p) { return p.fov_deg >= 360.0; }

// Whether ray k points within fov / 2 of `heading`.
bool in_sector(int k, double heading, const ViewpointParams& p) {
  const double a = 2.0 * M_PI * k / p.rays;
  return std::abs(wrap_angle(a - heading)) <= 0.5 * p.fov_deg * M_PI / 180.0 + 1e-12;
}

// The heading (of kViewHeadings) whose sector's rays count the most distinct cells, and those
// cells. `rays` holds the cells each ray counted; `sector_rays[h]` the rays within heading h's
// sector; `fresh(i)` dedups key i within one heading (it is reset by `next_heading()`).
template <typename Fresh, typename Next>
std::pair<double, std::vector<std::uint64_t>> best_sector(const RayCells& rays, const std::vector<std::vector<int>>& sector_rays,
                                                          const Window& window, Fresh&& fresh, Next&& next_heading) {
  int best = -1;
  int best_count = -1;
  for (int h = 0; h < kViewHeadings; ++h) {
    next_heading();
    int count = 0;
    for (const int k : sector_rays[static_cast<std::size_t>(h)]) {
      for (std::uint32_t i = rays.begin(k); i < rays.end[static_cast<std::size_t>(k)]; ++i) count += fresh(i) ? 1 : 0;
    }
    if (count > best_count) best = h, best_count = count;
  }
  // The best sector's distinct cells, sorted (deduplicated by stamp first: fewer keys to sort).
  next_heading();
  std::vector<std::uint64_t> cells;
  cells.reserve(static_cast<std::size_t>(best_count));
  for (const int k : sector_rays[static_cast<std::size_t>(best)]) {
    for (std::uint32_t i = rays.begin(k); i < rays.end[static_cast<std::size_t>(k)]; ++i) {
      if (fresh(i)) cells.push_back(rays.keys[i]);
    }
  }
  sort_window_keys(cells, window);
  return {2.0 * M_PI * best / kViewHeadings, std::move(cells)};
}

}  // namespace

ViewpointEvaluator::ViewpointEvaluator(ViewpointParams params, double resolution)
    : params_(params), resolution_(resolution) {
  if (!(params_.sensor_range > 0) || !(resolution_ > 0) || params_.rays < 4 || !(params_.semantic_saturation > 0) ||
      !(params_.unknown_depth >= 0) || !(params_.semantic_radius > 0) || !(params_.fov_deg > 0)) {
    throw Error("viewpoint evaluator: need sensor_range > 0, resolution > 0, rays >= 4, saturation > 0, "
                "unknown_depth >= 0, semantic_radius > 0, fov_deg > 0");
  }
  // S_cov,max: the same rays from a cell centre in a free world the camera has never seen (every
  // ray runs to full range and every cell counts), or, when only unknown cells and surfaces count,
  // in an all-unknown world (each ray counts its first unknown_depth metres).
  // With a narrow sensor, the cells of the sector at heading 0 (all sectors hold the same rays up
  // to the grid's symmetry).
  for (int k = 0; k < params_.rays; ++k) {
    const double a = 2.0 * M_PI * k / params_.rays;
    ray_reach_.push_back(Vec2{std::cos(a), std::sin(a)} * params_.sensor_range);
  }
  const double gaps[] = {params_.unknown_depth};
  walks_ = std::make_shared<const mapping::CentredWalks>(ray_reach_, resolution_, params_.sensor_range, gaps);
  sector_rays_.resize(kViewHeadings);
  for (int h = 0; h < kViewHeadings; ++h) {
    const double heading = 2.0 * M_PI * h / kViewHeadings;
    for (int k = 0; k < params_.rays; ++k) {
      if (in_sector(k, heading, params_)) sector_rays_[static_cast<std::size_t>(h)].push_back(k);
    }
  }
  window_half_ = static_cast<int>(std::ceil(params_.sensor_range / resolution_)) + 2;
  const Vec2 centre{resolution_ / 2, resolution_ / 2};
  const auto world = params_.camera_mode == CameraCoverageMode::kCells ? mapping::CellState::kFree
                                                                       : mapping::CellState::kUnknown;
  RayCells rays;
  cast_coverage_rays(
      centre, ray_reach_, nullptr, Window{CellIndex{0, 0}, window_half_}, RawLayers{}, params_, resolution_,
      [&](const CellIndex&) { return world; },
      [](const CellIndex&) { return false; }, rays);
  std::vector<std::uint64_t> cells;
  for (int k = 0; k < params_.rays; ++k) {
    if (!all_around(params_) && !in_sector(k, 0.0, params_)) continue;
    cells.insert(cells.end(), rays.keys.begin() + rays.begin(k), rays.keys.begin() + rays.end[static_cast<std::size_t>(k)]);
  }
  sort_unique(cells);
  max_coverage_ = std::max<int>(1, static_cast<int>(cells.size()));
}

void ViewpointEvaluator::set_lambdas(double lambda1, double lambda2) {
  params_.lambda1 = lambda1;
  params_.lambda2 = lambda2;
}

double ViewpointEvaluator::coverage_term(int coverage) const {
  return std::min(1.0, static_cast<double>(coverage) / max_coverage_);
}

double ViewpointEvaluator::semantic_term(int semantic_count) const {
  return std::min(1.0, semantic_count / params_.semantic_saturation);
}

double ViewpointEvaluator::score(int coverage, int semantic_count) const {
  const double c = coverage_term(coverage), s = semantic_term(semantic_count);
  // semantic_gain: related objects make a viewpoint's new view worth more, but never stand in for it.
  return params_.semantic_gain ? c * (params_.lambda1 + params_.lambda2 * s) : params_.lambda1 * c + params_.lambda2 * s;
}

double ViewpointEvaluator::lookahead_score(int coverage, double cell_match) const {
  const double c = coverage_term(coverage);
  return params_.lambda1 * c + params_.lambda2 * c * cell_match;
}

void apply_lookahead(Viewpoint& v, const ViewpointEvaluator& evaluator,
                     const std::function<double(const CellIndex&)>& match) {
  double sum = 0;
  for (const auto key : v.unknown_cells) sum += match(unpack_cell(key));
  v.cell_match = v.unknown_cells.empty() ? 0.0 : sum / static_cast<double>(v.unknown_cells.size());
  v.semantic_ids.clear();
  v.semantic_count = 0;
  v.semantic_term = v.coverage_term * v.cell_match;
  v.score = evaluator.lookahead_score(v.coverage, v.cell_match);
}

Viewpoint ViewpointEvaluator::evaluate(const mapping::OccupancyGrid& grid, const CameraCoverage* camera,
                                       const SemanticIndex& cloud, const Vec2& v) const {
  Viewpoint out;
  out.position = v;
  RayScratch& scratch = scratch_for(window_half_);
  const CellIndex vc = grid.to_index(v);
  // Per-thread, so the buffer keeps its capacity from one evaluation to the next.
  thread_local RayCells rays;
  // True the first time counted cell i is seen since the last stamp change.
  auto fresh = [&](std::uint32_t i) {
    auto& st = scratch.stamp[rays.local[i]];
    if (st == scratch.id) return false;
    st = scratch.id;
    return true;
  };
  // With camera_mode off no known cell counts, so the camera layer is never read.
  if (params_.camera_mode == CameraCoverageMode::kOff) camera = nullptr;
  const mapping::OccupancyGrid::StateView view = grid.state_view();
  auto state = [&](const CellIndex& c) { return view.state(c); };
  auto covered = [&](const CellIndex& c) __attribute__((always_inline)) { return camera == nullptr || camera->covered(c); };
  // Sampled viewpoints are cell centres; anything else is walked ray by ray.
  const bool centred = grid.to_world(vc) == v && mapping::CentredWalks::usable(vc);
  const Window window{vc, window_half_};
  cast_coverage_rays(v, ray_reach_, centred ? walks_.get() : nullptr, window, RawLayers{view, camera}, params_,
                     resolution_, state, covered, rays);
  if (all_around(params_)) {
    // An upper bound (a cell counted by several rays is listed once): one allocation, not ~8 while growing.
    out.unknown_cells.reserve(rays.end.back());
    for (std::uint32_t i = 0; i < rays.end.back(); ++i) {
      if (fresh(i)) out.unknown_cells.push_back(rays.keys[i]);
    }
  } else {
    auto [heading, cells] = best_sector(rays, sector_rays_, window, fresh, [&] { scratch_for(window_half_); });
    out.heading = heading;
    out.unknown_cells = std::move(cells);
  }
  out.coverage = static_cast<int>(out.unknown_cells.size());
  if (params_.lambda2 > 0) {
    cloud.for_each_within(v, params_.semantic_radius, [&](std::size_t i, const SemanticPoint& p, double) {
      if (p.relevance >= params_.effective_relevance) out.semantic_ids.push_back(static_cast<std::uint32_t>(i));
    });
    std::sort(out.semantic_ids.begin(), out.semantic_ids.end());
  }
  out.semantic_count = static_cast<int>(out.semantic_ids.size());
  out.coverage_term = coverage_term(out.coverage);
  out.semantic_term = semantic_term(out.semantic_count);
  out.score = score(out.coverage, out.semantic_count);
  return out;
}

void ViewpointEvaluator::screen(ViewpointSet& set) const {
  set.weighted.clear();
  set.screened.clear();
  set.final.clear();
  for (std::size_t i = 0; i < set.sampled.size(); ++i) {
    const auto& v = set.sampled[i];
    if (v.semantic_count > 0) set.weighted.push_back(i);
    if (v.coverage >= params_.min_coverage_cells && v.score >= params_.screening_threshold) set.screened.push_back(i);
  }
  if (set.screened.empty()) return;
  // Cells as offsets into a dense box around everything the screened candidates see, so marginal
  // gains are array lookups.
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = std::numeric_limits<int>::min(), y1 = x1;
  std::uint32_t max_sem = 0;
  for (const auto i : set.screened) {
    for (const auto key : set.sampled[i].unknown_cells) {
      const CellIndex c = unpack_cell(key);
      x0 = std::min(x0, c.x), y0 = std::min(y0, c.y), x1 = std::max(x1, c.x), y1 = std::max(y1, c.y);
    }
    for (const auto sid : set.sampled[i].semantic_ids) max_sem = std::max(max_sem, sid + 1);
  }
  const std::size_t width = x1 >= x0 ? static_cast<std::size_t>(x1 - x0 + 1) : 0;
  const std::size_t height = y1 >= y0 ? static_cast<std::size_t>(y1 - y0 + 1) : 0;
  std::vector<std::vector<std::uint32_t>> cells(set.screened.size());
  for (std::size_t k = 0; k < set.screened.size(); ++k) {
    for (const auto key : set.sampled[set.screened[k]].unknown_cells) {
      const CellIndex c = unpack_cell(key);
      cells[k].push_back(static_cast<std::uint32_t>(static_cast<std::size_t>(c.y - y0) * width + static_cast<std::size_t>(c.x - x0)));
    }
  }
  std::vector<std::uint8_t> cell_taken(width * height, 0), sem_taken(max_sem, 0);
  // Marginal score of candidate k now, or -1 when it would reveal fewer than min_coverage_cells.
  auto marginal = [&](std::size_t k) {
    int new_cells = 0, new_sem = 0;
    for (const auto id : cells[k]) new_cells += cell_taken[id] ? 0 : 1;
    for (const auto sid : set.sampled[set.screened[k]].semantic_ids) new_sem += sem_taken[sid] ? 0 : 1;
    // A pick must still reveal something: semantic density alone does not make a viewpoint.
    if (new_cells < params_.min_coverage_cells) return -1.0;
    const double match = set.sampled[set.screened[k]].cell_match;
    return match >= 0 ? lookahead_score(new_cells, match) : score(new_cells, new_sem);
  };
  // Lazy greedy (marginal gains only shrink as picks accumulate): a candidate whose gain is fresh
  // for this round and tops the heap is the exact greedy pick; ties go to the lower index.
  struct Entry {
    double gain;
    std::size_t k;
    std::size_t round;
  };
  auto worse = [](const Entry& a, const Entry& b) { return a.gain != b.gain ? a.gain < b.gain : a.k > b.k; };
  std::vector<Entry> heap;
  for (std::size_t k = 0; k < set.screened.size(); ++k) heap.push_back({marginal(k), k, 0});
  std::make_heap(heap.begin(), heap.end(), worse);
  std::size_t round = 0;
  while (!heap.empty() && static_cast<int>(set.final.size()) < params_.max_final) {
    std::pop_heap(heap.begin(), heap.end(), worse);
    Entry top = heap.back();
    heap.pop_back();
    if (top.round != round) {
      top.gain = marginal(top.k);
      top.round = round;
      heap.push_back(top);
      std::push_heap(heap.begin(), heap.end(), worse);
      continue;
    }
    if (top.gain < params_.min_marginal_score) break;
    set.final.push_back(set.screened[top.k]);
    for (const auto id : cells[top.k]) cell_taken[id] = 1;
    for (const auto sid : set.sampled[set.screened[top.k]].semantic_ids) sem_taken[sid] = 1;
    ++round;
  }
}

std::vector<Vec2> sample_traversable(const mapping::OccupancyGrid& grid, const Box2& area, int count, Rng& rng,
                                     const mapping::DistanceField* reachable) {
  std::vector<Vec2> out;
  if (count <= 0) return out;
  const CellIndex lo0 = grid.to_index(area.min), hi0 = grid.to_index(area.max);
  const CellIndex lo{std::max(lo0.x, grid.min_index().x), std::max(lo0.y, grid.min_index().y)};
  const CellIndex hi{std::min(hi0.x, grid.max_index().x), std::min(hi0.y, grid.max_index().y)};
  std::vector<CellIndex> cells;
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      if (!grid.is_traversable({x, y}) || !area.contains(grid.to_world({x, y}))) continue;
      if (reachable && !reachable->distance({x, y})) continue;
      cells.push_back({x, y});
    }
  }
  // Partial Fisher-Yates: the first `count` entries become a uniform sample without replacement.
  const std::size_t n = std::min<std::size_t>(cells.size(), static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + static_cast<std::size_t>(rng.below(cells.size() - i));
    std::swap(cells[i], cells[j]);
    out.push_back(grid.to_world(cells[i]));
  }
  return out;
}

}  // namespace ssr::planning::ssr_planner
