#include "study/replications.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "common/statistics.hpp"
#include "distributed/ranks.hpp"
#include "outputs/run_results.hpp"
#include "study/tail_diagnostics.hpp"

namespace pedroute {

MeanSd mean_sd(const std::vector<double>& values) {
  const SampleStats s = sample_stats(values);
  return {s.count > 0 ? s.mean : 0.0, s.count > 1 ? s.sd : 0.0};
}

RunSummary summarise(const RunResult& result, std::uint64_t seed, const std::vector<int>& exits) {
  RunSummary s;
  s.seed = seed;
  s.created = static_cast<int>(result.pedestrians.size());
  for (const PedestrianRecord& p : result.pedestrians)
    if (!std::isnan(p.arrival_s)) ++s.arrived;
  s.timed_out = result.timed_out;
  s.mean_travel_time_s = result.mean_travel_time_s();
  s.last_arrival_s = result.last_arrival_s();
  s.mean_measured_travel_time_s = result.mean_measured_travel_time_s();
  for (const LineCounts& line : result.lines) s.line_totals.push_back(line.forward + line.backward);
  const TailDiagnostics tail = tail_diagnostics(result);
  s.speed_arrival_correlation = tail.speed_arrival_correlation;
  s.last_decile_speed_ratio = tail.last_decile_speed_ratio;
  int groups = 0;
  for (const PedestrianRecord& p : result.pedestrians) groups = std::max(groups, p.group + 1);
  std::vector<std::vector<double>> by_group(static_cast<std::size_t>(groups)), by_exit(exits.size());
  for (const PedestrianRecord& p : result.pedestrians) {
    if (std::isnan(p.arrival_s)) continue;
    by_group[static_cast<std::size_t>(p.group)].push_back(p.arrival_s - p.created_s);
    for (std::size_t e = 0; e < exits.size(); ++e)
      if (p.exit == exits[e]) by_exit[e].push_back(p.arrival_s - p.created_s);
  }
  for (const auto& times : by_group) s.group_mean_travel_time_s.push_back(sample_stats(times).mean);
  for (const auto& times : by_exit) {
    s.exit_arrived.push_back(static_cast<int>(times.size()));
    s.exit_mean_travel_time_s.push_back(sample_stats(times).mean);
  }
  return s;
}

ColumnResult reduce_column(std::vector<RunSummary> runs) {
  ColumnResult c;
  c.runs = std::move(runs);
  std::vector<double> average, last, correlation, speed_ratio;
  for (const RunSummary& s : c.runs) {
    average.push_back(s.mean_travel_time_s);
    last.push_back(s.last_arrival_s);
    correlation.push_back(s.speed_arrival_correlation);
    speed_ratio.push_back(s.last_decile_speed_ratio);
  }
  c.average = mean_sd(average);
  c.last = mean_sd(last);
  c.speed_arrival_correlation = mean_sd(correlation);
  c.last_decile_speed_ratio = mean_sd(speed_ratio);
  const std::size_t lines = c.runs.empty() ? 0 : c.runs.front().line_totals.size();
  for (std::size_t l = 0; l < lines; ++l) {
    std::vector<double> totals;
    for (const RunSummary& s : c.runs) totals.push_back(s.line_totals[l]);
    c.line_totals.push_back(mean_sd(totals));
  }
  // Per group and per exit: over the runs where the value exists.
  auto column_of = [&](auto field, std::size_t k) {
    std::vector<double> v;
    for (const RunSummary& s : c.runs) {
      const auto& values = field(s);
      if (k < values.size() && std::isfinite(static_cast<double>(values[k]))) v.push_back(static_cast<double>(values[k]));
    }
    return v.empty() ? MeanSd{NAN, NAN} : mean_sd(v);
  };
  const RunSummary* first = c.runs.empty() ? nullptr : &c.runs.front();
  for (std::size_t g = 0; first && g < first->group_mean_travel_time_s.size(); ++g)
    c.group_average.push_back(column_of([](const RunSummary& s) -> const auto& { return s.group_mean_travel_time_s; }, g));
  for (std::size_t e = 0; first && e < first->exit_arrived.size(); ++e) {
    c.exit_arrived.push_back(column_of([](const RunSummary& s) -> const auto& { return s.exit_arrived; }, e));
    c.exit_average.push_back(column_of([](const RunSummary& s) -> const auto& { return s.exit_mean_travel_time_s; }, e));
  }
  return c;
}

namespace {

// Wire form of a run's summary (distributed/wire.hpp): every field, doubles bit for bit.
void encode_run_summary(WireWriter& w, const RunSummary& s) {
  w.u64(s.seed), w.i64(s.created), w.i64(s.arrived), w.u64(s.timed_out ? 1 : 0);
  w.f64(s.mean_travel_time_s), w.f64(s.last_arrival_s), w.f64(s.mean_measured_travel_time_s);
  w.i64s(s.line_totals);
  w.f64(s.speed_arrival_correlation), w.f64(s.last_decile_speed_ratio);
  w.f64s(s.group_mean_travel_time_s), w.i64s(s.exit_arrived), w.f64s(s.exit_mean_travel_time_s);
}

RunSummary decode_run_summary(WireReader& r) {
  RunSummary s;
  s.seed = r.u64(), s.created = static_cast<int>(r.i64()), s.arrived = static_cast<int>(r.i64());
  s.timed_out = r.u64() != 0;
  s.mean_travel_time_s = r.f64(), s.last_arrival_s = r.f64(), s.mean_measured_travel_time_s = r.f64();
  s.line_totals = r.i64s();
  s.speed_arrival_correlation = r.f64(), s.last_decile_speed_ratio = r.f64();
  s.group_mean_travel_time_s = r.f64s(), s.exit_arrived = r.i64s(), s.exit_mean_travel_time_s = r.f64s();
  return s;
}

}  // namespace

ColumnResult run_replications(const World& world, const RunOptions& base, int runs, std::uint64_t first_seed,
                              int threads, const std::function<void()>& on_run_done) {
  ColumnResult column;
  column.runs.resize(static_cast<std::size_t>(runs));
  // Under mpirun this rank runs its share of the seeds; share_results then gives every rank all runs.
  const Ranks ranks = world_ranks();
  const std::vector<int> exits = destination_areas(world);
  tbb::task_arena arena(std::max(1, threads));
  arena.execute([&] {
    tbb::parallel_for(0, runs, [&](int r) {
      if (!ranks.owns(r)) return;
      RunOptions options = base;
      options.seed = first_seed + static_cast<std::uint64_t>(r);
      options.threads = 1;
      options.trajectories = nullptr;  // a shared sink would mix runs
      column.runs[static_cast<std::size_t>(r)] = summarise(simulate(world, options), options.seed, exits);
      if (on_run_done) on_run_done();
    });
  });
  share_results<RunSummary>(column.runs, ranks, encode_run_summary, decode_run_summary);
  return reduce_column(std::move(column.runs));
}

}  // namespace pedroute
