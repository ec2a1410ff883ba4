// RiMEA test 16: the fundamental diagram of single-file movement. One file walks in a ring (the
// periodic corridor of sim/periodic_corridor.hpp, as the experiments' oval) at several line densities;
// every walker's own line density and speed, measured as the experiments' points are, pooled and binned
// as the experiments' band is (verify/single_file_band.hpp), and each bin's median judged against it.
#include <fmt/format.h>

#include <algorithm>

#include "render/figures.hpp"
#include "sim/periodic_corridor.hpp"
#include "verify/single_file_band.hpp"
#include "verify/statistics.hpp"
#include "verify/tests.hpp"

namespace pedroute::verify {

namespace {

const SingleFileBin* bin_of(double line_density) {
  for (const SingleFileBin& b : single_file_band())
    if (line_density >= b.rho_min && line_density < b.rho_max) return &b;
  return nullptr;
}

// The comparator's smallest number of points for a bin's percentiles (SingleFileComparator's default N).
constexpr std::size_t kMinSamplesPerBin = 50;

}  // namespace

TestResult rimea_16_single_file(const TestContext& ctx) {
  TestResult r;
  r.id = "rimea-16";
  r.guideline = "RiMEA 4.1.1, test 16";
  r.title = "Fundamental diagram of single-file movement";
  // The centres of the band's bins 0.2 P/m wide, up to what a file of these bodies (2R ≤ 0.5 m) holds.
  const std::vector<double> set = ctx.quick() ? std::vector<double>{0.5, 1.1, 1.5, 1.9}
                                              : std::vector<double>{0.5, 0.7, 0.9, 1.1, 1.3, 1.5, 1.7, 1.9, 2.1};
  const int seeds = ctx.seeds(1, 3);
  PeriodicCorridor ring;
  ring.length_m = 30.0;
  // The model's parameters and bodies (the defaults, or --model's; verify/context.hpp).
  const PedestrianType& body = reference_type(ctx.model());
  ring.radius_min = body.radius_min, ring.radius_max = body.radius_max;
  const SocialForceParams& params = ctx.model().params;
  // The narrowest corridor the bodies can be placed in (2·R_max plus 0.05 m; 0.52 m for the default
  // bodies): in the experiments' 0.8 m the model's noise staggers the file into two (see the note below).
  ring.width_m = 2.0 * ring.radius_max + 0.05;
  ring.dt_s = ctx.model().time_step_s;
  // A file that cannot pass ends as one platoon behind its slowest walker; from a lattice start the
  // fastest need up to a lap of relative motion (30 m at ~0.5 m/s) to close up, hence the long start.
  ring.warmup_s = 120.0;
  ring.measure_s = 60.0;
  // The experiments' walkers, not Weidmann's population: the test compares the model's interaction with
  // these experiments, so the free speeds are theirs, read off the band's free-walking bin (0.2-0.4 P/m,
  // spacing over 2.5 m): mean = its median; sd = the spread within one run, since a ring is one run (the
  // pooled points add the spread between the runs' means). That sd includes each walker's own
  // fluctuation, so it is an upper bound. Weidmann's 1.34 +- 0.26 m/s is 16 % faster and wider.
  ring.v0_mean = bin_of(0.3)->v50;
  ring.v0_sd = single_file_within_run_free_speed_sd();
  r.layout = fmt::format("A ring of one file: a periodic corridor {:g} m long and {:g} m wide (the narrowest the bodies, "
                         "R {:g}-{:g} m, can be placed in), the experiments' free speeds {:.2f} +- {:.2f} m/s (their 0.2-0.4 P/m bin), "
                         "the model's parameters; rings at line densities N/L = {} P/m, {} seed(s) each, {:g}-{:g} s after a lattice "
                         "start. Every 0.5 s each walker is sampled as the experiments' points are: its 1-D Voronoi line density "
                         "2 / (distance between the walkers in front and behind) and its speed over {:g} s. The run is the model "
                         "alone (no scenario file: the scenario format has no periodic boundary).",
                         ring.length_m, ring.width_m, ring.radius_min, ring.radius_max, ring.v0_mean, ring.v0_sd,
                         fmt::join(set, ", "), seeds, ring.warmup_s, ring.warmup_s + ring.measure_s, LineSample::window_s);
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
  PeriodicCorridor sampled = ring;
  sampled.sample_every_s = 0.5;
  std::vector<LineSample> samples;
  for (double rho : set) {
    const int n = static_cast<int>(std::lround(rho * ring.length_m));
    double speed = 0.0, offset = 0.0, slowest = 0.0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const FdPoint p = periodic_fd(n / (ring.length_m * ring.width_m), static_cast<std::uint64_t>(seed), params, sampled);
      speed += p.speed / seeds, offset += p.axis_offset_m / seeds, slowest += p.slowest_v0 / seeds;
      samples.insert(samples.end(), p.line_samples.begin(), p.line_samples.end());
    }
    const double line_density = n / ring.length_m;
    model.x.push_back(line_density), model.y.push_back(speed);
    const SingleFileBin* b = bin_of(line_density);
    r.notes.push_back(fmt::format("ring at {:.2f} P/m (N/L): mean speed {:.3f} m/s (slowest free speed in the ring {:.2f} m/s, mean over seeds; "
                                  "centres {:.3f} m from the axis on average){}",
                                  line_density, speed, slowest, offset,
                                  b ? fmt::format("; the experiments' bin {:.1f}-{:.1f}: {:.3f} / {:.3f} / {:.3f} m/s (10/50/90 %)",
                                                  b->rho_min, b->rho_max, b->v10, b->v50, b->v90)
                                    : std::string{}));
  }
  for (const SingleFileBin& b : single_file_band()) {
    std::vector<double> in_bin;
    // Negative speeds are dropped, as the band's derivation drops the experiments' (scripts/rimea16_band).
    for (const LineSample& s : samples)
      if (s.line_density >= b.rho_min && s.line_density < b.rho_max && s.speed >= 0.0) in_bin.push_back(s.speed);
    if (in_bin.empty()) continue;
    const std::string bin = fmt::format("{:.1f}-{:.1f} P/m", b.rho_min, b.rho_max);
    if (in_bin.size() < kMinSamplesPerBin) {
      r.notes.push_back(fmt::format("bin {}: {} samples, fewer than {}: not judged", bin, in_bin.size(), kMinSamplesPerBin));
      continue;
    }
    const double m10 = percentile(in_bin, 10), m50 = percentile(in_bin, 50), m90 = percentile(in_bin, 90);
    binned.x.push_back(0.5 * (b.rho_min + b.rho_max)), binned.y.push_back(m50);
    r.notes.push_back(fmt::format("bin {}: {} samples, model {:.3f} / {:.3f} / {:.3f} m/s, experiments {:.3f} / {:.3f} / {:.3f} m/s (10/50/90 %)",
                                  bin, in_bin.size(), m10, m50, m90, b.v10, b.v50, b.v90));
    r.checks.push_back(make_check(fmt::format("median speed, line density {}", bin), m50, b.v10, b.v90, "m/s"));
  }
  // Why not the experiments' 0.8 m: there the file does not stay one (diagnostic, not judged).
  PeriodicCorridor wide = ring;
  wide.width_m = 0.8;
  const FdPoint w = periodic_fd(1.5 / wide.width_m, 1, params, wide);
  r.notes.push_back(fmt::format("diagnostic, the experiments' 0.8 m width at 1.5 P/m: {:.3f} m/s, centres {:.3f} m "
                                "from the axis on average (one file would be about 0)",
                                w.speed, w.axis_offset_m));
  // The low end hangs on the spread of free speeds within a ring, which the data bound only from above:
  // everyone at the median free speed (diagnostic, not judged).
  PeriodicCorridor uniform = ring;
  uniform.v0_sd = 0.0;
  for (double rho : {0.5, 0.7}) {
    const FdPoint at = periodic_fd(rho / uniform.width_m, 1, params, uniform);
    r.notes.push_back(fmt::format("diagnostic, everyone at {:.2f} m/s (no spread) at {:.1f} P/m: {:.3f} m/s (seed 1)",
                                  uniform.v0_mean, rho, at.speed));
  }
  // The population the suite used before (Weidmann's), at one density of each regime (diagnostic, not judged).
  PeriodicCorridor weidmann = ring;
  weidmann.v0_mean = PeriodicCorridor{}.v0_mean, weidmann.v0_sd = PeriodicCorridor{}.v0_sd;
  for (double rho : {0.5, 1.5}) {
    const FdPoint at = periodic_fd(rho / weidmann.width_m, 1, params, weidmann);
    r.notes.push_back(fmt::format("diagnostic, Weidmann's free speeds ({:.2f} +- {:.2f} m/s) at {:.1f} P/m: {:.3f} m/s (seed 1)",
                                  weidmann.v0_mean, weidmann.v0_sd, rho, at.speed));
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
