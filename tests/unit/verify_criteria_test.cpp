// The verification suite's criteria helpers against independent values: the Kolmogorov–Smirnov
// distance of samples whose value is known analytically, its tabulated critical values, Weidmann's
// relation at its end points, flows of evenly spaced crossings, interval checks and verdicts, and
// the wall-crossing recorder on a hand-made step through a wall, and the single-file and corridor
// bands against the data files they are copied from.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/data_files.hpp"
#include "verify/bottleneck_experiment.hpp"
#include "verify/corridor_band.hpp"
#include "verify/recorder.hpp"
#include "verify/single_file_band.hpp"
#include "verify/start_positions.hpp"
#include "verify/statistics.hpp"
#include "verify/verdict.hpp"

namespace pedroute::verify {
namespace {

using test_support::data_file_numbers;
using test_support::data_file_rows;

TEST(VerifySingleFile, BandIsTheDataFileAndOrdered) {
  // The compiled band is docs/data/rimea16-band.csv, row for row (scripts/rimea16_band writes it).
  const auto rows = data_file_numbers("rimea16-band.csv");
  ASSERT_FALSE(rows.empty());
  const auto band = single_file_band();
  ASSERT_EQ(band.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 6u);
    EXPECT_DOUBLE_EQ(band[k].rho_min, rows[k][0]);
    EXPECT_DOUBLE_EQ(band[k].rho_max, rows[k][1]);
    EXPECT_DOUBLE_EQ(band[k].v10, rows[k][3]);
    EXPECT_DOUBLE_EQ(band[k].v50, rows[k][4]);
    EXPECT_DOUBLE_EQ(band[k].v90, rows[k][5]);
    EXPECT_LE(band[k].v10, band[k].v50);
    EXPECT_LE(band[k].v50, band[k].v90);
    EXPECT_GE(rows[k][2], 50.0);  // points in the bin
    if (k > 0) {
      EXPECT_DOUBLE_EQ(band[k].rho_min, band[k - 1].rho_max);  // contiguous bins
    }
  }
}

// The ring's spread of free speeds is docs/data/rimea16-free-runs.csv's: the per-run sds pooled, weighted by
// points. It lies below the pooled sd of all runs' points (which adds the spread of the runs' means).
TEST(VerifySingleFile, WithinRunSpreadIsTheDataFiles) {
  double points = 0.0, sum = 0.0, sum_sq_within = 0.0, sum_sq_means = 0.0;
  int runs = 0;
  for (const auto& row : data_file_rows("rimea16-free-runs.csv")) {
    const double w = std::stod(row[1]), m = std::stod(row[2]), s = std::stod(row[3]);
    EXPECT_GE(w, 50.0) << row[0];
    points += w, sum += w * m, sum_sq_within += w * s * s, sum_sq_means += w * m * m;
    ++runs;
  }
  ASSERT_GE(runs, 10);
  const double within = std::sqrt(sum_sq_within / points);
  EXPECT_NEAR(single_file_within_run_free_speed_sd(), within, 5e-4);
  // Pooled variance = within-run variance + the variance of the runs' means (weighted by points).
  const double grand = sum / points;
  const double pooled = std::sqrt(within * within + sum_sq_means / points - grand * grand);
  EXPECT_LT(within, pooled);
  // The band's free bin is those same points: its (v90 - v10) / 2.563 is a normal's reading of the pooled sd.
  const SingleFileBin& free = single_file_band()[1];
  ASSERT_EQ(free.rho_min, 0.2);
  EXPECT_NEAR((free.v90 - free.v10) / 2.563, pooled, 0.02);
}

// rimea-16's ring is the CroMa oval: every N of the series gives the same length, N times the mean
// Voronoi cell (the cells tile the ring), and the compiled length is that file's.
TEST(VerifySingleFile, RingIsTheExperimentsOval) {
  const auto rows = data_file_rows("rimea16-croma-rings.csv");
  ASSERT_GE(rows.size(), 8u);
  for (const auto& r : rows) {
    EXPECT_NEAR(std::stod(r[2]), single_file_experiment_ring_length_m(), 0.02) << "N = " << r[0];
    EXPECT_NEAR(std::stod(r[3]), std::stod(r[0]) / std::stod(r[2]), 1e-3) << "N = " << r[0];
  }
  // The compiled rings (N, mean speed, how evenly spread) are the file's rows.
  const auto compiled = single_file_experiment_rings();
  ASSERT_EQ(compiled.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(compiled[k].n, std::stoi(rows[k][0]));
    EXPECT_DOUBLE_EQ(compiled[k].mean_v, std::stod(rows[k][4])) << "N = " << rows[k][0];
    EXPECT_DOUBLE_EQ(compiled[k].even_share, std::stod(rows[k][6])) << "N = " << rows[k][0];
    EXPECT_GT(compiled[k].even_share, 0.0);
    EXPECT_LE(compiled[k].even_share, 1.0);
  }
  // A fuller ring walks slower (the runs' mean speeds fall with N).
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (std::stod(rows[k][0]) >= std::stod(rows[k - 1][0]) + 3) {
      EXPECT_LT(std::stod(rows[k][4]), std::stod(rows[k - 1][4])) << "N = " << rows[k][0];
    }
  }
}

// The ring's free speeds are docs/data/uo-person-speeds.csv's: the persons' mean speeds pooled over the
// runs (weighted mean; pooled within-run sd). Each person's own fluctuation over 4 m is smaller than the
// spread between persons: the spread is between persons, as a population's should be.
TEST(VerifySingleFile, FreeSpeedsAreThePersonsOfTheDataFile) {
  const auto rows = data_file_rows("uo-person-speeds.csv");
  ASSERT_EQ(rows.size(), 3u);
  double n = 0.0, sum = 0.0, sum_sq = 0.0;
  for (const auto& r : rows) {
    const double persons = std::stod(r[2]), mean = std::stod(r[3]), between = std::stod(r[4]), within = std::stod(r[5]);
    EXPECT_GE(persons, 50.0) << r[0];
    EXPECT_LT(within, 0.5 * between) << r[0];
    n += persons, sum += persons * mean, sum_sq += (persons - 1.0) * between * between;
  }
  EXPECT_NEAR(persons_free_speeds().mean, sum / n, 5e-4);
  EXPECT_NEAR(persons_free_speeds().sd, std::sqrt(sum_sq / (n - static_cast<double>(rows.size()))), 5e-4);
}

// The measured bottlenecks beside the bottleneck band are docs/data/bottleneck-experiments.csv
// (scripts/bottleneck_experiment writes it), and each run's numbers hold together: specific flow = flow /
// width, and the hydrodynamic relation J = ρ·v·b from independent measurements (a counting line; the gap).
TEST(VerifyBottleneckExperiment, IsTheDataFileAndConsistent) {
  std::vector<std::pair<std::string, std::vector<double>>> rows;
  for (const auto& cells : data_file_rows("bottleneck-experiments.csv")) {
    std::vector<double> row;
    for (std::size_t c = 1; c < cells.size(); ++c) row.push_back(std::stod(cells[c]));
    rows.emplace_back(cells[0], row);
  }
  const auto runs = bottleneck_experiments();
  ASSERT_EQ(runs.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const BottleneckExperiment& e = runs[k];
    const std::vector<double>& v = rows[k].second;
    ASSERT_EQ(v.size(), 13u);
    EXPECT_EQ(e.run, rows[k].first);
    EXPECT_EQ(e.persons, static_cast<int>(v[0]));
    EXPECT_DOUBLE_EQ(e.width_m, v[1]);
    EXPECT_DOUBLE_EQ(e.length_m, v[2]);
    EXPECT_DOUBLE_EQ(e.flow_p_per_s, v[3]);
    EXPECT_DOUBLE_EQ(e.specific_flow_p_per_ms, v[4]);
    EXPECT_DOUBLE_EQ(e.density_in_bottleneck_p_per_m2, v[5]);
    EXPECT_DOUBLE_EQ(e.speed_in_bottleneck_m_per_s, v[6]);
    EXPECT_DOUBLE_EQ(e.start_density_p_per_m2, v[7]);
    EXPECT_DOUBLE_EQ(e.waiting_area.min.x, v[8]);
    EXPECT_DOUBLE_EQ(e.waiting_area.max.x, v[9]);
    EXPECT_DOUBLE_EQ(e.waiting_area.min.y, v[10]);
    EXPECT_DOUBLE_EQ(e.waiting_area.max.y, v[11]);
    EXPECT_DOUBLE_EQ(e.order_rho, v[12]);
    EXPECT_GT(e.order_rho, 0.0);  // a crowd at a bottleneck passes roughly nearest first
    EXPECT_LE(e.order_rho, 1.0);
    EXPECT_NEAR(e.specific_flow_p_per_ms, e.flow_p_per_s / e.width_m, 1e-3) << e.run;
    EXPECT_NEAR(e.density_in_bottleneck_p_per_m2 * e.speed_in_bottleneck_m_per_s * e.width_m, e.flow_p_per_s,
                0.05 * e.flow_p_per_s) << e.run;
  }
}

// The order kept through a bottleneck: 6 pedestrians start at 1 ... 6 m from the gap, in the waiting area
// (y > 0) but for the last, and cross nearest first except the two at 3 and 4 m, who swap; the one at 5 m
// never crosses. Over the 4 who count, ranks (1, 2, 3, 4) against (1, 2, 4, 3): ρ = 1 − 6·2/(4·15) = 0.8.
TEST(VerifyBottleneckExperiment, OrderKeptIsTheRankCorrelationOfStartDistanceAndCrossing) {
  RunResult run;
  std::vector<Vec2> start;
  LineCounts line;
  const double crossing[] = {10.0, 11.0, 13.0, 12.0, NAN, 9.0};
  for (int k = 0; k < 6; ++k) {
    PedestrianRecord p;
    p.id = k, p.v0 = 1.0 + 0.1 * k;
    run.pedestrians.push_back(p);
    start.push_back({0.0, k < 5 ? 1.0 + k : -6.0});
    if (!std::isnan(crossing[k])) line.crossings.push_back({crossing[k], k, +1});
  }
  run.lines.push_back(line);
  const OrderKept kept = order_kept(run, 0, start, Box{{-1.0, 0.0}, {1.0, 10.0}}, {0.0, 0.0});
  EXPECT_NEAR(kept.rho, 0.8, 1e-12);
  EXPECT_NEAR(kept.with_v0, 0.8, 1e-12);  // v0 rises with the start distance here
}

// Several sinks on one run: each gets exactly the frames it asks for.
TEST(VerifyBottleneckExperiment, FrameSinksGiveEachSinkItsFrames) {
  StartPositions start;
  struct Count final : FrameSink {
    int frames = 0;
    bool wants(long step) const override { return step % 2 == 1; }
    void write(const AgentsView&) override { ++frames; }
  } odd;
  FrameSinks sinks{&start, &odd};
  const std::vector<int> ids{1, 0};
  std::vector<Vec2> pos{{1.0, 2.0}, {3.0, 4.0}};
  for (long step = 0; step < 5; ++step) {
    ASSERT_TRUE(sinks.wants(step) == (step == 0 || step % 2 == 1));
    AgentsView v;
    v.frame = step, v.id = ids, v.position = pos;
    if (sinks.wants(step)) sinks.write(v);
    pos[0].x += 1.0;  // moves after the first frame: the start keeps where it stood
  }
  EXPECT_EQ(odd.frames, 2);
  ASSERT_EQ(start.by_id().size(), 2u);
  EXPECT_EQ(start.by_id()[1].x, 1.0);
  EXPECT_EQ(start.by_id()[0].x, 3.0);
}

TEST(VerifyCorridorBand, BandIsTheDataFileOnTheAreasDensities) {
  // The compiled band is docs/data/uo-corridor-band.csv, row for row (scripts/corridor_fd_band
  // writes it); its densities are the classic density N / 3.6 m² of N = 1, 2, … people.
  const auto rows = data_file_numbers("uo-corridor-band.csv");
  ASSERT_FALSE(rows.empty());
  const auto band = corridor_experiment_band();
  ASSERT_EQ(band.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 6u);
    EXPECT_DOUBLE_EQ(band[k].rho, rows[k][0]);
    EXPECT_NEAR(band[k].rho, rows[k][1] / 3.6, 5e-5);
    EXPECT_EQ(rows[k][1], static_cast<double>(k + 1));  // one row per head count, none missing
    EXPECT_GE(rows[k][2], 50.0);                        // frames with that count
    EXPECT_DOUBLE_EQ(band[k].v10, rows[k][3]);
    EXPECT_DOUBLE_EQ(band[k].v50, rows[k][4]);
    EXPECT_DOUBLE_EQ(band[k].v90, rows[k][5]);
    EXPECT_LE(band[k].v10, band[k].v50);
    EXPECT_LE(band[k].v50, band[k].v90);
  }
}

TEST(VerifyCorridorBand, InterpolatesBetweenDensitiesAndNotBeyond) {
  const auto band = corridor_experiment_band();
  const CorridorBin& a = band[3];
  const CorridorBin& b = band[4];
  const auto mid = corridor_experiment_band_at(0.5 * (a.rho + b.rho));
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR(mid->v10, 0.5 * (a.v10 + b.v10), 1e-12);
  EXPECT_NEAR(mid->v50, 0.5 * (a.v50 + b.v50), 1e-12);
  EXPECT_NEAR(mid->v90, 0.5 * (a.v90 + b.v90), 1e-12);
  const auto at = corridor_experiment_band_at(a.rho);
  ASSERT_TRUE(at.has_value());
  EXPECT_DOUBLE_EQ(at->v50, a.v50);
  EXPECT_FALSE(corridor_experiment_band_at(0.5 * band.front().rho).has_value());
  EXPECT_FALSE(corridor_experiment_band_at(band.back().rho + 0.01).has_value());
}

TEST(VerifyStatistics, KsDistanceOfMidpointQuantilesIsHalfOverN) {
  // Samples at (i + 0.5)/n against U(0, 1): the empirical CDF steps straddle the CDF by 1/(2n).
  for (int n : {1, 4, 50}) {
    std::vector<double> s;
    for (int i = n - 1; i >= 0; --i) s.push_back((i + 0.5) / n);  // unsorted on purpose
    EXPECT_NEAR(ks_statistic(s, [](double x) { return uniform_cdf(x, 0.0, 1.0); }), 0.5 / n, 1e-12) << n;
  }
  // All samples at 0.9 against U(0, 1): D = 0.9.
  EXPECT_NEAR(ks_statistic({0.9, 0.9, 0.9}, [](double x) { return uniform_cdf(x, 0.0, 1.0); }), 0.9, 1e-12);
}

TEST(VerifyStatistics, KsCriticalValuesMatchTables) {
  // Smirnov's asymptotic table: c(0.05) = 1.358, c(0.01) = 1.628.
  EXPECT_NEAR(ks_critical_value(100, 0.05), 0.1358, 5e-4);
  EXPECT_NEAR(ks_critical_value(500, 0.01), 1.628 / std::sqrt(500.0), 5e-4);
}

// Percentiles as numpy's default (linear between closest ranks), the rule scripts/rimea16_band and
// scripts/corridor_fd_band derived the bands with: numpy.percentile([4, 1, 3, 2], q) gives 1.3 at 10,
// 2.5 at 50 and 3.7 at 90.
TEST(VerifyStatistics, PercentilesInterpolateBetweenClosestRanks) {
  const std::vector<double> v{4.0, 1.0, 3.0, 2.0};  // unsorted on purpose
  EXPECT_NEAR(percentile(v, 10), 1.3, 1e-12);
  EXPECT_NEAR(percentile(v, 50), 2.5, 1e-12);
  EXPECT_NEAR(percentile(v, 90), 3.7, 1e-12);
  EXPECT_EQ(percentile(v, 0), 1.0);
  EXPECT_EQ(percentile(v, 100), 4.0);
  EXPECT_EQ(percentile({7.0}, 90), 7.0);
  EXPECT_TRUE(std::isnan(percentile({}, 50)));
}

TEST(VerifyStatistics, WeidmannEndPoints) {
  EXPECT_NEAR(weidmann_speed(5.4), 0.0, 1e-12);      // jam density
  EXPECT_NEAR(weidmann_speed(1e-3), 1.34, 1e-9);     // free speed
  EXPECT_LT(weidmann_speed(2.0), weidmann_speed(1.0));
}

TEST(VerifyStatistics, FlowsOfEvenlySpacedCrossings) {
  std::vector<double> t;
  for (int k = 0; k < 100; ++k) t.push_back(0.5 * k);  // 2 P/s
  EXPECT_NEAR(steady_flow(t), 2.0, 1e-12);
  EXPECT_NEAR(overall_flow(t), 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(steady_flow({1.0, 2.0})));
  EXPECT_TRUE(std::isnan(overall_flow({1.0})));
  LineCounts line;
  line.crossings = {{3.0, 0, +1}, {1.0, 1, +1}, {2.0, 2, -1}};
  EXPECT_EQ(crossing_times(line, +1), (std::vector<double>{1.0, 3.0}));
  EXPECT_EQ(crossing_times(line, 0).size(), 3u);
  // A jostling queue: pedestrian 1 crosses forward at 1, back at 2, forward again at 4; only its first
  // forward crossing counts, crossing_times counts both.
  line.crossings = {{1.0, 1, +1}, {1.5, 0, +1}, {2.0, 1, -1}, {4.0, 1, +1}, {5.0, 2, +1}};
  EXPECT_EQ(first_crossing_times(line), (std::vector<double>{1.0, 1.5, 5.0}));
  EXPECT_EQ(crossing_times(line, +1), (std::vector<double>{1.0, 1.5, 4.0, 5.0}));
}

// dispersed_flow: 100 walkers cross the first line at 2 P/s and the second 10 m on. Walking it at their own
// speeds (1.00-1.99 m/s in a scrambled order, the same transit ratio for everyone) they arrive as the
// prediction says, which is then the measured flow; a queue that lets them through only every 0.8 s
// (1.25 P/s) leaves the measured flow below the prediction, which still sees the upstream 2 P/s.
TEST(VerifyStatistics, DispersedFlowIsTheUpstreamCrossingsWalkedAtOwnSpeed) {
  RunResult run;
  run.lines.resize(2);
  run.pedestrians.resize(100);
  for (int k = 0; k < 100; ++k) {
    run.pedestrians[static_cast<std::size_t>(k)].v0 = 1.0 + 0.01 * ((37 * k) % 100);
    run.lines[0].crossings.push_back({0.5 * k, k, +1});
    run.lines[1].crossings.push_back({0.5 * k + 1.2 * 10.0 / run.pedestrians[static_cast<std::size_t>(k)].v0, k, +1});
  }
  const double measured = steady_flow(first_crossing_times(run.lines[1]));
  EXPECT_NEAR(dispersed_flow(run, 0, 1, 10.0), measured, 1e-12);
  RunResult queued = run;
  for (int k = 0; k < 100; ++k) queued.lines[1].crossings[static_cast<std::size_t>(k)].time_s = 20.0 + 0.8 * k;
  EXPECT_NEAR(steady_flow(first_crossing_times(queued.lines[1])), 1.25, 1e-9);
  EXPECT_GT(dispersed_flow(queued, 0, 1, 10.0), 1.5);
  queued.lines[1].crossings.pop_back();  // someone never crossed
  EXPECT_TRUE(std::isnan(dispersed_flow(queued, 0, 1, 10.0)));
}

TEST(VerifyVerdict, ChecksAreClosedIntervalsAndNanFails) {
  EXPECT_TRUE(make_check("x", 26.0, 26.0, 34.0, "s").pass);
  EXPECT_TRUE(make_check("x", 34.0, 26.0, 34.0, "s").pass);
  EXPECT_FALSE(make_check("x", 34.01, 26.0, 34.0, "s").pass);
  EXPECT_FALSE(make_check("x", NAN, -INFINITY, INFINITY, "").pass);
  EXPECT_TRUE(make_check("x", -5.0, -INFINITY, 0.0, "").pass);
  EXPECT_EQ(verdict_of({}), Verdict::Fail);  // a test that checked nothing cannot pass
  EXPECT_EQ(verdict_of({make_check("a", 1, 0, 2, ""), make_check("b", 3, 0, 2, "")}), Verdict::Fail);
  EXPECT_EQ(verdict_of({make_check("a", 1, 0, 2, "")}), Verdict::Pass);
}

TEST(VerifyRecorder, CountsAStepThroughAWallAndPositionsOffTheArea) {
  Geometry g;
  g.walkable = {{{{0, 0}, {10, 0}, {10, 2}, {0, 2}}, {}}};
  g.obstacles = {{{{5, 0}, {5.2, 0}, {5.2, 2}, {5, 2}}, {}}};  // a wall across the corridor
  PathRecorder rec(1, &g);
  auto frame = [&](long step, Vec2 p) {
    const int id = 0;
    const Vec2 v{0, 0};
    const double r = 0.2;
    const int dest = 0;
    AgentsView a;
    a.frame = step;
    a.id = {&id, 1};
    a.position = {&p, 1};
    a.velocity = {&v, 1};
    a.v0 = {&r, 1};
    a.radius = {&r, 1};
    a.destination = {&dest, 1};
    rec.write(a);
  };
  frame(0, {4.8, 1.0});
  frame(1, {4.9, 1.0});
  EXPECT_EQ(rec.wall_crossings(), 0);
  frame(2, {5.4, 1.0});  // jumps through the wall
  EXPECT_EQ(rec.wall_crossings(), 1);
  frame(3, {11.0, 1.0});  // outside the corridor
  EXPECT_EQ(rec.off_area(), 1);
  EXPECT_EQ(rec.paths()[0].size(), 4u);
}

}  // namespace
}  // namespace pedroute::verify
