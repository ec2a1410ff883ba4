// Route alternatives (seed §2; Kretz, Lehmann & Hofsäß 2014; our reading in spec §5 and
// docs/routes.md). One recursion level: distance map to the current target, slice graph, decisions
// reached from the origins, the minimal ones' branches become intermediate areas, recurse upstream.
#include "routes/route_generator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "routes/slice_graph.hpp"

namespace pedroute {
namespace {

using routes_detail::Decision;
using routes_detail::SliceGraph;

constexpr int kMaxLevels = 32;    // nesting depth guard; real geometries need a handful
constexpr int kMaxAreas = 1024;   // guard against a combinatorial explosion of alternatives

struct Origin {
  std::string name;
  std::vector<int> cells;
};

// Area-index sequences (walking order) per origin, for one target.
using Sequences = std::vector<std::vector<int>>;

class Generator {
 public:
  Generator(const Geometry& geometry, const Grid& grid, double band_width, double slice, double min_depth,
            std::span<const double> speed, RouteSet& out)
      : geometry_(geometry), grid_(grid), slice_(slice), speed_(speed), out_(out) {
    min_slices_ = std::max(1, static_cast<int>(std::lround(band_width / slice)));
    area_slices_ = std::max(min_slices_, static_cast<int>(std::ceil(min_depth / slice - 1e-9)));
  }

  // Sequences of intermediate areas from each origin (index into origins) to the target whose
  // distance map is `distance`.
  std::map<int, Sequences> expand(const std::vector<double>& distance, const std::vector<int>& target_cells,
                                  const std::vector<std::uint8_t>& region, const std::string& target_name,
                                  const std::vector<Origin>& origins, const std::vector<int>& origin_ids,
                                  int level) {
    const SliceGraph graph = routes_detail::build_slice_graph(grid_.spec, distance, slice_);
    const std::vector<Decision> decisions = routes_detail::find_decisions(graph, min_slices_);
    std::vector<std::vector<int>> downstream_of(decisions.size());  // all branch components, sorted
    for (std::size_t d = 0; d < decisions.size(); ++d) {
      for (const auto& b : decisions[d].branches)
        downstream_of[d].insert(downstream_of[d].end(), b.components.begin(), b.components.end());
      std::sort(downstream_of[d].begin(), downstream_of[d].end());
    }

    // Minimal decisions reached from each origin.
    std::map<int, std::vector<int>> minimal;  // origin id -> decision indices
    std::vector<char> relevant(decisions.size(), 0);
    for (int o : origin_ids) {
      std::vector<int> start;
      for (int c : origins[o].cells)
        if (graph.component[c] >= 0) start.push_back(graph.component[c]);
      const std::vector<int> reach = routes_detail::downstream_closure(graph, start);
      std::vector<int> kept;
      for (std::size_t d = 0; d < decisions.size(); ++d)
        if (std::binary_search(reach.begin(), reach.end(), decisions[d].component)) kept.push_back(static_cast<int>(d));
      for (int d : kept) {
        relevant[d] = 1;
        const bool is_minimal = std::none_of(kept.begin(), kept.end(), [&](int e) {
          return e != d && std::binary_search(downstream_of[d].begin(), downstream_of[d].end(),
                                              decisions[e].component);
        });
        if (is_minimal) minimal[o].push_back(d);
      }
    }
    paint_bands(graph, decisions, relevant);

    std::map<int, Sequences> result;
    if (level >= kMaxLevels || out_.areas.size() >= static_cast<std::size_t>(kMaxAreas)) {
      for (int o : origin_ids) result[o] = {{}};
      return result;
    }
    std::vector<char> is_target(grid_.spec.size(), 0);
    for (int c : target_cells) is_target[c] = 1;
    // Each minimal decision once, for all origins that reach it (ascending decision order).
    std::map<int, std::vector<int>> origins_of;  // decision -> origin ids
    for (const auto& [o, ds] : minimal)
      for (int d : ds) origins_of[d].push_back(o);
    std::map<int, std::vector<std::pair<int, std::map<int, Sequences>>>> branches_of;  // decision -> (area, tails)
    for (const auto& [d, os] : origins_of) {
      const Decision& dec = decisions[d];
      const double t = dec.slice * slice_;
      for (const auto& branch : dec.branches) {
        const int depth = std::min(area_slices_, dec.slice - 1 - branch.meet_slice);
        IntermediateArea area;
        area.cells = branch_cells(graph, branch, dec.slice - depth, is_target);
        if (area.cells.empty()) continue;
        area.name = next_name();
        area.downstream = target_name;
        area.level_m = t;
        area.depth_m = depth * slice_;
        area.polygons = cells_outline(geometry_, grid_, area.cells, {distance, t - area.depth_m, t});
        // Upstream of the decision plus the area itself: no path may reach the area "through the
        // other branch and back" (spec §5 step 5).
        std::vector<std::uint8_t> sub_region(grid_.spec.size(), 0);
        for (int idx = 0; idx < grid_.spec.size(); ++idx)
          sub_region[idx] = (region.empty() || region[idx]) && distance[idx] >= t ? 1 : 0;
        for (int c : area.cells) sub_region[c] = 1;
        const std::vector<double> sub_distance = field_to_area(area, sub_region);
        area.field = DistanceField(grid_.spec, sub_distance);
        const int area_index = static_cast<int>(out_.areas.size());
        const std::vector<int> sub_cells = area.cells;
        const std::string sub_name = area.name;
        out_.areas.push_back(std::move(area));
        branches_of[d].push_back(
            {area_index, expand(sub_distance, sub_cells, sub_region, sub_name, origins, os, level + 1)});
      }
    }
    for (int o : origin_ids) {
      Sequences& seqs = result[o];
      if (!minimal.count(o)) {
        seqs.push_back({});
        continue;
      }
      for (int d : minimal[o])
        for (const auto& [area_index, tails] : branches_of[d]) {
          const auto it = tails.find(o);
          if (it == tails.end()) continue;
          for (std::vector<int> seq : it->second) {
            seq.push_back(area_index);
            seqs.push_back(std::move(seq));
          }
        }
      if (seqs.empty()) seqs.push_back({});
    }
    return result;
  }

  void reserve_name(const std::string& name) { taken_.push_back(name); }

  // A branch's cells from slice `lowest` up to its decision, less the target's own.
  std::vector<int> branch_cells(const SliceGraph& graph, const routes_detail::Branch& branch, int lowest,
                                const std::vector<char>& is_target) const {
    std::vector<char> in_branch(graph.count(), 0);
    for (int c : branch.components)
      if (graph.slice[c] >= lowest) in_branch[c] = 1;
    std::vector<int> cells;
    for (int idx = 0; idx < grid_.spec.size(); ++idx) {
      const int c = graph.component[idx];
      if (c >= 0 && in_branch[c] && !is_target[idx]) cells.push_back(idx);
    }
    return cells;
  }

  // The distance map to an area within `region`, as the simulation sees it: from its polygon,
  // sub-cell seeded (from its cells where it has no outline).
  std::vector<double> field_to_area(const IntermediateArea& area, const std::vector<std::uint8_t>& region) const {
    FastMarchingOptions fm;
    fm.region = region;
    fm.speed = speed_;
    if (area.polygons.empty()) return fast_marching(grid_, area.cells, fm);
    const FieldSources src = polygon_sources(grid_, area.polygons.front(), speed_);
    fm.source_values = src.values;
    return fast_marching(grid_, src.cells, fm);
  }

  // Where the band kinds of the following expansions are painted (spec.size() cells).
  void paint_into(std::vector<BandKind>& bands) { bands_ = &bands; }

 private:
  std::string next_name() {
    for (;;) {
      std::string name = fmt::format("I{}", counter_++);
      if (std::find(taken_.begin(), taken_.end(), name) == taken_.end()) return name;
    }
  }

  // Seed Fig. 5: merging = the band of width Δ upstream of a decision, split = branches until they
  // meet, simple = every other reached cell. Kinds only increase across levels.
  void paint_bands(const SliceGraph& graph, const std::vector<Decision>& decisions, const std::vector<char>& relevant) {
    std::vector<BandKind> kind(graph.count(), BandKind::Simple);
    auto raise = [&](int c, BandKind k) { kind[c] = std::max(kind[c], k); };
    for (std::size_t d = 0; d < decisions.size(); ++d) {
      if (!relevant[d]) continue;
      const Decision& dec = decisions[d];
      for (const auto& b : dec.branches)
        for (int c : b.components)
          if (graph.slice[c] > b.meet_slice) raise(c, BandKind::Split);
      std::vector<char> seen(graph.count(), 0);
      std::vector<int> stack{dec.component};
      seen[dec.component] = 1;
      while (!stack.empty()) {
        const int c = stack.back();
        stack.pop_back();
        raise(c, BandKind::Merging);
        for (int u : graph.upstream[c])
          if (!seen[u] && graph.slice[u] < dec.slice + min_slices_) seen[u] = 1, stack.push_back(u);
      }
    }
    for (int idx = 0; idx < grid_.spec.size(); ++idx) {
      const int c = graph.component[idx];
      if (c >= 0) (*bands_)[idx] = std::max((*bands_)[idx], kind[c]);
    }
  }

  const Geometry& geometry_;
  const Grid& grid_;
  double slice_;
  std::span<const double> speed_;
  int min_slices_ = 8, area_slices_ = 8;
  RouteSet& out_;
  std::vector<BandKind>* bands_ = &out_.bands;
  std::vector<std::string> taken_;
  int counter_ = 1;
};

int cell_at(const GridSpec& s, Vec2 p) {
  const int i = static_cast<int>(std::floor((p.x - s.x0) / s.h));
  const int j = static_cast<int>(std::floor((p.y - s.y0) / s.h));
  return s.inside(i, j) ? s.index(i, j) : -1;
}

// The origins (indices into `origins`) whose destination (set) holds `exit`.
std::vector<int> origins_ending_at(const std::vector<std::pair<std::string, std::vector<std::string>>>& pairs,
                                   const std::vector<Origin>& origins, const std::string& exit) {
  std::vector<int> ids;
  for (std::size_t o = 0; o < origins.size(); ++o)
    if (std::any_of(pairs.begin(), pairs.end(), [&](const auto& pair) {
          const auto& [origin, set] = pair;
          return origin == origins[o].name && std::find(set.begin(), set.end(), exit) != set.end();
        }))
      ids.push_back(static_cast<int>(o));
  return ids;
}

// A route from the origin along `seq` (area indices in walking order) to `exit`, with its geodesic
// length: the mean over the origin's cells of the distance to the first target, then each area's
// level (the distance from its upstream edge to the next target).
Route sequence_route(const RouteSet& out, const Origin& origin, const std::string& exit, const std::vector<int>& seq) {
  Route r;
  r.origin = origin.name;
  r.destination = exit;
  const DistanceField& first = seq.empty() ? *out.field_to(exit) : out.areas[seq.front()].field;
  double sum = 0.0;
  int count = 0;
  for (int c : origin.cells)
    if (std::isfinite(first.at_cell(c))) sum += first.at_cell(c), ++count;
  r.length_m = count > 0 ? sum / count : kInfinity;
  for (int a : seq) {
    r.areas.push_back(out.areas[a].name);
    r.length_m += out.areas[a].level_m;
  }
  r.areas.push_back(exit);
  return r;
}

// Whether a walker from the origin's centre along the route enters another area of its destination
// set before its own exit. It would arrive there (entering any area of the set is the arrival), so
// the route is that exit's way and no alternative of its own.
bool passes_another_exit(const Geometry& geometry, const Grid& grid, const RouteSet& out, const Route& r) {
  if (r.destinations.size() < 2) return false;
  std::vector<const DestinationField*> others;
  for (const DestinationField& d : out.destinations)
    if (d.name != r.destination &&
        std::find(r.destinations.begin(), r.destinations.end(), d.name) != r.destinations.end())
      others.push_back(&d);
  const Area* origin = geometry.find_area(r.origin);
  for (Vec2 p : trace_route(out, r, origin_start(geometry, grid, *origin), 0.5 * grid.spec.h)) {
    const int c = cell_at(grid.spec, p);
    for (const DestinationField* d : others)
      if (c >= 0 && std::binary_search(d->cells.begin(), d->cells.end(), c)) return true;
  }
  return false;
}

}  // namespace

Vec2 origin_start(const Geometry& geometry, const Grid& grid, const Area& origin) {
  const std::vector<int> cells = cells_in(grid, origin.polygon);
  Vec2 c{};
  for (int idx : cells) c = c + grid.spec.centre(idx);
  c = (1.0 / static_cast<double>(std::max<std::size_t>(1, cells.size()))) * c;
  if (is_walkable(geometry, c)) return c;
  Vec2 best = c;
  double best_d = kInfinity;
  for (int idx : cells)
    if (const double d = norm(grid.spec.centre(idx) - c); d < best_d) best_d = d, best = grid.spec.centre(idx);
  return best;
}

const IntermediateArea* RouteSet::find_area(const std::string& name) const {
  for (const auto& a : areas)
    if (a.name == name) return &a;
  return nullptr;
}

const DistanceField* RouteSet::field_to(const std::string& target) const {
  if (const IntermediateArea* a = find_area(target)) return &a->field;
  for (const auto& d : destinations)
    if (d.name == target) return &d.field;
  return nullptr;
}

RouteSet generate_routes(const Geometry& geometry, const Grid& grid, const RouteGeneratorSettings& settings,
                         const RouteGeneratorOptions& options) {
  if (!(settings.band_width_m > 0.0) || !(settings.slice_m > 0.0))
    throw std::invalid_argument("route generator: band width and slice must be positive");
  if (!options.speed.empty() && options.speed.size() != static_cast<std::size_t>(grid.spec.size()))
    throw std::invalid_argument("route generator: speed field does not match the grid");
  RouteSet out;
  out.spec = grid.spec;
  out.bands.assign(grid.spec.size(), BandKind::None);
  out.band_width_m = settings.band_width_m;
  out.speed.assign(options.speed.begin(), options.speed.end());
  // A slice must be thicker than the largest step of the distance map between neighbouring cells
  // (h / F) with a margin, or it falls apart into 4-disconnected pieces where it crosses the grid
  // obliquely or hugs a slow wall, and the pieces look like alternatives (docs/routes.md).
  double min_speed = 1.0;
  for (double f : options.speed)
    if (f > 0.0) min_speed = std::min(min_speed, f);
  out.slice_m = std::max(settings.slice_m, 1.5 * grid.spec.h / min_speed);
  // Whole slices per band, so that an area's depth is Δ itself.
  if (settings.band_width_m >= out.slice_m)
    out.slice_m = settings.band_width_m / std::floor(settings.band_width_m / out.slice_m + 1e-9);

  std::vector<std::pair<std::string, std::vector<std::string>>> pairs = options.pairs;
  if (pairs.empty())
    for (const Area& o : geometry.areas)
      if (o.kind == AreaKind::Origin)
        for (const Area& d : geometry.areas)
          if (d.kind == AreaKind::Destination) pairs.push_back({o.name, {d.name}});

  for (const auto& [o, set] : pairs) {
    if (set.empty()) throw std::invalid_argument("route generator: origin '" + o + "' has no destination");
    if (!geometry.find_area(o)) throw std::invalid_argument("route generator: no area named '" + o + "'");
    for (const std::string& d : set)
      if (!geometry.find_area(d)) throw std::invalid_argument("route generator: no area named '" + d + "'");
  }
  // Every destination area once, in order of first mention, with every origin that may end there. A
  // destination set's alternatives are the ways to each of its areas: cut on the union's field, the
  // bands also split where nothing separates the ways (between the catchments of two exits).
  std::vector<std::string> exits;
  for (const auto& [o, set] : pairs)
    for (const std::string& d : set)
      if (std::find(exits.begin(), exits.end(), d) == exits.end()) exits.push_back(d);
  FastMarchingOptions fm;
  fm.speed = options.speed;
  for (const std::string& name : exits) {
    DestinationField df;
    df.name = name;
    df.cells = cells_in(grid, geometry.find_area(name)->polygon);
    df.field = DistanceField(grid.spec, fast_marching(grid, df.cells, fm));
    df.bands.assign(grid.spec.size(), BandKind::None);
    out.destinations.push_back(std::move(df));
  }
  Generator generator(geometry, grid, settings.band_width_m, out.slice_m, options.min_area_depth_m, options.speed,
                      out);
  for (const Area& a : geometry.areas) generator.reserve_name(a.name);
  std::vector<std::string> origin_names;
  for (const auto& [o, set] : pairs)
    if (std::find(origin_names.begin(), origin_names.end(), o) == origin_names.end()) origin_names.push_back(o);
  std::vector<Origin> origins;
  for (const std::string& o : origin_names) origins.push_back({o, cells_in(grid, geometry.find_area(o)->polygon)});
  // sequences[e][o]: intermediate-area sequences from origin o to exit e.
  std::vector<std::map<int, Sequences>> sequences(exits.size());
  for (std::size_t e = 0; e < exits.size(); ++e) {
    const std::vector<int> ids = origins_ending_at(pairs, origins, exits[e]);
    DestinationField& d = out.destinations[e];
    const std::span<const double> v = d.field.values();
    generator.paint_into(d.bands);
    sequences[e] = generator.expand(std::vector<double>(v.begin(), v.end()), d.cells, {}, d.name, origins, ids, 0);
  }
  for (const DestinationField& d : out.destinations)
    for (int idx = 0; idx < grid.spec.size(); ++idx) out.bands[idx] = std::max(out.bands[idx], d.bands[idx]);
  std::vector<std::pair<std::string, std::vector<std::string>>> done;
  for (const auto& pair : pairs) {
    if (std::find(done.begin(), done.end(), pair) != done.end()) continue;
    done.push_back(pair);
    const auto& [origin_name, set] = pair;
    const auto named = std::find(origin_names.begin(), origin_names.end(), origin_name);
    const int o = static_cast<int>(named - origin_names.begin());
    std::vector<Route> routes;
    for (const std::string& exit : set) {
      const std::size_t e = static_cast<std::size_t>(std::find(exits.begin(), exits.end(), exit) - exits.begin());
      const auto it = sequences[e].find(o);
      if (it == sequences[e].end()) continue;
      for (const std::vector<int>& seq : it->second) {
        Route r = sequence_route(out, origins[o], exit, seq);
        r.destinations = set;
        if (std::isfinite(r.length_m) && !passes_another_exit(geometry, grid, out, r)) routes.push_back(std::move(r));
      }
    }
    std::stable_sort(routes.begin(), routes.end(), [](const Route& a, const Route& b) {
      return a.length_m != b.length_m ? a.length_m < b.length_m : a.areas < b.areas;
    });
    for (std::size_t k = 0; k < routes.size(); ++k) {
      routes[k].name = fmt::format("route {}", k + 1);
      out.routes.push_back(std::move(routes[k]));
    }
  }
  return out;
}

std::vector<Vec2> trace_path(Vec2 start, std::span<const TraceTarget> targets, double step_m) {
  std::vector<Vec2> path{start};
  Vec2 p = start;
  for (const TraceTarget& target : targets) {
    if (!target.field) break;
    const GridSpec& s = target.field->spec();
    // A bound on the steps: the longest possible walk across the grid, twice.
    const int max_steps = static_cast<int>(2.0 * (s.nx + s.ny) * s.h / step_m) + 100;
    for (int step = 0; step < max_steps; ++step) {
      const int c = cell_at(s, p);
      if (c >= 0 && std::binary_search(target.cells.begin(), target.cells.end(), c)) break;
      const Vec2 e = target.field->direction(p);
      if (e.x == 0.0 && e.y == 0.0) break;
      p = p + step_m * e;
      path.push_back(p);
    }
  }
  return path;
}

std::vector<Vec2> trace_route(const RouteSet& routes, const Route& route, Vec2 start, double step_m) {
  std::vector<TraceTarget> targets;
  for (const std::string& name : route.areas) {
    if (const IntermediateArea* a = routes.find_area(name)) {
      targets.push_back({&a->field, a->cells});
      continue;
    }
    for (const auto& d : routes.destinations)
      if (d.name == name) targets.push_back({&d.field, d.cells});
  }
  return trace_path(start, targets, step_m);
}

std::vector<DistanceField> walked_fields(const RouteSet& routes, const Grid& grid) {
  FastMarchingOptions fm;
  fm.speed = routes.speed;
  std::vector<DistanceField> fields;
  for (const IntermediateArea& a : routes.areas)
    fields.push_back(a.polygons.empty() ? a.field : distance_to(grid, a.polygons.front(), fm));
  return fields;
}

std::vector<Vec2> walk_route(const RouteSet& routes, std::span<const DistanceField> walked, const Route& route,
                             Vec2 start, double step_m) {
  std::vector<TraceTarget> targets;
  for (const std::string& name : route.areas) {
    for (std::size_t a = 0; a < routes.areas.size(); ++a)
      if (routes.areas[a].name == name) targets.push_back({&walked[a], routes.areas[a].cells});
    for (const auto& d : routes.destinations)
      if (d.name == name) targets.push_back({&d.field, d.cells});
  }
  return trace_path(start, targets, step_m);
}

}  // namespace pedroute
