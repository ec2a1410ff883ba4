#include "assign/class_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <fmt/format.h>

#include "assign/significant_gap.hpp"
#include "distributed/ranks.hpp"

namespace pedroute {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool known(double t) { return std::isfinite(t); }

// Wire form of one replication's costs (distributed/wire.hpp), doubles bit for bit.
void encode_costs(WireWriter& w, const std::vector<RouteCosts>& classes) {
  w.i64(static_cast<std::int64_t>(classes.size()));
  for (const RouteCosts& c : classes)
    w.f64s(c.mean_travel_time_s), w.i64s(c.arrived), w.f64(c.mean_global_s), w.f64(c.last_arrival_s);
}

std::vector<RouteCosts> decode_costs(WireReader& r) {
  std::vector<RouteCosts> classes(static_cast<std::size_t>(r.i64()));
  for (RouteCosts& c : classes)
    c.mean_travel_time_s = r.f64s(), c.arrived = r.i64s(), c.mean_global_s = r.f64(), c.last_arrival_s = r.f64();
  return classes;
}

// The class's record of iteration k from its replications (pooled in index order).
IterationRecord class_record(int k, int R, double z, int probe, const std::vector<double>& shares,
                             std::vector<int> counts, const std::vector<RouteCosts>& runs) {
  const int n_routes = static_cast<int>(shares.size());
  IterationRecord rec;
  rec.iteration = k;
  rec.shares = shares;
  rec.counts = std::move(counts);
  const RouteCosts pooled = pool_replications(runs, n_routes);
  rec.mean_travel_time_s = pooled.mean_travel_time_s;
  rec.arrived = pooled.arrived;
  for (int r = 0; r < n_routes; ++r)
    if (rec.counts[r] <= 0) rec.mean_travel_time_s[r] = kNaN;
  double sum = 0.0;
  long arrived = 0;
  for (int r = 0; r < n_routes; ++r) {
    if (!known(rec.mean_travel_time_s[r])) continue;
    sum += rec.mean_travel_time_s[r] * rec.arrived[r];
    arrived += rec.arrived[r];
  }
  rec.overall_mean_s = arrived > 0 ? sum / static_cast<double>(arrived) : kNaN;
  rec.spread_s = travel_time_spread(rec.counts, rec.mean_travel_time_s);
  rec.relative_gap = relative_gap(rec.counts, rec.mean_travel_time_s);
  rec.standard_error_s = route_standard_errors(runs, n_routes);
  const GapMeasures g = gap_measures({gap_terms(rec.counts, rec.mean_travel_time_s, rec.standard_error_s, z, probe)});
  rec.significant_gap = g.significant;
  rec.noise_floor = g.noise_floor;
  rec.mean_global_s = pooled.mean_global_s;
  rec.last_arrival_s = pooled.last_arrival_s;
  rec.runs = k * R;
  return rec;
}

// Gap of the classes `which` of one iteration.
double gap_of(const std::vector<IterationRecord>& classes, const std::vector<int>& which) {
  std::vector<std::vector<int>> counts;
  std::vector<std::vector<double>> times;
  for (int c : which) {
    counts.push_back(classes[c].counts);
    times.push_back(classes[c].mean_travel_time_s);
  }
  return classes_relative_gap(counts, times);
}

// The iteration's record over all classes: each class's record, then the aggregates.
ClassIterationRecord iteration_record(int k, int R, double z, int probe, const std::vector<std::vector<double>>& shares,
                                      const std::vector<std::vector<int>>& counts,
                                      const std::vector<std::vector<RouteCosts>>& runs,
                                      const std::vector<std::vector<int>>& classes_of_group) {
  const int n_classes = static_cast<int>(shares.size());
  ClassIterationRecord rec;
  rec.iteration = k;
  rec.runs = k * R;
  std::vector<GapTerms> terms;
  std::vector<int> all_classes;
  for (int c = 0; c < n_classes; ++c) {
    std::vector<RouteCosts> of_class;
    for (const std::vector<RouteCosts>& r : runs) {
      if (static_cast<int>(r.size()) != n_classes)
        throw std::invalid_argument("assignment: a run returned the wrong number of classes");
      of_class.push_back(r[c]);
    }
    rec.classes.push_back(class_record(k, R, z, probe, shares[c], counts[c], of_class));
    const IterationRecord& cr = rec.classes.back();
    terms.push_back(gap_terms(cr.counts, cr.mean_travel_time_s, cr.standard_error_s, z, probe));
    all_classes.push_back(c);
  }
  double sum = 0.0;
  long arrived = 0;
  for (const IterationRecord& cr : rec.classes) {
    for (std::size_t r = 0; r < cr.arrived.size(); ++r) {
      if (!known(cr.mean_travel_time_s[r])) continue;
      sum += cr.mean_travel_time_s[r] * cr.arrived[r];
      arrived += cr.arrived[r];
    }
  }
  rec.overall_mean_s = arrived > 0 ? sum / static_cast<double>(arrived) : kNaN;
  rec.relative_gap = gap_of(rec.classes, all_classes);
  const GapMeasures g = gap_measures(terms);
  rec.significant_gap = g.significant;
  rec.noise_floor = g.noise_floor;
  for (const std::vector<int>& which : classes_of_group) rec.group_gap.push_back(gap_of(rec.classes, which));
  rec.mean_global_s = rec.classes.front().mean_global_s;
  rec.last_arrival_s = rec.classes.front().last_arrival_s;
  return rec;
}

// Why a better method stopped with R ≥ 2, with the size of the noise it stopped within.
std::string within_noise_reason(const ClassIterationRecord& rec, double z) {
  return fmt::format(
      "relative gap within its noise (significant gap ≤ gap_tolerance, z = {:g}, probe pedestrians exempt; raw gap "
      "{:.4f}, noise floor {:.4f}) in consecutive iterations",
      z, rec.relative_gap, rec.noise_floor);
}

}  // namespace

double classes_relative_gap(const std::vector<std::vector<int>>& counts, const std::vector<std::vector<double>>& times) {
  double excess = 0.0, total = 0.0;
  bool any = false;
  for (std::size_t c = 0; c < counts.size(); ++c) {
    double t_min = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < counts[c].size(); ++r)
      if (counts[c][r] > 0 && known(times[c][r])) t_min = std::min(t_min, times[c][r]);
    if (!std::isfinite(t_min)) continue;
    any = true;
    for (std::size_t r = 0; r < counts[c].size(); ++r) {
      if (counts[c][r] <= 0 || !known(times[c][r])) continue;
      excess += counts[c][r] * (times[c][r] - t_min);
      total += counts[c][r] * times[c][r];
    }
  }
  if (!any) return kNaN;
  return total > 0.0 ? excess / total : 0.0;
}

AssignmentResult ClassAssignmentResult::class_result(int c) const {
  AssignmentResult r;
  r.method = method;
  r.init = init;
  r.total_pedestrians = class_pedestrians.at(c);
  r.replications = replications;
  for (const ClassIterationRecord& it : iterations) r.iterations.push_back(it.classes.at(c));
  r.converged = converged;
  r.stop_reason = stop_reason;
  r.final_shares = final_shares.at(c);
  r.final_counts = final_counts.at(c);
  return r;
}

ClassAssignmentResult assign_classes(const AssignmentSettings& settings, const std::vector<ClassDemand>& classes,
                                     const ClassRunFunction& run, std::uint64_t base_seed, int threads,
                                     const ClassProgressCallback& progress, const MethodParameters& parameters) {
  if (classes.empty()) throw std::invalid_argument("assignment: no class to assign");
  for (const ClassDemand& d : classes) {
    if (d.initial.empty()) throw std::invalid_argument("assignment: need at least one route");
    if (d.pedestrians <= 0) throw std::invalid_argument("assignment: need at least one pedestrian");
  }
  if (settings.replications < 1 || settings.max_iterations < 1)
    throw std::invalid_argument("assignment: replications and max_iterations must be ≥ 1");
  if (!run) throw std::invalid_argument("assignment: no run function");

  const int n_classes = static_cast<int>(classes.size());
  const bool seed_method = settings.method == AssignmentMethod::Seed;
  const int min_count = seed_method ? 0 : parameters.min_pedestrians_per_route;
  ClassAssignmentResult result;
  result.method = settings.method;
  result.init = settings.init;
  result.replications = settings.replications;
  result.min_pedestrians_per_route = min_count;
  std::vector<std::vector<int>> classes_of_group;  // per entry of result.groups
  std::vector<std::vector<double>> shares;
  for (int c = 0; c < n_classes; ++c) {
    const ClassDemand& d = classes[c];
    const auto at = std::find(result.groups.begin(), result.groups.end(), d.group);
    const std::size_t entry = static_cast<std::size_t>(at - result.groups.begin());
    if (at == result.groups.end()) {
      result.groups.push_back(d.group);
      classes_of_group.emplace_back();
    }
    classes_of_group[entry].push_back(c);
    result.class_pedestrians.push_back(d.pedestrians);
    shares.push_back(floor_shares(d.initial, static_cast<double>(min_count) / d.pedestrians));
  }
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  const Ranks ranks = world_ranks();
  std::vector<MethodState> state(n_classes);
  std::vector<int> gap_streak(n_classes, 0);
  const int R = settings.replications;
  for (int k = 1; k <= settings.max_iterations; ++k) {
    std::vector<std::vector<int>> counts(n_classes);
    for (int c = 0; c < n_classes; ++c) counts[c] = shares_to_counts(shares[c], classes[c].pedestrians, min_count);

    // Each replication writes its own slot; pooling runs in index order, so the result does not
    // depend on the number of threads. Under mpirun this rank runs its share of the replications;
    // share_results then gives every rank all of them, so every rank updates the shares identically.
    std::vector<std::vector<RouteCosts>> runs(R);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<int>(0, R, 1), [&](const tbb::blocked_range<int>& range) {
        for (int i = range.begin(); i != range.end(); ++i)
          if (ranks.owns(i)) runs[i] = run(counts, replication_seed(base_seed, k, i, parameters.common_random_numbers));
      });
    });
    share_results<std::vector<RouteCosts>>(runs, ranks, encode_costs, decode_costs);

    const ClassIterationRecord rec =
        iteration_record(k, R, parameters.gap_noise_z, min_count, shares, counts, runs, classes_of_group);
    result.iterations.push_back(rec);
    if (progress) progress(result.iterations.back());

    bool stop = true;
    for (int c = 0; c < n_classes; ++c) {
      const IterationRecord& cr = rec.classes[c];
      if (seed_method) {
        // A known overall mean = someone arrived on a loaded route.
        stop = stop && known(cr.overall_mean_s) && cr.spread_s <= settings.spread_tolerance_s;
      } else {
        // The significant gap: with R = 1 it is the raw gap (no spread to judge the noise by).
        const bool quiet = !known(cr.noise_floor) ||
                           cr.noise_floor <= parameters.max_noise_floor_ratio * settings.gap_tolerance;
        gap_streak[c] = known(cr.significant_gap) && cr.significant_gap <= settings.gap_tolerance && quiet
                            ? gap_streak[c] + 1
                            : 0;
        stop = stop && gap_streak[c] >= parameters.consecutive_gap_iterations;
      }
    }
    if (stop) {
      result.converged = true;
      result.stop_reason = seed_method ? "spread of loaded routes' mean travel times ≤ spread_tolerance_s"
                           : R < 2   ? "relative gap ≤ gap_tolerance in consecutive iterations (probe pedestrians "
                                       "exempt; one replication: no noise estimate)"
                                     : within_noise_reason(rec, parameters.gap_noise_z);
      break;
    }
    if (k == settings.max_iterations) break;
    for (int c = 0; c < n_classes; ++c)
      shares[c] = next_shares(settings.method, parameters, shares[c], counts[c], rec.classes[c].mean_travel_time_s, k,
                              classes[c].pedestrians, state[c]);
  }
  if (!result.converged) result.stop_reason = "max_iterations reached";
  for (const IterationRecord& cr : result.iterations.back().classes) {
    result.final_shares.push_back(cr.shares);
    result.final_counts.push_back(cr.counts);
  }
  return result;
}

std::string noise_warning(const ClassAssignmentResult& result, double gap_tolerance) {
  if (result.iterations.empty() || result.method == AssignmentMethod::Seed || !(gap_tolerance > 0.0)) return {};
  double floor = 0.0;
  for (const IterationRecord& c : result.iterations.back().classes)
    if (known(c.noise_floor)) floor = std::max(floor, c.noise_floor);
  if (!(floor > 3.0 * gap_tolerance)) return {};
  const double ratio = floor / (2.0 * gap_tolerance);
  const int needed = static_cast<int>(std::ceil(result.replications * ratio * ratio));
  return fmt::format(
      "noise floor {:.4f} is {:.1f}× gap_tolerance {:g}: a gap within this noise says little; about {} "
      "replications per iteration would bring it to 2× gap_tolerance",
      floor, floor / gap_tolerance, gap_tolerance, needed);
}

}  // namespace pedroute
