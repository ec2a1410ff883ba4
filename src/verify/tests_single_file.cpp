// RiMEA test 16: the fundamental diagram of single-file movement. One file walks in a ring (the
// periodic corridor of sim/periodic_corridor.hpp, as long as the experiments' oval) with their numbers of walkers;
// every walker's own line density and speed, measured as the experiments' points are, pooled and binned
// as the experiments' band is (verify/single_file_band.hpp), and each bin's median judged against it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>

#include "render/figures.hpp"
#include "sim/periodic_corridor.hpp"
#include "verify/single_file_band.hpp"
#include "verify/single_file_reading.hpp"
#include "verify/statistics.hpp"
#include "verify/tests.hpp"

namespace pedroute::verify {

TestResult rimea_16_single_file(const TestContext& ctx) {
  TestResult r;
  r.id = "rimea-16";
  r.guideline = "RiMEA 4.1.1, test 16";
  r.title = "Fundamental diagram of single-file movement";
  // The ring is the experiments' (the CroMa oval, which gives most of the band's points), with their numbers of
  // walkers, filled in at the same step up to what a file of these bodies holds, and the model's bodies
  // (the defaults, or --model's; verify/context.hpp). The number matters at low density: a file that
  // cannot pass walks at its slowest walker's pace. The same rings and seeds in both modes: all of them
  // cost about 3 s, and fewer seeds make the edge bins a draw (verify/single_file_reading.hpp).
  // In the experiments' 0.8 m the model's noise staggers the file into two (see the note below).
  const PeriodicCorridor ring = single_file_ring(reference_type(ctx.model()), ctx.model().time_step_s);
  const std::span<const int> walkers = single_file_walkers();
  const int seeds = kSingleFileSeeds;
  const SocialForceParams& params = ctx.model().params;
  r.layout = fmt::format("A ring of one file: a periodic corridor {:g} m long (the experiments' oval, CroMa series) and {:g} m wide "
                         "(the narrowest the bodies, R {:g}-{:g} m, can be placed in), free speeds {:.2f} +- {:.2f} m/s (persons who "
                         "could pass one another: the Juelich UO corridor runs at their lowest densities), the model's parameters; "
                         "rings of N = {} walkers, {} seed(s) each, {:g}-{:g} s after a lattice start. Every 0.5 s each walker is sampled as the experiments' points are: its 1-D Voronoi line density "
                         "2 / (distance between the walkers in front and behind) and its speed over {:g} s. The run is the model "
                         "alone (no scenario file: the scenario format has no periodic boundary).",
                         ring.length_m, ring.width_m, ring.radius_min, ring.radius_max, ring.v0_mean, ring.v0_sd,
                         fmt::join(walkers, ", "), seeds, ring.warmup_s, ring.warmup_s + ring.measure_s, LineSample::window_s);
  r.criterion = fmt::format(
      "Guideline: speed against line density lies within the 10-90 % percentile band of single-file experiments. Our "
      "numeric reading: the model's samples of all rings, binned as the band is (0.2 P/m bins, negative speeds dropped), "
      "and in every bin with at least {} of them the model's median speed lies between the experiments' 10th and 90th "
      "percentile of that bin. The band is derived from the Juelich collection of single-file experiments, German adults "
      "walking normally (docs/data/rimea16-band.csv, docs/verification.md).",
      kMinSamplesPerBin);
  Series model{"model, ring mean at N/L", {}, {}, false, 0}, binned{"model, median per bin (walkers' Voronoi density)", {}, {}, false, 2},
      p10{"experiments, 10 %", {}, {}, true, 1}, p50{"experiments, median", {}, {}, false, 1},
      p90{"experiments, 90 %", {}, {}, true, 1};
  // Every walker's line density and speed, every 0.5 s of the steady state, pooled over the rings: the
  // experiments' points are such samples (docs/verification.md, rimea-16).
  std::vector<LineSample> samples;
  for (int n : walkers) {
    double speed = 0.0, offset = 0.0, slowest = 0.0;
    // How evenly the ring is spread, as scripts/rimea16_band --rings reads the experiments' rings: the
    // share of samples whose cell is within ±25 % of L/N.
    const double mean_cell = ring.length_m / n;
    std::size_t even = 0, sampled_here = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const FdPoint p = periodic_fd(n / (ring.length_m * ring.width_m), static_cast<std::uint64_t>(seed), params, ring);
      speed += p.speed / seeds, offset += p.axis_offset_m / seeds, slowest += p.slowest_v0 / seeds;
      samples.insert(samples.end(), p.line_samples.begin(), p.line_samples.end());
      for (const LineSample& s : p.line_samples)
        even += std::abs(1.0 / s.line_density - mean_cell) <= kEvenCellTolerance * mean_cell ? 1 : 0;
      sampled_here += p.line_samples.size();
    }
    const auto experiment = std::ranges::find(single_file_experiment_rings(), n, &ExperimentRing::n);
    const std::string spread =
        fmt::format("; {:.0f} % of its cells within +-{:.0f} % of L/N{}", 100.0 * static_cast<double>(even) / static_cast<double>(sampled_here),
                    100.0 * kEvenCellTolerance,
                    experiment != single_file_experiment_rings().end()
                        ? fmt::format(" (the CroMa runs with N = {}: {:.0f} %, mean speed {:.3f} m/s)", n, 100.0 * experiment->even_share, experiment->mean_v)
                        : std::string{});
    const double line_density = n / ring.length_m;
    model.x.push_back(line_density), model.y.push_back(speed);
    const SingleFileBin* b = single_file_bin_of(line_density);
    r.notes.push_back(fmt::format("ring at {:.2f} P/m (N/L): mean speed {:.3f} m/s (slowest free speed in the ring {:.2f} m/s, mean over seeds; "
                                  "centres {:.3f} m from the axis on average){}{}",
                                  line_density, speed, slowest, offset, spread,
                                  b ? fmt::format("; the experiments' bin {:.1f}-{:.1f}: {:.3f} / {:.3f} / {:.3f} m/s (10/50/90 %)",
                                                  b->rho_min, b->rho_max, b->v10, b->v50, b->v90)
                                    : std::string{}));
  }
  for (const SingleFileBinReading& reading : read_single_file(samples)) {
    const SingleFileBin& b = *reading.bin;
    const std::string bin = fmt::format("{:.1f}-{:.1f} P/m", b.rho_min, b.rho_max);
    if (!reading.judged) {
      r.notes.push_back(fmt::format("bin {}: {} samples, fewer than {}: not judged", bin, reading.samples, kMinSamplesPerBin));
      continue;
    }
    binned.x.push_back(0.5 * (b.rho_min + b.rho_max)), binned.y.push_back(reading.m50);
    r.notes.push_back(fmt::format("bin {}: {} samples, model {:.3f} / {:.3f} / {:.3f} m/s, experiments {:.3f} / {:.3f} / {:.3f} m/s (10/50/90 %)",
                                  bin, reading.samples, reading.m10, reading.m50, reading.m90, b.v10, b.v50, b.v90));
    r.checks.push_back(make_check(fmt::format("median speed, line density {}", bin), reading.m50, b.v10, b.v90, "m/s"));
  }
  // Why not the experiments' 0.8 m: there the file does not stay one (diagnostic, not judged).
  PeriodicCorridor wide = ring;
  wide.width_m = 0.8, wide.sample_every_s = 0.0;  // its mean speed only
  const FdPoint w = periodic_fd(1.5 / wide.width_m, 1, params, wide);
  r.notes.push_back(fmt::format("diagnostic, the experiments' 0.8 m width at 1.5 P/m: {:.3f} m/s, centres {:.3f} m "
                                "from the axis on average (one file would be about 0)",
                                w.speed, w.axis_offset_m));
  // The shape, not the population: the band's free-walking bin read as free speeds (its median, the spread
  // within a run; the ring's population until 2026-12-24) moves the whole curve down, the low end below the
  // band and the middle into it, and does not change how far the speed falls in between (diagnostic, not judged).
  PeriodicCorridor ring_pace = ring;
  ring_pace.sample_every_s = 0.0;  // the ring means only
  ring_pace.v0_mean = single_file_bin_of(0.3)->v50, ring_pace.v0_sd = single_file_within_run_free_speed_sd();
  for (int n : {8, 20}) {
    double speed = 0.0;
    for (int seed = 1; seed <= seeds; ++seed)
      speed += periodic_fd(n / (ring_pace.length_m * ring_pace.width_m), static_cast<std::uint64_t>(seed), params, ring_pace).speed / seeds;
    r.notes.push_back(fmt::format("diagnostic, free speeds {:.3f} +- {:.3f} m/s (the band's free bin) with N = {} ({:.2f} P/m): "
                                  "ring mean {:.3f} m/s", ring_pace.v0_mean, ring_pace.v0_sd, n, n / ring_pace.length_m, speed));
  }
  // The band as far as the model's judged bins reach (at least to 2.4 P/m).
  const double band_end = binned.x.empty() ? 2.4 : std::max(2.4, binned.x.back() + 0.1);
  for (const SingleFileBin& b : single_file_band()) {
    if (b.rho_min >= band_end) break;
    const double mid = 0.5 * (b.rho_min + b.rho_max);
    p10.x.push_back(mid), p10.y.push_back(b.v10), p50.x.push_back(mid), p50.y.push_back(b.v50);
    p90.x.push_back(mid), p90.y.push_back(b.v90);
  }
  render_plot(ctx.figure_path("rimea-16.png"), {binned, model, p10, p50, p90},
              {"rimea-16: single file, speed against line density", "line density [P/m]", "speed [m/s]", 900, 520,
               true});
  r.figures.push_back(TestContext::figure_ref("rimea-16.png"));
  r.verdict = verdict_of(r.checks);
  return r;
}

}  // namespace pedroute::verify
