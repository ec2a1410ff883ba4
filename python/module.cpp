// The `pedroute` Python module (pybind11): the pipeline with NumPy arrays instead of files.
// Scenario → distance_field / routes → simulate. Long C++ work runs with the GIL released, so two
// Python threads simulate concurrently; Ctrl-C interrupts a run (checked every output frame).
// Names follow the CLI and docs/python.md.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "assign/assignment.hpp"
#include "common/files.hpp"
#include "assign/simulation_costs.hpp"
#include "field/distance_field.hpp"
#include "field/grid.hpp"
#include "geometry/geometry.hpp"
#include "scenario/assignment_group.hpp"
#include "scenario/scenario.hpp"
#include "routes/route_generator.hpp"
#include "outputs/route_files.hpp"
#include "scenario/scenario_routes.hpp"
#include "scenario/scenario_wkt.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"

#include "json.hpp"
#include "run_result.hpp"
#include "simulation.hpp"
#include "study.hpp"
#include "verify.hpp"

namespace py = pybind11;
using namespace pedroute;
using namespace pedroute::python;

namespace {

py::array_t<double> ring_array(const Ring& ring) {
  py::array_t<double> a({static_cast<py::ssize_t>(ring.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < ring.size(); ++i) m(i, 0) = ring[i].x, m(i, 1) = ring[i].y;
  return a;
}

py::dict grid_dict(const GridSpec& s) {
  py::dict d;
  d["x0"] = s.x0, d["y0"] = s.y0, d["cell_size"] = s.h, d["nx"] = s.nx, d["ny"] = s.ny;
  return d;
}

py::dict distance_field_py(const Scenario& scenario, const std::string& target, bool wall_penalty, int order) {
  const Area* area = scenario.geometry.find_area(target);
  if (!area) throw ScenarioError("<scenario>", "/geometry/areas", "no area named '" + target + "'");
  DistanceField field;
  GridSpec spec;
  std::vector<std::uint8_t> walkable;
  {
    py::gil_scoped_release release;
    const Grid grid = rasterise(scenario.geometry, scenario.grid.cell_size);
    FastMarchingOptions options;
    options.order = order;
    const std::vector<double> speed =
        wall_penalty ? static_field_speed(grid, wall_segments(scenario.geometry), scenario.grid) : std::vector<double>{};
    options.speed = speed;
    field = distance_to(grid, area->polygon, options);
    spec = grid.spec;
    walkable.assign(grid.walkable.begin(), grid.walkable.end());
  }
  py::array_t<double> values({static_cast<py::ssize_t>(spec.ny), static_cast<py::ssize_t>(spec.nx)});
  std::memcpy(values.mutable_data(), field.values().data(), field.values().size() * sizeof(double));
  py::array_t<bool> mask({static_cast<py::ssize_t>(spec.ny), static_cast<py::ssize_t>(spec.nx)});
  for (std::size_t k = 0; k < walkable.size(); ++k) mask.mutable_data()[k] = walkable[k] != 0;
  py::dict d;
  d["values"] = values;  // [j, i]: distance at the centre of cell (i, j); +inf where unreachable
  d["walkable"] = mask;
  d["grid"] = grid_dict(spec);
  d["target"] = target;
  return d;
}

py::list routes_py(const Scenario& scenario) {
  RouteSet set;
  {
    py::gil_scoped_release release;
    set = with_generated_routes(scenario, scenario.routes).routes;  // as `pedroute routes`
  }
  py::list out;
  for (const Route& r : set.routes) {
    py::dict d;
    d["name"] = r.name, d["origin"] = r.origin, d["destination"] = r.destination, d["areas"] = r.areas;
    d["length_m"] = r.length_m;
    py::list areas;
    for (const std::string& name : r.areas) {
      const IntermediateArea* a = set.find_area(name);
      if (!a || a->polygons.empty()) continue;  // the destination is a scenario area
      py::dict ad;
      ad["name"] = a->name, ad["downstream"] = a->downstream, ad["level_m"] = a->level_m;
      ad["wkt"] = to_wkt(a->polygons[0]);
      ad["outline"] = ring_array(a->polygons[0].outer);
      areas.append(ad);
    }
    d["intermediate_areas"] = areas;
    out.append(d);
  }
  return out;
}

Scenario with_routes_py_nogil(const Scenario& scenario) {
  return with_generated_routes(scenario, scenario.routes).scenario;
}

Scenario with_routes_py(const Scenario& scenario) {
  py::gil_scoped_release release;
  return with_routes_py_nogil(scenario);
}

RunResultPy simulate_py(const Scenario& scenario, std::uint64_t seed, bool dynamic_potential, int threads, double fps,
                        py::object callback, long callback_every) {
  const double dt = scenario.model.time_step_s;
  FrameRecorder recorder(fps > 0.0 ? fps : scenario.output.fps, dt, std::move(callback), callback_every);
  RunResult result;
  std::string wkt;
  {
    py::gil_scoped_release release;
    const World world = build_world(scenario);
    RunOptions options;
    options.seed = seed;
    options.threads = threads;
    options.dynamic_potential = dynamic_potential;
    options.trajectories = &recorder;
    result = simulate(world, options);
    wkt = world.walkable_wkt;  // what `pedroute simulate` stores in its trajectory file
  }
  return RunResultPy(result, recorder, seed, std::move(wkt), dt, scenario.geometry.areas);
}

// `pedroute assign` for one demand group: iterations as arrays (one row per iteration).
py::dict assign_py(const Scenario& input, const std::string& method, const std::string& init, int replications,
                   int max_iterations, std::uint64_t seed, int threads, const std::string& group_name) {
  Scenario scenario = input;
  AssignmentResult res;
  std::vector<std::string> names;
  {
    py::gil_scoped_release release;
    if (std::none_of(scenario.demand.begin(), scenario.demand.end(), [](const DemandGroup& d) { return !d.routes.empty(); }))
      scenario = with_routes_py_nogil(scenario);
    const AssignmentGroup job = assignment_group(scenario, group_name, "<scenario>");
    const int group = job.index;
    AssignmentSettings settings = scenario.assignment;
    if (!method.empty()) {
      const std::optional<AssignmentMethod> m = method_from_name(method);
      if (!m) throw std::invalid_argument("assign: unknown method '" + method + "' (seed, gawron, msa, vissim)");
      settings.method = *m;
    }
    if (!find_assignment_start(init)) throw std::invalid_argument("assign: init must be 'equal' or 'shortest-97'");
    settings.init = init;
    if (replications > 0) settings.replications = replications;
    if (max_iterations > 0) settings.max_iterations = max_iterations;
    names = job.route_names;
    const int n_routes = static_cast<int>(names.size());
    const int total = job.total;
    const World world = build_world(scenario);
    res = assign(settings, total, n_routes, initial_shares(init, n_routes), simulation_run_function(world, group, RunOptions{}),
                 seed, threads);
  }
  const auto n = static_cast<py::ssize_t>(res.iterations.size());
  const auto r = static_cast<py::ssize_t>(names.size());
  py::array_t<double> shares({n, r}), times({n, r}), gap(n), spread(n), overall(n);
  py::array_t<std::int64_t> counts({n, r});
  for (py::ssize_t k = 0; k < n; ++k) {
    const IterationRecord& it = res.iterations[static_cast<std::size_t>(k)];
    for (py::ssize_t j = 0; j < r; ++j) {
      shares.mutable_at(k, j) = it.shares[static_cast<std::size_t>(j)];
      counts.mutable_at(k, j) = it.counts[static_cast<std::size_t>(j)];
      times.mutable_at(k, j) = it.mean_travel_time_s[static_cast<std::size_t>(j)];
    }
    gap.mutable_at(k) = it.relative_gap, spread.mutable_at(k) = it.spread_s, overall.mutable_at(k) = it.overall_mean_s;
  }
  py::dict out;
  out["routes"] = names, out["method"] = method_name(res.method), out["init"] = init;
  out["converged"] = res.converged, out["stop_reason"] = res.stop_reason;
  out["shares"] = shares, out["counts"] = counts, out["mean_travel_time_s"] = times;
  out["relative_gap"] = gap, out["spread_s"] = spread, out["overall_mean_s"] = overall;
  out["final_shares"] = res.final_shares;
  return out;
}

// A WKT text, or anything with a `.wkt` (a shapely geometry).
std::string wkt_text(const py::handle& geometry) {
  if (py::isinstance<py::str>(geometry)) return geometry.cast<std::string>();
  if (py::hasattr(geometry, "wkt")) return geometry.attr("wkt").cast<std::string>();
  throw py::type_error("expected WKT text or a geometry with .wkt, got " + py::repr(geometry).cast<std::string>());
}

// Scenario.from_wkt: areas {name: (kind, wkt)}, lines {name: ((x, y), (x, y))}, stairs {name: (wkt,
// (ux, uy), up_factor, down_factor)}, the other sections as the scenario file's keys (demand=[...],
// model={...}, name="...").
Scenario scenario_from_wkt_py(const py::handle& walkable, const py::dict& areas, const py::list& obstacles,
                              const py::dict& lines, const py::dict& stairs, const py::kwargs& sections) {
  WktGeometry g;
  g.walkable = wkt_text(walkable);
  for (const py::handle o : obstacles) g.obstacles.push_back(wkt_text(o));
  for (const auto& [name, value] : areas) {
    const auto kind_and_shape = value.cast<py::sequence>();
    if (kind_and_shape.size() != 2)
      throw py::type_error("areas: expected {name: (kind, wkt)}, got " + py::repr(value).cast<std::string>());
    g.areas.push_back({.name = name.cast<std::string>(), .kind = kind_and_shape[0].cast<std::string>(),
                       .wkt = wkt_text(kind_and_shape[1])});
  }
  for (const auto& [name, ends] : lines) {
    const auto [a, b] = ends.cast<std::pair<std::pair<double, double>, std::pair<double, double>>>();
    g.lines.push_back({.name = name.cast<std::string>(), .segment = {{a.first, a.second}, {b.first, b.second}}});
  }
  for (const auto& [name, value] : stairs) {
    const auto fields = value.cast<py::sequence>();
    if (fields.size() != 4)
      throw py::type_error("stairs: expected {name: (wkt, (ux, uy), up_factor, down_factor)}, got " +
                           py::repr(value).cast<std::string>());
    const auto up = fields[1].cast<std::pair<double, double>>();
    g.stairs.push_back({.name = name.cast<std::string>(), .wkt = wkt_text(fields[0]), .up = {up.first, up.second},
                        .up_factor = fields[2].cast<double>(), .down_factor = fields[3].cast<double>()});
  }
  const std::string text = json_dumps(sections);
  py::gil_scoped_release release;
  return scenario_from_wkt(g, text, "<wkt>");
}

}  // namespace

PYBIND11_MODULE(pedroute, m) {
  PYBIND11_NUMPY_DTYPE(TrajectoryRow, frame, time, id, x, y, vx, vy);
  m.doc() = "pedroute: pedestrian microsimulation with travel-time route assignment (docs/python.md)";

  static py::exception<ScenarioError> scenario_error(m, "ScenarioError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ScenarioError& e) {
      py::object err = py::reinterpret_borrow<py::object>(scenario_error.ptr())(e.what());
      err.attr("file") = e.file(), err.attr("pointer") = e.pointer(), err.attr("reason") = e.reason();
      PyErr_SetObject(scenario_error.ptr(), err.ptr());
    } catch (const PlacementError& e) {  // a crowd that does not fit its origin: as the CLI reports it
      py::object err = py::reinterpret_borrow<py::object>(scenario_error.ptr())(e.what());
      err.attr("file") = "<scenario>", err.attr("pointer") = "/demand/" + std::to_string(e.group()) + "/count";
      err.attr("reason") = e.what();
      PyErr_SetObject(scenario_error.ptr(), err.ptr());
    } catch (const FileError& e) {  // a file that cannot be written: OSError with the path, as open() raises
      py::object err = py::reinterpret_borrow<py::object>(PyExc_OSError)(e.what());
      err.attr("filename") = e.path().string();
      PyErr_SetObject(PyExc_OSError, err.ptr());
    }
  });

  py::class_<RunResultPy>(m, "RunResult",
                          "One run: .summary (dict), .trajectories (read-only structured array frame, time, id, x, y, "
                          "vx, vy in (frame, id) order), .fps, .pedestrians (list of dicts); also readable as "
                          "r['summary'], ... . to_sqlite(path) writes the CLI's trajectories.sqlite.")
      .def_property_readonly("summary", [](const RunResultPy& r) { return r.summary; })
      .def_property_readonly("trajectories", [](const RunResultPy& r) { return r.trajectories; })
      .def_property_readonly("fps", [](const RunResultPy& r) { return r.fps; }, "The frame rate recorded (1 / (stride · dt)).")
      .def_property_readonly("pedestrians", [](const RunResultPy& r) { return r.pedestrians; })
      .def("__getitem__", &RunResultPy::item, py::arg("key"))
      .def("__contains__", [](const RunResultPy&, const std::string& key) {
        const std::vector<std::string> keys = RunResultPy::keys();
        return std::find(keys.begin(), keys.end(), key) != keys.end();
      })
      .def("keys", [](const RunResultPy&) { return RunResultPy::keys(); })
      .def("__iter__", [](const RunResultPy&) { return py::iter(py::cast(RunResultPy::keys())); })
      .def("__len__", [](const RunResultPy&) { return RunResultPy::keys().size(); })
      .def("to_sqlite", &RunResultPy::to_sqlite, py::arg("path"),
           "Writes the trajectories as `pedroute simulate` writes trajectories.sqlite (JuPedSim layout, read by "
           "PedPy; the same writer, frames and row order, so the same bytes). OSError if it cannot be written.");

  py::class_<Scenario>(m, "Scenario", "A validated scenario (docs/scenario-format.md).")
      .def_static("load", [](const std::string& path) { return load_scenario(path); }, py::arg("path"),
                  "Reads, parses and validates a scenario file. Raises ScenarioError (file, pointer, reason).")
      .def_static("from_dict", [](const py::object& d) { return parse_scenario(json_dumps(d), "<dict>"); }, py::arg("d"),
                  "Parses and validates a scenario given as the JSON file's dict.")
      .def_static("from_wkt", &scenario_from_wkt_py, py::arg("walkable_wkt"), py::arg("areas") = py::dict(),
                  py::arg("obstacles") = py::list(), py::arg("lines") = py::dict(), py::arg("stairs") = py::dict(),
                  "A scenario from WKT (or shapely geometries): walkable_wkt a POLYGON or MULTIPOLYGON whose holes "
                  "are obstacles, areas {name: (kind, wkt)} with kind as in the file (origin, destination, "
                  "intermediate, measurement), obstacles [wkt], lines {name: ((x, y), (x, y))}, stairs {name: "
                  "(wkt, (ux, uy), up_factor, down_factor)} (up: the plan direction of ascent); every other "
                  "section as keyword arguments with the file's keys (demand=[...], model={...}, name=...). "
                  "Parsed and validated like a file: ScenarioError with pointer and reason.")
      .def("to_dict", [](const Scenario& s) { return json_loads(scenario_to_json(s)); },
           "The scenario as the JSON file's dict (every default written out).")
      .def("validate", [](const Scenario& s) { (void)parse_scenario(scenario_to_json(s), "<scenario>"); },
           "Checks the scenario again (as a file would be checked); raises ScenarioError.")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("areas", [](const Scenario& s) {
        std::vector<std::string> names;
        for (const Area& a : s.geometry.areas) names.push_back(a.name);
        return names;
      }, "Names of the scenario's areas.")
      .def("walkable_wkt", [](const Scenario& s) { return walkable_wkt(s.geometry); }, "The walkable area as WKT.");

  m.def("distance_field", &distance_field_py, py::arg("scenario"), py::arg("target"), py::arg("wall_penalty") = true,
        py::arg("order") = 2,
        "Distance map (Fast Marching) to an area: {'values': (ny, nx) array, 'walkable': mask, 'grid': spec, 'target'}.");
  m.def("routes", &routes_py, py::arg("scenario"),
        "Route alternatives (as `pedroute routes`): a list of dicts with name, areas, length_m and the intermediate "
        "areas' outlines (WKT and (n, 2) arrays).");
  m.def("with_routes", &with_routes_py, py::arg("scenario"),
        "The scenario with the generated routes listed on its demand groups (as scenario-with-routes.json).");
  m.def("assign", &assign_py, py::arg("scenario"), py::arg("method") = "", py::arg("init") = "equal",
        py::arg("replications") = 0, py::arg("max_iterations") = 0, py::arg("seed") = 1, py::arg("threads") = 0,
        py::arg("group") = "",
        "Travel-time user equilibrium for one demand group (as `pedroute assign`; routes generated if none are "
        "listed). Returns iterations as arrays: shares, counts, mean_travel_time_s (iterations × routes), "
        "relative_gap, spread_s, overall_mean_s, plus routes, method, converged, stop_reason, final_shares.");
  py::class_<SimulationPy>(m, "Simulation",
                           "A run stepped from Python (control loops): step(n), time, agents(), add_agent(), "
                           "set_route(), result(). Stepping to the end gives the RunResult simulate() gives.")
      .def(py::init<const Scenario&, std::uint64_t, bool, int, double>(), py::arg("scenario"), py::arg("seed") = 1,
           py::arg("dynamic_potential") = false, py::arg("threads") = 1, py::arg("fps") = 0.0,
           "Places the count groups at t = 0 (ScenarioError /demand/<i>/count if a crowd does not fit).")
      .def("step", &SimulationPy::step, py::arg("n") = 1,
           "Advances up to n time steps (fewer if the run ends); returns whether anyone is still walking or still "
           "to come (and time is left). Ctrl-C interrupts it (KeyboardInterrupt).")
      .def_property_readonly("time", &SimulationPy::time, "Simulated time [s].")
      .def("agents", &SimulationPy::agents,
           "The present pedestrians as arrays: id, group, x, y, vx, vy, route (-1: none), target (index into "
           "target_names: the area or destination set walked to now), v0, radius.")
      .def_property_readonly("target_names", &SimulationPy::target_names,
                             "Names of the targets agents()['target'] indexes: the areas, then destination sets "
                             "('a|b').")
      .def("add_agent", &SimulationPy::add_agent, py::arg("x"), py::arg("y"), py::arg("group") = py::int_(0),
           py::arg("route") = py::none(), py::arg("v0") = 0.0, py::arg("radius") = 0.0,
           "Adds a pedestrian now, walking at once, with its group's (index or name) destination and routes "
           "(route: index, default the first; -1 or None without routes); v0 and radius 0: drawn from the group's "
           "mix. Returns its id. ValueError with the reason if the spot is not walkable, too close to a wall or "
           "overlaps someone, or group, route, v0 or radius are invalid.")
      .def("set_route", &SimulationPy::set_route, py::arg("agent_id"), py::arg("route_index"),
           "Sends a walking pedestrian along another route of its group, from that route's first area. "
           "ValueError if it is not walking or the route does not exist.")
      .def("result", &SimulationPy::result, py::return_value_policy::reference_internal,
           "Ends the run and returns its RunResult (as simulate() returns it); the same object on later calls.");

  m.def("study", &pedroute::python::study, py::arg("scenario"), py::arg("replications") = 100, py::arg("seed") = 1,
        py::arg("out") = py::none(), py::arg("threads") = 0, py::arg("assignment_replications") = 0,
        py::arg("config") = py::none(),
        "The study of `pedroute study [--config]`: routes, assignment from the configuration's starts, `replications` "
        "seeded runs per column (seeds seed, seed + 1, ...), density maps and the report, written to `out` (a "
        "temporary directory when None). config: None (the default columns before, equilibrium, one_shot), a study "
        "configuration file (docs/study.md) or its dict. Returns {'table1': table1.json as a dict, 'runs': {column: "
        "{field: array}} from runs.csv, 'assignment': {start: ...} from assignment_*.json, 'out': the directory or None}. "
        "Ctrl-C stops it after the runs in flight (KeyboardInterrupt).");
  m.def("verify", &pedroute::python::verify, py::arg("out") = py::none(), py::arg("quick") = false,
        py::arg("model") = py::none(), py::arg("threads") = 0, py::arg("dynamic_potential") = false,
        "The verification suite of `pedroute verify [--quick] [--model FILE] [--dynamic-potential]` (RiMEA, IMO MSC.1/Circ.1533, the "
        "bottleneck band; docs/verification.md), written to `out` (a temporary directory when None). model: None, a "
        "scenario or model file's path, or its dict (only its 'model' section is read). Returns {'results': "
        "results.json as a dict, 'passed', 'failed', 'not_applicable', 'out': the directory or None}; failed tests "
        "are results, not exceptions. Ctrl-C stops it before the next test (KeyboardInterrupt).");
  m.def("simulate", &simulate_py, py::arg("scenario"), py::arg("seed") = 1, py::arg("dynamic_potential") = false,
        py::arg("threads") = 1, py::arg("fps") = 0.0, py::arg("callback") = py::none(), py::arg("callback_every") = 0,
        "One run, as a RunResult: summary (dict), trajectories (structured array frame, time, id, x, y, vx, vy) at "
        "the scenario's output fps (or `fps`), fps, pedestrians (list of dicts), to_sqlite(path). "
        "callback(frame, time_s, present) is called every `callback_every` output frames; Ctrl-C interrupts the run.");
}
