// Door-capacity sweep (docs/simulation.md, "Calibration of our own assumptions"): runs the bottleneck
// layouts of tests/validation/sim_bottleneck_test.cpp for one set of the parameters that are our
// assumptions (wall force, body radii, stepping space) and prints one CSV row per layout: mean, min and max over the
// seeds of the flow measured at the door line. bench/wall_sweep.sh loops it over a grid.
//
//   wall_sweep [a_wall=] [b_wall=] [wall_range=] [wall_w= (1: w(φ) on walls)] [r_min=] [r_max=] [stepping_space=] [stepping_lane=]
//              [use_mean=1 (diagnostics only)] [tau= a_iso= b_iso= lambda= a_mean= b_mean= vd= (the
//              documented reference parameters: diagnostics only, never calibrated)] [search_radius=] [wall_penalty=0|1] [wall_penalty_range=]
//              [wall_penalty_min_speed=] [wall_penalty_in_narrow_passages=0|1] [dt=] [rimea12_v0= (>0: everyone at that speed)] [seeds=3]
//              [noise=] [vmax=] [layouts=imo,weidmann,rimea12,slow (also: rimea12-sorting)]
// Layout rimea12-sorting (not in the default list): how RiMEA 12's first room sorts the crowd by free
// speed, Spearman ρ(v0, first corridor crossing) (docs/verification.md, rimea-12).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "../tests/support/sim_test_scenarios.hpp"
#include "sim/simulation.hpp"
#include "study/tail_diagnostics.hpp"

namespace pedroute {
namespace {

std::string str(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}

// Defaults: the model's (SocialForceParams, PedestrianType).
struct Settings {
  std::map<std::string, std::string> kv{{"a_wall", str(SocialForceParams{}.a_wall)},
                                        {"b_wall", str(SocialForceParams{}.b_wall)},
                                        {"wall_range", str(SocialForceParams{}.wall_range)},
                                        {"wall_w", SocialForceParams{}.wall_anisotropy ? "1" : "0"},
                                        {"use_mean", "1"},
                                        {"stepping_space", str(SocialForceParams{}.stepping_space_s)},
                                        {"stepping_lane", str(SocialForceParams{}.stepping_space_lane_m)},
                                        // The documented reference parameters: diagnostics only (docs/simulation.md).
                                        {"tau", str(SocialForceParams{}.tau_s)},
                                        {"a_iso", str(SocialForceParams{}.a_iso)},
                                        {"b_iso", str(SocialForceParams{}.b_iso)},
                                        {"lambda", str(SocialForceParams{}.lambda)},
                                        {"a_mean", str(SocialForceParams{}.a_mean)},
                                        {"b_mean", str(SocialForceParams{}.b_mean)},
                                        {"vd", str(SocialForceParams{}.vd_s)},
                                        {"search_radius", str(SocialForceParams{}.search_radius)},
                                        {"noise", str(SocialForceParams{}.noise)},
                                        {"vmax", str(SocialForceParams{}.vmax_factor)},
                                        {"r_min", str(PedestrianType{}.radius_min)},
                                        {"r_max", str(PedestrianType{}.radius_max)},
                                        {"wall_penalty", GridSettings{}.wall_penalty ? "1" : "0"},
                                        {"wall_penalty_range", str(GridSettings{}.wall_penalty_range)},
                                        {"wall_penalty_min_speed", str(GridSettings{}.wall_penalty_min_speed)},
                                        {"wall_penalty_in_narrow_passages",
                                         GridSettings{}.wall_penalty_in_narrow_passages ? "1" : "0"},
                                        {"dt", str(ModelSettings{}.time_step_s)},
                                        {"rimea12_v0", "0"},
                                        {"seeds", "3"},
                                        {"layouts", "imo,weidmann,rimea12,slow"}};
  double num(const std::string& k) const { return std::stod(kv.at(k)); }
};

// Our assumptions applied to every pedestrian type of the scenario.
void apply(const Settings& s, Scenario& sc) {
  auto set = [&](SocialForceParams& p) {
    p.a_wall = s.num("a_wall"), p.b_wall = s.num("b_wall"), p.wall_range = s.num("wall_range");
    p.wall_anisotropy = s.num("wall_w") != 0.0;
    p.use_mean = s.num("use_mean") != 0.0;  // diagnostics only: the reference model has it on
    p.tau_s = s.num("tau"), p.a_iso = s.num("a_iso"), p.b_iso = s.num("b_iso"), p.lambda = s.num("lambda");
    p.a_mean = s.num("a_mean"), p.b_mean = s.num("b_mean"), p.vd_s = s.num("vd");
    p.search_radius = s.num("search_radius");
    p.noise = s.num("noise"), p.vmax_factor = s.num("vmax");
    p.stepping_space_s = s.num("stepping_space");
    p.stepping_space_lane_m = s.num("stepping_lane");
  };
  sc.grid.wall_penalty = s.num("wall_penalty") != 0.0;
  sc.grid.wall_penalty_range = s.num("wall_penalty_range");
  sc.grid.wall_penalty_min_speed = s.num("wall_penalty_min_speed");
  sc.grid.wall_penalty_in_narrow_passages = s.num("wall_penalty_in_narrow_passages") != 0.0;
  sc.model.time_step_s = s.num("dt");
  set(sc.model.params);
  for (PedestrianType& t : sc.model.types) {
    set(t.params);
    t.radius_min = s.num("r_min"), t.radius_max = s.num("r_max");
  }
}

struct Stats {
  double mean = 0, lo = 1e9, hi = -1e9;
};

// One value per run, mean/min/max over the seeds.
template <class Measure>
Stats run(const Settings& s, Scenario sc, Measure measure) {
  apply(s, sc);
  const World world = build_world(sc);
  Stats st;
  const int seeds = static_cast<int>(s.num("seeds"));
  for (int seed = 1; seed <= seeds; ++seed) {
    RunOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    const double f = measure(simulate(world, o));
    st.mean += f / seeds, st.lo = std::min(st.lo, f), st.hi = std::max(st.hi, f);
  }
  return st;
}

Stats run(const Settings& s, const Scenario& sc, std::size_t line, double per) {
  return run(s, sc, [&](const RunResult& r) { return test::line_flow(r, line) / per; });
}

void row(const Settings& s, const std::string& layout, double width, const char* unit, Stats st) {
  std::printf("%s,%s,%s,%s,%s,%s,%s,%.1f,%s,%.3f,%.3f,%.3f\n", s.kv.at("a_wall").c_str(), s.kv.at("b_wall").c_str(),
              s.kv.at("wall_range").c_str(), s.kv.at("wall_w").c_str(), s.kv.at("r_min").c_str(), s.kv.at("r_max").c_str(), layout.c_str(),
              width, unit, st.mean, st.lo, st.hi);
  std::fflush(stdout);
}

}  // namespace
}  // namespace pedroute

int main(int argc, char** argv) {
  using namespace pedroute;
  Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    const auto eq = a.find('=');
    const std::string key(a.substr(0, eq == std::string_view::npos ? 0 : eq));
    if (eq == std::string_view::npos || !s.kv.count(key)) {
      std::fprintf(stderr, "wall_sweep: unknown argument '%s'\n", argv[i]);
      return 2;
    }
    s.kv[key] = std::string(a.substr(eq + 1));
  }
  std::stringstream layouts(s.kv["layouts"]);
  for (std::string l; std::getline(layouts, l, ',');) {
    if (l == "imo" || l == "weidmann") {
      for (double w : {0.8, 1.2, 1.6, 2.0, 2.4}) {
        Scenario sc = test::room_with_door(12.0, 10.0, w, 200);
        if (l == "weidmann") sc.demand[0].mix = {{"weidmann", 1.0}};
        row(s, l, w, "P/(m s)", run(s, sc, 0, w));
      }
    } else if (l == "rimea12") {
      Scenario sc = test::rimea12_layout(150);
      if (s.num("rimea12_v0") > 0.0) {  // one speed: no dispersion of arrivals in the second room
        test::add_fixed_speed_type(sc, "fixed", s.num("rimea12_v0"));
        sc.demand[0].mix = {{"fixed", 1.0}};
      }
      row(s, "rimea12-corridor", 1.0, "P/s", run(s, sc, 0, 1.0));
      row(s, "rimea12-exit", 1.0, "P/s", run(s, sc, 1, 1.0));
      row(s, "rimea12-late/middle-transit", 1.0, "ratio",
          run(s, sc, [](const RunResult& r) { return test::late_over_middle_transit(r); }));
    } else if (l == "rimea12-sorting") {
      row(s, "rimea12-sorting", 1.0, "rho(v0, corridor order)",
          run(s, test::rimea12_layout(150), [](const RunResult& r) { return speed_sorting(r, 0).rho; }));
    } else if (l == "slow") {
      Scenario sc = test::room_with_door(10.0, 8.0, 1.0, 150);
      test::add_fixed_speed_type(sc, "v0.75", 0.75);
      sc.demand[0].mix = {{"v0.75", 1.0}};
      row(s, "slow-0.75", 1.0, "P/s", run(s, sc, 0, 1.0));
    } else {
      std::fprintf(stderr, "wall_sweep: unknown layout '%s'\n", l.c_str());
      return 2;
    }
  }
  return 0;
}
