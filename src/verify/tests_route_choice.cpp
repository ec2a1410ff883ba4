// RiMEA test 11: choice of escape route. A crowd next to the nearer of two exits: most should use
// it, some (spontaneously) the other one. And exits of unequal width (ours): does the exit choice see
// how fast an exit discharges, as the travel-time equilibrium does?
#include <fmt/format.h>

#include "assign/world_assignment.hpp"
#include "scenario/scenario_routes.hpp"

#include "verify/figures.hpp"
#include "verify/layouts.hpp"
#include "verify/recorder.hpp"
#include "verify/statistics.hpp"
#include "verify/tests.hpp"

namespace pedroute::verify {

TestResult rimea_11_route_choice(const TestContext& ctx) {
  TestResult r;
  r.id = "rimea-11";
  r.guideline = "RiMEA 3.0.0, test 11";
  r.title = "Choice of escape route";
  const int count = 150, seeds = ctx.seeds(1, 5);
  r.layout = fmt::format("Room 20 m x 10 m, two 1 m exits in the east wall (near: y = 1-2 m, far: y = 8-9 m); {} "
                         "pedestrians (IMO men and women 30-50) start in the south half (x 0-12 m, y 0-5 m, 2.5 P/m2) "
                         "and walk by the dynamic potential (the model's travel-time route choice; with the static "
                         "field alone everyone takes the nearer exit). Layout and count ours. {} seed(s).", count, seeds);
  r.criterion = "Guideline: most use the nearer exit, some the other. Our numeric reading: the share through the "
                "nearer exit is above one half, and the share through the other is at least 5 %.";
  const World world = ctx.scenario("rimea-11", two_exit_room(count, true, "rimea-11"), r.scenarios);
  double near = 0.0, far = 0.0;
  PathRecorder paths(10);
  std::vector<int> groups;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RunResult run = ctx.run(world, static_cast<std::uint64_t>(seed), seed == 1 ? &paths : nullptr);
    near += static_cast<double>(crossing_times(run.lines[0]).size()) / (count * seeds);
    far += static_cast<double>(crossing_times(run.lines[1]).size()) / (count * seeds);
    if (seed == 1) groups = groups_of(run);
  }
  r.notes.push_back(fmt::format("through the nearer exit {:.1f} %, through the other {:.1f} %", 100 * near, 100 * far));
  r.checks.push_back(make_check("share through the nearer exit", near, 0.5, 1.0, ""));
  r.checks.push_back(make_check("share through the other exit", far, 0.05, 1.0, ""));
  render_paths(ctx.figure_path("rimea-11.png"), world.input.geometry, paths.paths(), groups, "rimea-11: paths (seed 1)");
  r.figures.push_back(TestContext::figure_ref("rimea-11.png"));
  r.verdict = verdict_of(r.checks);
  return r;
}

}  // namespace pedroute::verify

namespace pedroute::verify {
namespace {

// Share of a run's arrivals through the wide exits ("west", "east").
double wide_share(const World& world, const RunResult& run) {
  const int west = world.area_index("west"), east = world.area_index("east");
  int wide = 0, arrived = 0;
  for (const PedestrianRecord& p : run.pedestrians) {
    if (p.exit < 0) continue;
    ++arrived;
    wide += p.exit == west || p.exit == east;
  }
  return arrived > 0 ? static_cast<double>(wide) / arrived : 0.0;
}

// Mean over the seeds; seed 1's paths drawn into `figure` (DIR/figures).
double mean_wide_share(const TestContext& ctx, const World& world, int seeds, const std::string& figure,
                       const std::string& title) {
  double sum = 0.0;
  PathRecorder paths(10);
  std::vector<int> groups;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RunResult run = ctx.run(world, static_cast<std::uint64_t>(seed), seed == 1 ? &paths : nullptr);
    sum += wide_share(world, run);
    if (seed == 1) groups = groups_of(run);
  }
  render_paths(ctx.figure_path(figure), world.input.geometry, paths.paths(), groups, title);
  return sum / seeds;
}

// The user equilibrium's share through the wide exits: the generated routes (one per exit), assigned.
double equilibrium_wide_share(const TestContext& ctx, const Scenario& scenario, std::vector<std::string>& files,
                              std::string& how) {
  const GeneratedRoutes generated = with_generated_routes(scenario, scenario.routes);
  const World world = ctx.scenario("exit-widths-routes", generated.scenario, files);
  AssignmentSettings settings;
  settings.method = AssignmentMethod::Gawron;
  settings.replications = ctx.seeds(2, 4);
  settings.max_iterations = 12;
  settings.gap_tolerance = 0.02;
  const WorldAssignment a = assign_world(world, settings, {}, 1, 1);
  const std::vector<RouteChoice>& routes = world.input.demand.front().routes;
  double wide = 0.0;
  for (std::size_t k = 0; k < routes.size(); ++k)
    if (routes[k].areas.back() == "west" || routes[k].areas.back() == "east") wide += a.result.final_shares[0][k];
  how = fmt::format("Gawron from equal shares, {} replications, {} iterations ({})", settings.replications,
                    a.result.iterations.size(), a.result.stop_reason);
  return wide;
}

}  // namespace

TestResult exits_of_unequal_width(const TestContext& ctx) {
  TestResult r;
  r.id = "exit-widths";
  r.guideline = "ours (exit choice under congestion)";
  r.title = "Exits of unequal width";
  const int count = 350, seeds = ctx.seeds(2, 5);
  r.layout = fmt::format("Room 20 m x 20 m, an exit passage mid-wall on each side (west and east 2.4 m, north and south "
                         "1.2 m), {} pedestrians in the central 10 m x 10 m (3.5 P/m2), a destination set of all four. "
                         "Share through the wide exits by the nearest exit, the dynamic potential as defined (reference) "
                         "and with its capacity estimate, {} seed(s) each, against the user equilibrium over the four "
                         "generated routes. Layout ours.", count, seeds);
  r.criterion = "The capacity estimate's share through the wide exits within 0.1 of the equilibrium's (the share a "
                "travel-time equilibrium gives; the fluid model of a balanced evacuation gives 2/3).";
  const Scenario room = unequal_exit_room(count, QueueEstimate::Reference, "exit-widths");
  const World nearest = ctx.scenario("exit-widths", room, r.scenarios);
  Scenario with_potential = room;
  with_potential.dynamic_potential.enabled = true;
  with_potential.name = "exit-widths-reference";
  const World reference = ctx.scenario(with_potential.name, with_potential, r.scenarios);
  with_potential.dynamic_potential.queue = QueueEstimate::Capacity;
  with_potential.name = "exit-widths-capacity";
  const World capacity = ctx.scenario(with_potential.name, with_potential, r.scenarios);
  std::string how;
  const double equilibrium = equilibrium_wide_share(ctx, room, r.scenarios, how);
  const double by_nearest = mean_wide_share(ctx, nearest, seeds, "exit-widths-nearest.png",
                                            "exit-widths: nearest exit, paths (seed 1)");
  const double by_reference = mean_wide_share(ctx, reference, seeds, "exit-widths-reference.png",
                                              "exit-widths: dynamic potential as defined, paths (seed 1)");
  const double by_capacity = mean_wide_share(ctx, capacity, seeds, "exit-widths-capacity.png",
                                             "exit-widths: dynamic potential, capacity estimate, paths (seed 1)");
  for (const char* f : {"exit-widths-nearest.png", "exit-widths-reference.png", "exit-widths-capacity.png"})
    r.figures.push_back(TestContext::figure_ref(f));
  r.notes.push_back(fmt::format("share through the wide exits: nearest exit {:.3f}, dynamic potential {:.3f} (reference) "
                                "and {:.3f} (capacity estimate), equilibrium {:.3f} ({})",
                                by_nearest, by_reference, by_capacity, equilibrium, how));
  r.checks.push_back(
      make_check("capacity estimate's share minus the equilibrium's", by_capacity - equilibrium, -0.1, 0.1, ""));
  r.verdict = verdict_of(r.checks);
  return r;
}

}  // namespace pedroute::verify
