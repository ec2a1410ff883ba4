// routes: automatic route alternatives with intermediate destination areas (seed §1.1 and §2;
// Kretz, Lehmann & Hofsäß 2014, arXiv:1401.0799). The distance map to a target is cut into thin
// slices; a component of a slice that touches two or more downstream components whose branches stay
// apart for at least the band width Δ is a decision. Each branch of the decision nearest to the target
// becomes an intermediate destination whose upstream edge lies on an iso-line of the target's distance
// map, so pedestrians enter it orthogonally and their trajectories are not bent (seed Fig. 4). The
// search then recurses with every intermediate destination as the new target. docs/routes.md explains
// the reading of the method and every choice made here.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "field/distance_field.hpp"
#include "routes/route_settings.hpp"

namespace pedroute {


// Per-cell classification for the picture (seed Fig. 5): simple bands have one downstream neighbour;
// split cells lie on two or more branches that have not met yet; merging cells form the band just
// upstream of a decision, where branches join (seen from the target).
enum class BandKind : std::uint8_t { None = 0, Simple = 1, Split = 2, Merging = 3 };

struct IntermediateArea {
  std::string name;            // "I1", "I2", ... (skipping names the geometry already uses)
  std::string downstream;      // the next target: another intermediate area or the destination
  double level_m = 0.0;        // t: distance to `downstream` on this area's upstream edge
  double depth_m = 0.0;        // extent along the flow: cells have distance in [t - depth, t)
  std::vector<int> cells;      // flat grid indices, sorted
  std::vector<Polygon> polygons;  // marching squares outline of `cells`; [0] is the largest piece
  // Distance TO this area (seeded from polygons[0] with sub-cell values, polygon_sources), restricted
  // to the region upstream of its decision; with the generator's speed field.
  DistanceField field;
};

struct Route {
  std::string name;         // "route 1" .. "route n" per origin/destination pair, shortest first
  std::string origin;
  std::string destination;          // the destination area it ends at (areas.back())
  std::vector<std::string> destinations;  // the destination set it was generated for ({destination} for one)
  std::vector<std::string> areas;  // intermediate areas in walking order, then the destination
  double length_m = 0.0;    // mean over origin cells of the geodesic length along the sequence
};

struct DestinationField {
  std::string name;
  std::vector<int> cells;   // the destination's cells, sorted
  DistanceField field;      // unrestricted distance to the destination
  std::vector<BandKind> bands;  // per cell: the band kinds of the search for the ways to this destination
};

struct RouteSet {
  std::vector<Route> routes;
  std::vector<IntermediateArea> areas;
  std::vector<DestinationField> destinations;
  GridSpec spec;
  std::vector<BandKind> bands;   // per cell (spec.size()): the highest kind over the destinations' searches
  double band_width_m = 0.0;     // Δ used
  double slice_m = 0.0;          // δ used: max(settings.slice_m, 1.5 h / min speed), docs/routes.md
  std::vector<double> speed;     // F per cell the maps were cut on (options.speed); empty: F = 1

  const IntermediateArea* find_area(const std::string& name) const;
  const DistanceField* field_to(const std::string& target) const;  // an area's or destination's field
};

struct RouteGeneratorOptions {
  // Origins and the destination (set) to generate routes for, by area name; empty = every origin ×
  // every destination area. For a set of several areas the routes are the ways to each of them
  // (each area's own distance map cut into bands), less those that pass another area of the set
  // first: one route per exit in an open room, more where obstacles separate ways to an exit.
  std::vector<std::pair<std::string, std::vector<std::string>>> pairs;
  // Intermediate areas are at least this deep along the flow (a pedestrian must be able to step on
  // one), as long as their branches stay apart that far; never shallower than Δ.
  double min_area_depth_m = 0.5;
  // Speed F per cell for every distance map (e.g. wall_penalty_speed, spec §2), so that the areas'
  // upstream edges are iso-lines of the fields the simulation walks by. Empty: F = 1 (geodesic).
  std::span<const double> speed = {};
};

// The route alternatives of every requested origin/destination pair. Pure function of its inputs.
// Throws std::invalid_argument if a named origin/destination does not exist or settings are invalid.
RouteSet generate_routes(const Geometry& geometry, const Grid& grid, const RouteGeneratorSettings& settings,
                         const RouteGeneratorOptions& options = {});

// The path a pedestrian walking in the direction of the shortest path takes along `route` from `start`:
// follows −∇ of each target's field in turn, switching when the current area's cells are reached.
std::vector<Vec2> trace_route(const RouteSet& routes, const Route& route, Vec2 start, double step_m = 0.05);

// The distance maps the simulation walks the route set's intermediate areas by (in the order of
// routes.areas): unrestricted, seeded from each area's polygon with the set's speed, as build_world's
// target fields are. The generator's own maps (IntermediateArea::field) are restricted to the region
// upstream of each decision, which is what cuts the areas but not what a pedestrian sees.
std::vector<DistanceField> walked_fields(const RouteSet& routes, const Grid& grid);
// The path along `route` on those maps (then the destination's), switching as trace_route does.
std::vector<Vec2> walk_route(const RouteSet& routes, std::span<const DistanceField> walked, const Route& route,
                             Vec2 start, double step_m = 0.05);

// Where a route's walk from an origin starts for pictures and checks: the centroid of the origin's
// cells, or the cell centre nearest to it where the centroid is not walkable.
Vec2 origin_start(const Geometry& geometry, const Grid& grid, const Area& origin);

// Same, for an explicit sequence of (field, target cells) pairs — used to compare alternatives.
struct TraceTarget {
  const DistanceField* field = nullptr;
  std::span<const int> cells;  // sorted flat indices
};
std::vector<Vec2> trace_path(Vec2 start, std::span<const TraceTarget> targets, double step_m = 0.05);

// Outline of a set of grid cells (sorted flat indices) by marching squares through the cell centres,
// collinear points removed. Where `levels.distance` is given and a lattice edge crosses one of its
// levels (the area's upstream edge D = upper, its downstream edge D = lower), the vertex is placed
// where the linearly interpolated distance equals that level, so the outline follows the iso-line
// and not the cell staircase; elsewhere it is halfway between the centres. Vertices between a cell
// of the set and a non-walkable cell are pulled toward the set so that every polygon lies inside the
// walkable region of `geometry`. Rasterising a polygon by cell centres (cells_in) gives the set back.
struct OutlineLevels {
  std::span<const double> distance = {};
  double lower = -kInfinity;
  double upper = kInfinity;
};
std::vector<Polygon> cells_outline(const Geometry& geometry, const Grid& grid, std::span<const int> cells,
                                   const OutlineLevels& levels = {});


}  // namespace pedroute
