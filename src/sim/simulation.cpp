#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <numeric>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "dynamic/dynamic_potential.hpp"
#include "common/apportion.hpp"
#include "model/random.hpp"
#include "model/social_force.hpp"
#include "sim/agent_store.hpp"
#include "sim/placement.hpp"
#include "sim/travel_times.hpp"

namespace pedroute {

double RunResult::mean_travel_time_s() const { return travel_time_stats(*this, false).mean; }

double RunResult::last_arrival_s() const {
  double last = NAN;
  for (const PedestrianRecord& p : pedestrians)
    if (std::isfinite(p.arrival_s) && !(p.arrival_s <= last)) last = p.arrival_s;
  return last;
}

double RunResult::mean_measured_travel_time_s(int group, int route) const {
  return travel_time_stats(*this, true, group, route).mean;
}

namespace {

constexpr std::uint64_t kDemandStream = 0x64656d616e64ull;  // "demand"
constexpr std::uint64_t kPremovementStream = 0x7072656d6f7665ull;  // "premove"
constexpr std::uint64_t kAddedStream = 0x6164646564ull;            // "added"
constexpr double kHoldPlaceTime_s = 1.0;  // a waiting pedestrian returns to its spot at (offset)/1 s
constexpr int kMaxPlacementTries = 20000;                   // per pedestrian placed at t = 0
constexpr int kMaxFlowTries = 200;                          // per step for a flow pedestrian

struct ResolvedGroup {
  int origin = -1, destination = -1;
  std::vector<std::vector<int>> routes;  // target area sequence per route, last = destination
  std::vector<int> types;                // indices into the type table
  std::vector<double> cumulative_share;
  std::vector<int> route_of;             // per pedestrian of the group (creation order)
  std::vector<double> times;             // creation times (count groups: all 0)
  bool flow = false;
};

// The radii a group's mix draws from: smallest, largest and root-mean-square (uniform on [a, b]:
// E[r²] = (a² + ab + b²)/3). From the distribution, not the draws, so the dense limit is seed-free.
struct MixRadii {
  double min = 0.0, max = 0.0, rms = 0.0;
};

MixRadii radii_of_mix(const ResolvedGroup& group, const std::vector<PedestrianType>& types) {
  MixRadii m{INFINITY, 0.0, 0.0};
  double r2 = 0.0, w = 0.0;
  for (std::size_t t = 0; t < group.types.size(); ++t) {
    const PedestrianType& pt = types[group.types[t]];
    const double share = group.cumulative_share[t] - (t ? group.cumulative_share[t - 1] : 0.0);
    if (!(share > 0.0)) continue;
    m.min = std::min(m.min, pt.radius_min), m.max = std::max(m.max, pt.radius_max);
    r2 += share * (pt.radius_min * pt.radius_min + pt.radius_min * pt.radius_max + pt.radius_max * pt.radius_max) / 3.0;
    w += share;
  }
  m.rms = std::sqrt(r2 / w);
  return m;
}

// Uniform grid of placed centres for the non-overlap test of rejection sampling.
class PlacementGrid {
 public:
  PlacementGrid(Box box, double cell) : x0_(box.min.x - 1), y0_(box.min.y - 1), h_(cell) {
    nx_ = std::max(1, static_cast<int>(std::ceil((box.max.x - box.min.x + 2) / h_)));
    ny_ = std::max(1, static_cast<int>(std::ceil((box.max.y - box.min.y + 2) / h_)));
    cells_.resize(static_cast<std::size_t>(nx_) * ny_);
  }
  void clear() {
    for (auto& c : cells_) c.clear();
  }
  void add(Vec2 p, double r) { cells_[cell(p)].push_back({p, r}); }
  bool free(Vec2 p, double r) const {
    const int ci = ix(p.x), cj = iy(p.y);
    for (int j = std::max(0, cj - 1); j <= std::min(ny_ - 1, cj + 1); ++j)
      for (int i = std::max(0, ci - 1); i <= std::min(nx_ - 1, ci + 1); ++i)
        for (const auto& o : cells_[j * nx_ + i]) {
          const double dx = o.p.x - p.x, dy = o.p.y - p.y, m = o.r + r;
          if (dx * dx + dy * dy < m * m) return false;
        }
    return true;
  }

 private:
  struct Item { Vec2 p; double r; };
  int ix(double x) const { return std::clamp(static_cast<int>((x - x0_) / h_), 0, nx_ - 1); }
  int iy(double y) const { return std::clamp(static_cast<int>((y - y0_) / h_), 0, ny_ - 1); }
  int cell(Vec2 p) const { return iy(p.y) * nx_ + ix(p.x); }
  double x0_, y0_, h_;
  int nx_, ny_;
  std::vector<std::vector<Item>> cells_;
};

class Run {
 public:
  Run(const World& world, const RunOptions& options);
  void start();    // places the count groups at t = 0, sets up density maps and dynamic potentials
  bool advance();  // one pass of the run loop; false (nothing moved) once the run has ended
  bool running() const;  // would the next advance() move anyone (or create someone)?
  RunResult finish();
  // For Simulation: the state between steps, pedestrians added and rerouted from outside.
  double time_s() const { return time_; }
  AgentsView agents() const { return view(time_, step_); }
  std::span<const int> targets() const { return agents_.target; }
  const std::vector<PedestrianRecord>& records() const { return records_; }
  int add_agent(const AddedAgent& added);
  void set_route(int id, int route);

 private:
  void resolve_demand();
  bool inside_area(int area, Vec2 p) const {
    const Box& b = area_box_[area];
    if (p.x < b.min.x || p.x > b.max.x || p.y < b.min.y || p.y > b.max.y) return false;
    return contains(world_.input.geometry.areas[area].polygon, p);
  }
  // The first area of target t (an area or a destination set, world.hpp) that contains p; -1 if none.
  int entered_area(int target, Vec2 p) const {
    for (int area : world_.target_areas[target])
      if (inside_area(area, p)) return area;
    return -1;
  }
  struct Attributes {
    int type = 0;
    double v0 = 0.0, radius = 0.0;
  };
  Attributes draw_attributes(int g, SplitMix64& rng);
  bool may_stand(int g, Vec2 p, double radius) const;  // in the origin, walkable, ≥ R from walls
  bool try_place(int g, int k, double time, int max_tries);
  void add_pedestrian(int g, int k, const Attributes& at, Vec2 p, double time);
  void add_pedestrian_on(int g, int route, double scheduled_s, const Attributes& at, Vec2 p, double time);
  void place_count_group(int g);
  // The stages of one step, in order (run()).
  bool create_due_pedestrians();  // demand: flow pedestrians due now; false while some are still to come
  void update_dynamic_potentials(const AgentsView& now, long step);
  void update_desired_directions();  // targets and routes: where each pedestrian walks
  void update_desired_speeds();  // stairs: how fast each pedestrian wants to walk where it is
  void record(const AgentsView& now, long step);  // trajectories and density maps of the state before the step
  void move(long step);  // neighbours, forces and the move itself (SocialForceModel::step)
  void advance_targets(double t_next);
  void measure(double t_next);
  void remove_arrivals();
  void sort_spatially();
  AgentsView view(double t, long step) const;
  AgentState state() const;

  const World& world_;
  const SimulationInput& sc_;
  const RunOptions& options_;
  std::vector<PedestrianType> types_;
  std::vector<ResolvedGroup> groups_;
  std::vector<Box> area_box_;
  std::vector<int> measurement_areas_;
  SplitMix64 rng_;
  SocialForceModel model_;
  PlacementGrid placement_;
  double max_radius_ = 0.25;

  // Per pedestrian (by id).
  std::vector<PedestrianRecord> records_;
  std::vector<const std::vector<int>*> plan_;  // target area sequence
  std::vector<Vec2> waiting_spot_;             // where it stands during its pre-movement time

  // Per present agent (creation order, reordered spatially; arrivals are removed stably).
  AgentStore agents_;
  std::vector<Vec2> pos_next_, vel_next_;  // the step's result, taken over in remove_arrivals()
  std::vector<double> desired_speed_;  // this step's v0 × stair factor; only used when the plan has stairs
  std::vector<std::uint64_t> line_mask_;  // per agent this step: bit 2l crossed line l, bit 2l+1 backwards
  std::vector<std::uint8_t> arrived_;
  std::vector<LineCounts> lines_;
  double time_ = 0.0;
  long step_ = 0;
  bool ended_ = false, timed_out_ = false;
  tbb::task_arena arena_;
  // Dynamic potential per destination target (nullptr where off), spec §7, on the world's static part
  // (or on the run's own where the world was built without it).
  std::deque<DynamicPotentialSetup> own_setups_;  // grows without moving its elements
  std::vector<std::unique_ptr<DynamicPotential>> dynamic_;
  long dynamic_interval_steps_ = 0;
  // Flow demand: next pedestrian per group, and those due but not yet placed (no room).
  struct Pending { int group, k; };
  std::vector<std::size_t> next_flow_;
  std::vector<Pending> pending_;
  std::vector<DensityAccumulator> density_;
};

ModelConfig seeded(ModelConfig config, std::uint64_t seed) {
  config.seed = seed;
  return config;
}

Run::Run(const World& world, const RunOptions& options)
    : world_(world),
      sc_(world.input),
      options_(options),
      types_(world.input.model.resolved_types()),
      rng_(hash_key(options.seed, kDemandStream, 0, 0)),
      model_(world.model_params, world.wall_index, bounding_box(world.input.geometry),
             seeded(world.model_config, options.seed)),
      placement_(bounding_box(world.input.geometry), 0.6),
      arena_(std::max(1, options.threads)) {
  const auto& areas = sc_.geometry.areas;
  for (std::size_t a = 0; a < areas.size(); ++a) {
    area_box_.push_back(bounding_box(areas[a].polygon));
    if (areas[a].kind == AreaKind::Measurement) measurement_areas_.push_back(static_cast<int>(a));
  }
  for (const PedestrianType& t : types_) max_radius_ = std::max(max_radius_, t.radius_max);
  placement_ = PlacementGrid(bounding_box(sc_.geometry), std::max(0.5, 2.0 * max_radius_));
  // validate() (scenario/validate.hpp) rejects these in a scenario; here they are preconditions.
  if (!(sc_.model.time_step_s > 0.0) || !std::isfinite(sc_.model.time_step_s))
    throw std::invalid_argument("simulate: the time step must be a positive number of seconds");
  if (sc_.geometry.lines.size() > kMaxCountingLines) throw std::invalid_argument("simulate: at most 32 counting lines");
  for (const CountingLine& l : sc_.geometry.lines) lines_.push_back({l.name, 0, 0, {}});
  resolve_demand();
}

void Run::resolve_demand() {
  if (!options_.route_counts.empty() && options_.route_counts.size() != sc_.demand.size())
    throw std::invalid_argument("simulate: route_counts must have one entry per demand group");
  if (!options_.route_of.empty() && options_.route_of.size() != sc_.demand.size())
    throw std::invalid_argument("simulate: route_of must have one entry per demand group");
  for (std::size_t g = 0; g < sc_.demand.size(); ++g) {
    const DemandGroup& d = sc_.demand[g];
    ResolvedGroup r;
    r.origin = world_.area_index(d.origin);
    r.destination = world_.destination_target(d.destinations);
    if (r.origin < 0 || r.destination < 0 || world_.fields[r.destination].spec().size() == 0)
      throw std::invalid_argument(fmt::format("simulate: group {} has an unknown origin or destination", g));
    for (std::size_t k = 0; k < d.routes.size(); ++k) {
      std::vector<int> seq;
      for (std::size_t j = 0; j < d.routes[k].areas.size(); ++j) {
        const int a = world_.area_index(d.routes[k].areas[j]);
        if (a < 0 || world_.fields[a].spec().size() == 0)
          throw std::invalid_argument(fmt::format("simulate: group {} route {} names an unknown area", g, k));
        seq.push_back(a);
      }
      // A route ends at the destination or, for a destination set, at one of its areas (its exit).
      const std::vector<int>& ends = world_.target_areas[r.destination];
      if (seq.empty() || std::find(ends.begin(), ends.end(), seq.back()) == ends.end()) seq.push_back(r.destination);
      r.routes.push_back(std::move(seq));
    }
    if (r.routes.empty()) r.routes.push_back({r.destination});
    const std::vector<TypeShare>& mix = d.mix;
    double cum = 0.0;
    for (std::size_t k = 0; k < mix.size(); ++k) {
      int found = -1;
      for (std::size_t t = 0; t < types_.size(); ++t)
        if (types_[t].name == mix[k].type) found = static_cast<int>(t);
      if (found < 0) throw std::invalid_argument(fmt::format("simulate: group {} names an unknown type", g));
      cum += std::max(0.0, mix[k].share);
      r.types.push_back(found);
      r.cumulative_share.push_back(cum);
    }
    if (!(cum > 0.0)) throw std::invalid_argument(fmt::format("simulate: group {} has no type share", g));
    r.times = scheduled_departures(d);
    r.flow = d.over_time();
    const int total = static_cast<int>(r.times.size());
    // Routes: given per pedestrian, or given counts or the group's shares (largest remainder), then
    // a seeded shuffle.
    if (g < options_.route_of.size() && !options_.route_of[g].empty()) {
      r.route_of = options_.route_of[g];
      if (static_cast<int>(r.route_of.size()) != total ||
          std::any_of(r.route_of.begin(), r.route_of.end(),
                      [&](int k) { return k < 0 || k >= static_cast<int>(r.routes.size()); }))
        throw std::invalid_argument(fmt::format("simulate: route_of of group {}: need {} route indices below {}", g,
                                                total, r.routes.size()));
      groups_.push_back(std::move(r));
      continue;
    }
    std::vector<int> counts;
    if (!options_.route_counts.empty()) {
      counts = options_.route_counts[g];
      const int sum = std::accumulate(counts.begin(), counts.end(), 0);
      // assign(1, total), not "= {total}": the latter draws a GCC 12 -Warray-bounds false positive.
      if (d.routes.empty() && counts.size() <= 1 && (counts.empty() || counts[0] == total)) counts.assign(1, total);
      if (counts.size() != r.routes.size() || sum != total || std::any_of(counts.begin(), counts.end(), [](int c) { return c < 0; }))
        throw std::invalid_argument(fmt::format("simulate: route_counts of group {}: need {} non-negative counts summing to {}",
                                                g, r.routes.size(), total));
    } else if (d.routes.empty()) {
      counts.assign(1, total);
    } else {
      std::vector<double> shares;
      for (const RouteChoice& rc : d.routes) shares.push_back(rc.share);
      counts = counts_from_shares(shares, total);
    }
    for (std::size_t k = 0; k < counts.size(); ++k) r.route_of.insert(r.route_of.end(), counts[k], static_cast<int>(k));
    shuffle(r.route_of, rng_);
    groups_.push_back(std::move(r));
  }
}

Run::Attributes Run::draw_attributes(int g, SplitMix64& rng) {
  const ResolvedGroup& r = groups_[g];
  const double u = rng.uniform() * r.cumulative_share.back();
  std::size_t t = 0;
  while (t + 1 < r.types.size() && u >= r.cumulative_share[t]) ++t;
  const int type = r.types[t];
  const PedestrianType& pt = types_[type];
  const double v0 = draw_speed(pt.speed, rng);
  return {type, v0, rng.uniform(pt.radius_min, pt.radius_max)};
}

bool Run::may_stand(int g, Vec2 p, double radius) const {
  const double needed = std::max(radius, model_.config().wall_clearance_m);
  return contains(sc_.geometry.areas[groups_[g].origin].polygon, p) && is_walkable(sc_.geometry, p) &&
         model_.walls().clearance(p, needed) >= needed;
}

bool Run::try_place(int g, int k, double time, int max_tries) {
  const Box box = area_box_[groups_[g].origin];
  // Attributes first, so that they do not depend on how many tries the position takes.
  const Attributes at = draw_attributes(g, rng_);
  for (int attempt = 0; attempt < max_tries; ++attempt) {
    const Vec2 p{rng_.uniform(box.min.x, box.max.x), rng_.uniform(box.min.y, box.max.y)};
    if (!may_stand(g, p, at.radius)) continue;
    if (!placement_.free(p, at.radius)) continue;
    placement_.add(p, at.radius);
    add_pedestrian(g, k, at, p, time);
    return true;
  }
  return false;
}

void Run::add_pedestrian(int g, int k, const Attributes& at, Vec2 p, double time) {
  add_pedestrian_on(g, groups_[g].route_of[k], groups_[g].times[k], at, p, time);
}

void Run::add_pedestrian_on(int g, int route, double scheduled_s, const Attributes& at, Vec2 p, double time) {
  const ResolvedGroup& r = groups_[g];
  PedestrianRecord rec;
  rec.id = static_cast<int>(records_.size());
  rec.group = g;
  rec.type = at.type;
  rec.route = sc_.demand[g].routes.empty() ? -1 : route;
  rec.v0 = at.v0;
  rec.radius = at.radius;
  rec.scheduled_s = scheduled_s;
  rec.created_s = time;
  // Pre-movement from its own counter-based stream (seed, id), so that groups without one draw
  // exactly what they drew before it existed.
  const DemandGroup& d = sc_.demand[g];
  if (d.premovement_max_s > 0.0)
    rec.premovement_s = d.premovement_min_s + (d.premovement_max_s - d.premovement_min_s) *
                                                  to_unit(hash_key(options_.seed, kPremovementStream,
                                                                   static_cast<std::uint64_t>(rec.id), 0));
  for (int m : measurement_areas_)
    if (inside_area(m, p)) rec.measurement_entry_s = time;
  const std::vector<int>* plan = &r.routes[std::max(0, route)];
  records_.push_back(rec);
  plan_.push_back(plan);
  waiting_spot_.push_back(p);
  Vec2 e = world_.fields[(*plan)[0]].direction(p);
  if (norm(e) == 0.0) e = {1.0, 0.0};
  agents_.add({.id = rec.id, .type = at.type, .destination = r.destination, .target = (*plan)[0], .leg = 0,
               .position = p, .velocity = {0.0, 0.0}, .desired = e, .v0 = at.v0, .radius = at.radius});
}

// Rejection sampling as long as it finds room (uniform, the low-density case); where it jams, the
// group is withdrawn and placed again on a relaxed hexagonal lattice (placement.hpp).
void Run::place_count_group(int g) {
  const std::size_t first = records_.size();
  const int n = static_cast<int>(groups_[g].times.size());
  int k = 0;
  while (k < n && try_place(g, k, 0.0, kMaxPlacementTries)) ++k;
  if (k == n) return;
  records_.resize(first), plan_.resize(first), waiting_spot_.resize(first);
  agents_.truncate(first);
  placement_.clear();
  std::vector<Disc> fixed;  // earlier groups' bodies
  for (std::size_t a = 0; a < agents_.position.size(); ++a) placement_.add(agents_.position[a], agents_.radius[a]), fixed.push_back({agents_.position[a], agents_.radius[a]});
  std::vector<Attributes> at;
  std::vector<double> radii;
  for (int j = 0; j < n; ++j) at.push_back(draw_attributes(g, rng_)), radii.push_back(at.back().radius);
  const ResolvedGroup& r = groups_[g];
  const auto [r_min, r_max, r_rms] = radii_of_mix(r, types_);
  const PlacementRule rule = [&](Vec2 p, double radius) { return may_stand(g, p, radius); };
  DensePlacementInput in;
  in.box = area_box_[r.origin];
  in.radii = radii;
  in.clearance = std::max(r_max, model_.config().wall_clearance_m) + 1e-9;
  in.min_spacing = densest_lattice_spacing(r_rms);
  in.fixed = fixed;
  const std::optional<std::vector<Vec2>> centres = place_dense(in, rule, rng_);
  if (!centres) {
    const DemandGroup& d = sc_.demand[g];
    const int capacity = static_cast<int>(hex_lattice_sites(in.box, in.min_spacing, in.clearance, rule, fixed).size());
    const double area = area_of(sc_.geometry.areas[r.origin].polygon);
    const std::string limit = fmt::format(
        "at most {} ({:.2f} P/m²) for radii {:g}-{:g} m (hexagonal lattice at spacing {:.3f} m, {:.0f} % of the "
        "floor covered, centres >= {:.2f} m from walls)",
        capacity, capacity / area, r_min, r_max, in.min_spacing, 100.0 * kJammingPackingFraction, in.clearance);
    throw PlacementError(g,
                        n > capacity ? fmt::format("{} pedestrians ({:.2f} P/m²) do not fit in origin '{}' ({:.1f} m²): {}",
                                                   n, n / area, d.origin, area, limit)
                                     : fmt::format("{} pedestrians ({:.2f} P/m²) could not be placed without overlap in origin "
                                                   "'{}' ({:.1f} m²), the relaxation did not converge; the lattice limit is {}",
                                                   n, n / area, d.origin, area, limit));
  }
  for (int j = 0; j < n; ++j) {
    placement_.add((*centres)[j], radii[j]);
    add_pedestrian(g, j, at[j], (*centres)[j], 0.0);
  }
}

AgentState Run::state() const {
  const std::span<const double> v0 = world_.stairs.empty() ? std::span<const double>(agents_.v0) : std::span<const double>(desired_speed_);
  return {agents_.id, agents_.position, agents_.velocity, agents_.desired, v0, agents_.radius, agents_.type};
}

AgentsView Run::view(double t, long step) const {
  AgentsView v;
  v.time_s = t, v.frame = step;
  v.id = agents_.id, v.position = agents_.position, v.velocity = agents_.velocity, v.v0 = agents_.v0, v.radius = agents_.radius, v.destination = agents_.destination;
  return v;
}

void Run::update_desired_directions() {
  const int n = static_cast<int>(agents_.id.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& range) {
    for (int a = range.begin(); a < range.end(); ++a) {
      const PedestrianRecord& rec = records_[agents_.id[a]];
      if (time_ < rec.created_s + rec.premovement_s - 1e-9) {
        // Still responding: it holds its place. The driving term v0·e then asks for the velocity
        // (spot − x)/1 s (capped at v0), so pushes and noise do not make it wander off.
        const Vec2 want = (1.0 / (agents_.v0[a] * kHoldPlaceTime_s)) * (waiting_spot_[agents_.id[a]] - agents_.position[a]);
        const double len = norm(want);
        agents_.desired[a] = len > 1.0 ? (1.0 / len) * want : want;
        continue;
      }
      // Heading for the final destination with the dynamic potential on: its direction (spec §7).
      const DynamicPotential* dp = dynamic_.empty() ? nullptr : dynamic_[agents_.target[a]].get();
      const Vec2 e = (dp && agents_.target[a] == agents_.destination[a]) ? dp->direction(agents_.position[a]) : world_.fields[agents_.target[a]].direction(agents_.position[a]);
      if (e.x != 0.0 || e.y != 0.0) agents_.desired[a] = e;  // keep the previous one where the field is flat
    }
  });
}

// On a stair the desired speed is the free speed times the stair's factor for the direction the
// pedestrian heads (docs/simulation.md, "Stairs"); the model's speed cap follows it. Off the stairs,
// and in plans without any, it is the free speed.
void Run::update_desired_speeds() {
  if (world_.stairs.empty()) return;
  const int n = static_cast<int>(agents_.size());
  desired_speed_.resize(agents_.size());
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& range) {
    for (int a = range.begin(); a < range.end(); ++a)
      desired_speed_[a] = agents_.v0[a] * world_.stairs.speed_factor(agents_.position[a], agents_.desired[a]);
  });
}

// Targets and routes after the move: a pedestrian switches to the next area of its plan when its
// centre first enters the current target; entering the last one is its arrival.
void Run::advance_targets(double t_next) {
  const int n = static_cast<int>(agents_.size());
  arrived_.assign(n, 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& range) {
    for (int a = range.begin(); a < range.end(); ++a) {
      const Vec2 q = pos_next_[a];
      const std::vector<int>& plan = *plan_[agents_.id[a]];
      for (;;) {
        if (agents_.leg[a] + 1 >= static_cast<int>(plan.size())) {
          // The last leg: entering any area of the destination (set) is the arrival.
          const int exit = entered_area(agents_.destination[a], q);
          if (exit < 0) break;
          arrived_[a] = 1;
          records_[agents_.id[a]].arrival_s = t_next;
          records_[agents_.id[a]].exit = exit;
          break;
        }
        if (entered_area(agents_.target[a], q) < 0) break;
        agents_.target[a] = plan[++agents_.leg[a]];
      }
    }
  });
}

// Measurement of the move: first entry on a measurement area, counting-line crossings.
void Run::measure(double t_next) {
  const int n = static_cast<int>(agents_.size());
  line_mask_.assign(n, 0);
  const auto& lines = sc_.geometry.lines;
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& range) {
    for (int a = range.begin(); a < range.end(); ++a) {
      const Vec2 p = agents_.position[a], q = pos_next_[a];
      PedestrianRecord& rec = records_[agents_.id[a]];
      if (std::isnan(rec.measurement_entry_s))
        for (int m : measurement_areas_)
          if (inside_area(m, q)) {
            rec.measurement_entry_s = t_next;
            break;
          }
      // Counting lines: the sides of p and q differ (on the line counts as right) and the crossing
      // point lies on the line segment.
      std::uint64_t mask = 0;
      for (std::size_t l = 0; l < lines.size(); ++l) {
        const Segment& s = lines[l].segment;
        const Vec2 e = s.b - s.a;
        const double sp = cross(e, p - s.a), sq = cross(e, q - s.a);
        if ((sp > 0.0) == (sq > 0.0)) continue;
        const double f = sp / (sp - sq);
        const Vec2 x = p + f * (q - p);
        const double u = dot(x - s.a, e) / dot(e, e);
        if (u < 0.0 || u > 1.0) continue;
        mask |= (1ull << (2 * l)) | (sp > 0.0 ? 0ull : (1ull << (2 * l + 1)));
      }
      line_mask_[a] = mask;
    }
  });
}

// Counts the crossings measured, takes over the moved positions and velocities, removes arrivals.
void Run::remove_arrivals() {
  const int n = static_cast<int>(agents_.id.size());
  for (int a = 0; a < n; ++a) {
    if (line_mask_[a] == 0) continue;
    for (std::size_t l = 0; l < lines_.size(); ++l) {
      if (!(line_mask_[a] & (1ull << (2 * l)))) continue;
      const int dir = (line_mask_[a] & (1ull << (2 * l + 1))) ? -1 : +1;
      lines_[l].crossings.push_back({time_, agents_.id[a], dir});
      (dir > 0 ? lines_[l].forward : lines_[l].backward)++;
    }
  }
  std::swap(agents_.position, pos_next_);
  std::swap(agents_.velocity, vel_next_);
  if (std::find(arrived_.begin(), arrived_.end(), 1) != arrived_.end()) agents_.remove(arrived_);
}

// Reorders the agent arrays by a 2 m cell (row-major, stable), so that neighbours and the field
// cells they read are close in memory. Deterministic; changes only tie-breaks between equidistant
// neighbours, never the thread-count independence.
void Run::sort_spatially() {
  const int n = static_cast<int>(agents_.id.size());
  if (n < 1000) return;  // everything fits in cache anyway
  const Box box = bounding_box(sc_.geometry);
  const double h = 2.0;
  const int nx = std::max(1, static_cast<int>(std::ceil((box.max.x - box.min.x) / h)) + 1);
  const int ny = std::max(1, static_cast<int>(std::ceil((box.max.y - box.min.y) / h)) + 1);
  std::vector<int> start(static_cast<std::size_t>(nx) * ny + 1, 0), key(n), order(n);
  for (int a = 0; a < n; ++a) {
    const int i = std::clamp(static_cast<int>((agents_.position[a].x - box.min.x) / h), 0, nx - 1);
    const int j = std::clamp(static_cast<int>((agents_.position[a].y - box.min.y) / h), 0, ny - 1);
    key[a] = j * nx + i;
    ++start[key[a] + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  for (int a = 0; a < n; ++a) order[start[key[a]]++] = a;
  agents_.permute(order);
}

bool Run::create_due_pedestrians() {
  // Flow groups: due pedestrians are placed at a free spot, or wait for the next step.
  bool all_created = true;
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    if (!groups_[g].flow) continue;
    while (next_flow_[g] < groups_[g].times.size() && groups_[g].times[next_flow_[g]] <= time_ + 1e-9)
      pending_.push_back({static_cast<int>(g), static_cast<int>(next_flow_[g]++)});
    if (next_flow_[g] < groups_[g].times.size()) all_created = false;
  }
  if (!pending_.empty()) {
    placement_.clear();
    for (std::size_t a = 0; a < agents_.size(); ++a) placement_.add(agents_.position[a], agents_.radius[a]);
    // In creation order; once one of a group finds no room this step, the rest of the group waits
    // without trying (a full origin, e.g. a train's batch, would otherwise cost every step
    // kMaxFlowTries draws per waiting pedestrian).
    std::vector<char> full(groups_.size(), 0);
    std::size_t kept = 0;
    for (const Pending& pd : pending_)
      if (full[pd.group] || !try_place(pd.group, pd.k, time_, kMaxFlowTries)) pending_[kept++] = pd, full[pd.group] = 1;
    pending_.resize(kept);
    if (!pending_.empty()) all_created = false;
  }
  return all_created;
}

void Run::update_dynamic_potentials(const AgentsView& now, long step) {
  if (dynamic_.empty() || step % dynamic_interval_steps_ != 0) return;
  for (std::size_t d = 0; d < dynamic_.size(); ++d)
    if (dynamic_[d]) dynamic_[d]->update(now, static_cast<int>(d));
}

void Run::record(const AgentsView& now, long step) {
  if (options_.trajectories && options_.trajectories->wants(step)) options_.trajectories->write(now);
  for (DensityAccumulator& acc : density_)
    if (acc.wants(time_)) acc.add(now);
}

void Run::move(long step) {
  pos_next_.resize(agents_.size());
  vel_next_.resize(agents_.size());
  model_.step(state(), step, {pos_next_, vel_next_});
}

void Run::start() {
  const double dt = sc_.model.time_step_s;
  for (double t : options_.density_times_s)
    density_.emplace_back(world_.grid, sc_.output.density.lattice_m, sc_.output.density.diameter_m, t,
                          sc_.output.density.average_s);
  // Count groups: everyone placed at t = 0, group by group.
  for (std::size_t g = 0; g < groups_.size(); ++g)
    if (!groups_[g].flow)
      place_count_group(static_cast<int>(g));
  sort_spatially();
  next_flow_.assign(groups_.size(), 0);
  // Dynamic potential: one per destination, recomputed every interval_s from the current state.
  if (options_.dynamic_potential || sc_.dynamic_potential.enabled) {
    dynamic_.resize(world_.fields.size());
    for (const ResolvedGroup& g : groups_)
      if (!dynamic_[g.destination]) {
        const std::optional<DynamicPotentialSetup>& built = world_.dynamic_potential[g.destination];
        const DynamicPotentialSetup* setup = built ? &*built : nullptr;
        if (!setup)
          setup = &own_setups_.emplace_back(dynamic_potential_setup(sc_.geometry, world_.walls, world_.target_polygons(g.destination),
                                                                    sc_.dynamic_potential, sc_.grid));
        dynamic_[g.destination] = std::make_unique<DynamicPotential>(*setup, world_.fields[g.destination]);
      }
    dynamic_interval_steps_ = std::max(1L, std::lround(sc_.dynamic_potential.interval_s / dt));
  }
}

bool Run::advance() {
  if (ended_) return false;
  const double dt = sc_.model.time_step_s;
  const long step = step_;
  time_ = step * dt;
  const bool all_created = create_due_pedestrians();
  if (all_created && agents_.empty()) {
    ended_ = true;
    return false;
  }
  if (time_ >= sc_.model.max_time_s - 1e-9) {
    timed_out_ = !agents_.empty();
    ended_ = true;
    return false;
  }
  const AgentsView now = view(time_, step);
  arena_.execute([&] {
    update_dynamic_potentials(now, step);
    update_desired_directions();
    update_desired_speeds();
  });
  record(now, step);
  arena_.execute([&] {
    move(step);
    advance_targets(time_ + dt);
    measure(time_ + dt);
  });
  time_ = (step + 1) * dt;
  remove_arrivals();
  if ((step + 1) % 50 == 0) sort_spatially();
  step_ = step + 1;
  return true;
}

bool Run::running() const {
  if (ended_) return false;
  // As advance() decides at its start: someone present or still to come, and time left.
  bool to_come = !pending_.empty();
  for (std::size_t g = 0; g < groups_.size(); ++g) to_come |= groups_[g].flow && next_flow_[g] < groups_[g].times.size();
  return (to_come || !agents_.empty()) && step_ * sc_.model.time_step_s < sc_.model.max_time_s - 1e-9;
}

RunResult Run::finish() {
  if (!running()) advance();  // the loop's last pass: it only creates who is due and ends the run
  RunResult result;
  result.timed_out = timed_out_;
  result.end_time_s = time_;
  result.present_at_end = static_cast<int>(agents_.size());
  result.pedestrians = std::move(records_);
  result.lines = std::move(lines_);
  for (const DensityAccumulator& acc : density_) result.density_maps.push_back(acc.result());
  return result;
}

int Run::add_agent(const AddedAgent& added) {
  if (ended_) throw std::logic_error("add_agent: the run has ended");
  const int g = added.group;
  if (g < 0 || g >= static_cast<int>(groups_.size()))
    throw std::invalid_argument(fmt::format("add_agent: no demand group {} (the scenario has {})", g, groups_.size()));
  const bool has_routes = !sc_.demand[g].routes.empty();
  const int route = added.route.value_or(has_routes ? 0 : -1);
  const int routes = static_cast<int>(groups_[g].routes.size());
  if (has_routes && (route < 0 || route >= routes))
    throw std::invalid_argument(fmt::format("add_agent: group {} has routes 0 to {}, not {}", g, routes - 1, route));
  if (!has_routes && route != -1)
    throw std::invalid_argument(fmt::format("add_agent: group {} has no routes (route -1: straight to its destination), not {}", g, route));
  // Attributes from the pedestrian's own stream (seed, id): adding one leaves the demand's draws as they were.
  SplitMix64 rng(hash_key(options_.seed, kAddedStream, records_.size(), 0));
  Attributes at = draw_attributes(g, rng);
  if (!(added.v0 >= 0.0 && added.v0 <= model_.config().max_v0))
    throw std::invalid_argument(fmt::format("add_agent: v0 {} m/s is not in [0, {}] (0: drawn from the group's mix; the "
                                            "largest desired speed of the scenario's types)", added.v0, model_.config().max_v0));
  if (!(added.radius >= 0.0 && added.radius <= max_radius_))
    throw std::invalid_argument(fmt::format("add_agent: radius {} m is not in [0, {}] (0: drawn from the group's mix; the "
                                            "largest radius of the scenario's types)", added.radius, max_radius_));
  if (added.v0 > 0.0) at.v0 = added.v0;
  if (added.radius > 0.0) at.radius = added.radius;
  const Vec2 p = added.position;
  if (!is_walkable(sc_.geometry, p)) throw std::invalid_argument(fmt::format("add_agent: ({}, {}) is not walkable", p.x, p.y));
  const double needed = std::max(at.radius, model_.config().wall_clearance_m), clearance = model_.walls().clearance(p, needed);
  if (clearance < needed)
    throw std::invalid_argument(fmt::format("add_agent: ({}, {}) is {:.3f} m from a wall, closer than {:.3f} m", p.x, p.y,
                                            clearance, needed));
  for (std::size_t a = 0; a < agents_.size(); ++a)
    if (norm(agents_.position[a] - p) < agents_.radius[a] + at.radius)
      throw std::invalid_argument(fmt::format("add_agent: a body of radius {:.3f} m at ({}, {}) overlaps pedestrian {} at "
                                              "({:.3f}, {:.3f})", at.radius, p.x, p.y, agents_.id[a],
                                              agents_.position[a].x, agents_.position[a].y));
  add_pedestrian_on(g, route, time_, at, p, time_);
  records_.back().premovement_s = 0.0;  // it walks at once
  return records_.back().id;
}

void Run::set_route(int id, int route) {
  const auto present = std::find(agents_.id.begin(), agents_.id.end(), id);
  if (present == agents_.id.end())
    throw std::invalid_argument(fmt::format("set_route: pedestrian {} is not walking (unknown, not yet created or arrived)", id));
  const int g = records_[id].group;
  const int routes = static_cast<int>(groups_[g].routes.size());
  if (sc_.demand[g].routes.empty())
    throw std::invalid_argument(fmt::format("set_route: pedestrian {}'s group {} has no routes", id, g));
  if (route < 0 || route >= routes)
    throw std::invalid_argument(fmt::format("set_route: group {} has routes 0 to {}, not {}", g, routes - 1, route));
  const std::size_t a = static_cast<std::size_t>(present - agents_.id.begin());
  plan_[id] = &groups_[g].routes[route];
  records_[id].route = route;
  agents_.leg[a] = 0;  // from the new route's first area (advance_targets skips it if already inside)
  agents_.target[a] = (*plan_[id])[0];
}

}  // namespace

struct Simulation::Impl {
  Impl(const World& world, RunOptions o) : options(std::move(o)), run(world, options) {}
  RunOptions options;  // before run, which keeps a reference to it
  Run run;
};

Simulation::Simulation(const World& world, RunOptions options) : impl_(std::make_unique<Impl>(world, std::move(options))) {
  impl_->run.start();
}
Simulation::~Simulation() = default;
bool Simulation::step() { return impl_->run.advance() && impl_->run.running(); }
bool Simulation::running() const { return impl_->run.running(); }
double Simulation::time_s() const { return impl_->run.time_s(); }
AgentsView Simulation::agents() const { return impl_->run.agents(); }
std::span<const int> Simulation::targets() const { return impl_->run.targets(); }
const std::vector<PedestrianRecord>& Simulation::pedestrians() const { return impl_->run.records(); }
int Simulation::add_agent(const AddedAgent& agent) { return impl_->run.add_agent(agent); }
void Simulation::set_route(int id, int route) { impl_->run.set_route(id, route); }
RunResult Simulation::finish() { return impl_->run.finish(); }

RunResult simulate(const World& world, const RunOptions& options) {
  Run run(world, options);
  run.start();
  while (run.advance()) {
  }
  return run.finish();
}

}  // namespace pedroute
