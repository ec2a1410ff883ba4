#include "study/replications.hpp"

#include <cmath>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "common/statistics.hpp"
#include "distributed/ranks.hpp"
#include "study/tail_diagnostics.hpp"

namespace pedroute {

MeanSd mean_sd(const std::vector<double>& values) {
  const SampleStats s = sample_stats(values);
  return {s.count > 0 ? s.mean : 0.0, s.count > 1 ? s.sd : 0.0};
}

RunSummary summarise(const RunResult& result, std::uint64_t seed) {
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
  return c;
}

namespace {

// Wire form of a run's summary (distributed/wire.hpp): every field, doubles bit for bit.
void encode_run_summary(WireWriter& w, const RunSummary& s) {
  w.u64(s.seed), w.i64(s.created), w.i64(s.arrived), w.u64(s.timed_out ? 1 : 0);
  w.f64(s.mean_travel_time_s), w.f64(s.last_arrival_s), w.f64(s.mean_measured_travel_time_s);
  w.i64s(s.line_totals);
  w.f64(s.speed_arrival_correlation), w.f64(s.last_decile_speed_ratio);
}

RunSummary decode_run_summary(WireReader& r) {
  RunSummary s;
  s.seed = r.u64(), s.created = static_cast<int>(r.i64()), s.arrived = static_cast<int>(r.i64());
  s.timed_out = r.u64() != 0;
  s.mean_travel_time_s = r.f64(), s.last_arrival_s = r.f64(), s.mean_measured_travel_time_s = r.f64();
  s.line_totals = r.i64s();
  s.speed_arrival_correlation = r.f64(), s.last_decile_speed_ratio = r.f64();
  return s;
}

}  // namespace

ColumnResult run_replications(const World& world, const RunOptions& base, int runs, std::uint64_t first_seed,
                              int threads, const std::function<void()>& on_run_done) {
  ColumnResult column;
  column.runs.resize(static_cast<std::size_t>(runs));
  // Under mpirun this rank runs its share of the seeds; share_results then gives every rank all runs.
  const Ranks ranks = world_ranks();
  tbb::task_arena arena(std::max(1, threads));
  arena.execute([&] {
    tbb::parallel_for(0, runs, [&](int r) {
      if (!ranks.owns(r)) return;
      RunOptions options = base;
      options.seed = first_seed + static_cast<std::uint64_t>(r);
      options.threads = 1;
      options.trajectories = nullptr;  // a shared sink would mix runs
      column.runs[static_cast<std::size_t>(r)] = summarise(simulate(world, options), options.seed);
      if (on_run_done) on_run_done();
    });
  });
  share_results<RunSummary>(column.runs, ranks, encode_run_summary, decode_run_summary);
  return reduce_column(std::move(column.runs));
}

}  // namespace pedroute
