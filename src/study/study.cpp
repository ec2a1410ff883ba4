#include "study/study.hpp"

#include <algorithm>
#include <deque>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "assign/assignment.hpp"
#include "outputs/assignment_files.hpp"
#include "outputs/class_assignment_files.hpp"
#include "assign/simulation_costs.hpp"
#include "assign/world_assignment.hpp"
#include "common/files.hpp"
#include "common/hash.hpp"
#include "common/progress.hpp"
#include "common/threads.hpp"
#include "distributed/ranks.hpp"
#include "outputs/run_results.hpp"
#include "render/figures.hpp"
#include "outputs/route_files.hpp"
#include "scenario/scenario_routes.hpp"
#include "sim/world.hpp"
#include "study/replications.hpp"
#include "study/route_readback.hpp"
#include "study/study_config.hpp"
#include "common/apportion.hpp"
#include "common/csv.hpp"
#include "sim/demand.hpp"
#include "study/report.hpp"
#include "study/tail_diagnostics.hpp"
#include "view/page.hpp"
#include "view/playback_recorder.hpp"

namespace pedroute {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Finished stages live in <partial>/cache/<stage>.json, valid only under the same key.
class StageCache {
 public:
  StageCache(fs::path dir, std::string key, bool reuse) : dir_(std::move(dir)), key_(std::move(key)), reuse_(reuse) {
    create_output_directory(dir_);
    const fs::path key_file = dir_ / "key";
    std::string old;
    if (fs::exists(key_file)) old = read_file(key_file);
    if (old != key_) {  // different scenario or options: nothing may be reused
      for (const auto& entry : fs::directory_iterator(dir_)) fs::remove_all(entry.path());
      write_file_atomically(key_file, key_);
    }
  }
  std::optional<json> get(const std::string& stage) const {
    const fs::path p = dir_ / (stage + ".json");
    if (!reuse_ || !fs::exists(p)) return std::nullopt;
    return json::parse(read_file(p));
  }
  void put(const std::string& stage, const json& value) const {
    write_file_atomically(dir_ / (stage + ".json"), value.dump());
  }

 private:
  fs::path dir_;
  std::string key_;
  bool reuse_;  // false: stages are still cached for a later run, never read back
};

json nan_to_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double null_to_nan(const json& v) { return v.is_null() ? NAN : v.get<double>(); }
json nan_list(const std::vector<double>& values) {
  json out = json::array();
  for (double v : values) out.push_back(nan_to_null(v));
  return out;
}

json to_json(const AssignmentResult& r) {
  json its = json::array();
  for (const IterationRecord& it : r.iterations) {
    json times = json::array();
    for (double t : it.mean_travel_time_s) times.push_back(nan_to_null(t));
    its.push_back({{"iteration", it.iteration}, {"shares", it.shares}, {"counts", it.counts}, {"times", times},
                   {"arrived", it.arrived}, {"overall_mean_s", nan_to_null(it.overall_mean_s)},
                   {"spread_s", nan_to_null(it.spread_s)}, {"relative_gap", nan_to_null(it.relative_gap)},
                   {"significant_gap", nan_to_null(it.significant_gap)}, {"noise_floor", nan_to_null(it.noise_floor)},
                   {"standard_error_s", nan_list(it.standard_error_s)},
                   {"mean_global_s", nan_to_null(it.mean_global_s)}, {"last_arrival_s", nan_to_null(it.last_arrival_s)},
                   {"runs", it.runs}});
  }
  return {{"method", static_cast<int>(r.method)}, {"init", r.init}, {"total", r.total_pedestrians},
          {"replications", r.replications}, {"iterations", its}, {"converged", r.converged},
          {"stop_reason", r.stop_reason}, {"final_shares", r.final_shares}, {"final_counts", r.final_counts}};
}

AssignmentResult assignment_from_json(const json& j) {
  AssignmentResult r;
  r.method = static_cast<AssignmentMethod>(j.at("method").get<int>());
  r.init = j.at("init");
  r.total_pedestrians = j.at("total");
  r.replications = j.at("replications");
  r.converged = j.at("converged");
  r.stop_reason = j.at("stop_reason");
  r.final_shares = j.at("final_shares").get<std::vector<double>>();
  r.final_counts = j.at("final_counts").get<std::vector<int>>();
  for (const json& it : j.at("iterations")) {
    IterationRecord rec;
    rec.iteration = it.at("iteration");
    rec.shares = it.at("shares").get<std::vector<double>>();
    rec.counts = it.at("counts").get<std::vector<int>>();
    for (const json& t : it.at("times")) rec.mean_travel_time_s.push_back(null_to_nan(t));
    rec.arrived = it.at("arrived").get<std::vector<int>>();
    rec.overall_mean_s = null_to_nan(it.at("overall_mean_s"));
    rec.spread_s = null_to_nan(it.at("spread_s"));
    rec.relative_gap = null_to_nan(it.at("relative_gap"));
    rec.significant_gap = null_to_nan(it.at("significant_gap"));
    rec.noise_floor = null_to_nan(it.at("noise_floor"));
    for (const json& e : it.at("standard_error_s")) rec.standard_error_s.push_back(null_to_nan(e));
    rec.mean_global_s = null_to_nan(it.at("mean_global_s"));
    rec.last_arrival_s = null_to_nan(it.at("last_arrival_s"));
    rec.runs = it.at("runs");
    r.iterations.push_back(std::move(rec));
  }
  return r;
}

// One assignment start: each class's iterations as a single-group result, the overall gap.
struct StartResult {
  std::vector<AssignmentResult> classes;
  std::vector<double> relative_gap;     // per iteration, over all classes
  std::vector<double> significant_gap;  // per iteration, over all classes (docs/assignment.md)
  std::vector<double> noise_floor;      // per iteration, over all classes; NaN for R = 1
  int min_pedestrians_per_route = 0;
  std::string noise_warning;            // noise_warning() of the result; empty if the floor is small
};

json to_json(const StartResult& r) {
  json classes = json::array();
  for (const AssignmentResult& c : r.classes) classes.push_back(to_json(c));
  return {{"classes", classes},
          {"relative_gap", nan_list(r.relative_gap)},
          {"significant_gap", nan_list(r.significant_gap)},
          {"noise_floor", nan_list(r.noise_floor)},
          {"min_pedestrians_per_route", r.min_pedestrians_per_route},
          {"noise_warning", r.noise_warning}};
}

StartResult start_from_json(const json& j) {
  StartResult r;
  for (const json& c : j.at("classes")) r.classes.push_back(assignment_from_json(c));
  for (const json& g : j.at("relative_gap")) r.relative_gap.push_back(null_to_nan(g));
  for (const json& g : j.at("significant_gap")) r.significant_gap.push_back(null_to_nan(g));
  for (const json& g : j.at("noise_floor")) r.noise_floor.push_back(null_to_nan(g));
  r.min_pedestrians_per_route = j.at("min_pedestrians_per_route");
  r.noise_warning = j.at("noise_warning");
  return r;
}

json to_json(const std::vector<RunSummary>& runs) {
  json out = json::array();
  for (const RunSummary& s : runs)
    out.push_back({{"seed", s.seed}, {"created", s.created}, {"arrived", s.arrived}, {"timed_out", s.timed_out},
                   {"mean_travel_time_s", s.mean_travel_time_s}, {"last_arrival_s", s.last_arrival_s},
                   {"mean_measured_travel_time_s", nan_to_null(s.mean_measured_travel_time_s)},
                   {"line_totals", s.line_totals}, {"speed_arrival_correlation", nan_to_null(s.speed_arrival_correlation)},
                   {"last_decile_speed_ratio", nan_to_null(s.last_decile_speed_ratio)},
                   {"group_mean_travel_time_s", nan_list(s.group_mean_travel_time_s)}, {"exit_arrived", s.exit_arrived},
                   {"exit_mean_travel_time_s", nan_list(s.exit_mean_travel_time_s)}});
  return out;
}

std::vector<RunSummary> runs_from_json(const json& j) {
  std::vector<RunSummary> out;
  for (const json& r : j) {
    RunSummary s;
    s.seed = r.at("seed");
    s.created = r.at("created");
    s.arrived = r.at("arrived");
    s.timed_out = r.at("timed_out");
    s.mean_travel_time_s = r.at("mean_travel_time_s");
    s.last_arrival_s = r.at("last_arrival_s");
    s.mean_measured_travel_time_s = null_to_nan(r.at("mean_measured_travel_time_s"));
    s.line_totals = r.at("line_totals").get<std::vector<int>>();
    s.speed_arrival_correlation = null_to_nan(r.at("speed_arrival_correlation"));
    s.last_decile_speed_ratio = null_to_nan(r.at("last_decile_speed_ratio"));
    for (const json& v : r.at("group_mean_travel_time_s")) s.group_mean_travel_time_s.push_back(null_to_nan(v));
    s.exit_arrived = r.at("exit_arrived").get<std::vector<int>>();
    for (const json& v : r.at("exit_mean_travel_time_s")) s.exit_mean_travel_time_s.push_back(null_to_nan(v));
    out.push_back(std::move(s));
  }
  return out;
}

// Throws StudyInterrupted once options.stop is set; called between runs and stages.
void stop_if_asked(const StudyOptions& options) {
  if (options.stop != nullptr && options.stop->load())
    throw StudyInterrupted("the study was interrupted; its finished stages are cached in " + options.out.string() +
                           ".partial/cache: run the same command again to resume");
}

// While a study is unfinished, its partial directory may hold outputs of some stages; if run_study
// leaves by an exception, only the cache of finished stages stays (for the resume).
class KeepOnlyCacheOnFailure {
 public:
  explicit KeepOnlyCacheOnFailure(fs::path partial) : partial_(std::move(partial)) {}
  ~KeepOnlyCacheOnFailure() {
    if (std::uncaught_exceptions() <= exceptions_) return;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(partial_, ec))
      if (entry.path().filename() != "cache") fs::remove_all(entry.path(), ec);
  }
  KeepOnlyCacheOnFailure(const KeepOnlyCacheOnFailure&) = delete;
  KeepOnlyCacheOnFailure& operator=(const KeepOnlyCacheOnFailure&) = delete;

 private:
  fs::path partial_;
  int exceptions_ = std::uncaught_exceptions();
};

struct Column {
  std::string key;    // "before" | "equilibrium" | "one_shot"
  std::string title;  // for people
  const World* world;
  RunOptions options;
  ColumnResult result;
};

std::string seconds(MeanSd v) { return std::isfinite(v.mean) ? fmt::format("{:.1f} ± {:.1f} s", v.mean, v.sd) : "–"; }
std::string percent_change(double value, double reference) {
  return fmt::format("{:+.1f} %", 100.0 * (value - reference) / reference);
}

// Short label of an assignment start in the figures' legends (the seed's "(eq)" and "(s)").
std::string start_label(const std::string& start) {
  const AssignmentStart* known = find_assignment_start(start);
  return known ? std::string(known->tag) : start;
}

// The start as the report names it: "equal (eq)", "97 % shortest (s)".
std::string start_description(const std::string& start) {
  const AssignmentStart* known = find_assignment_start(start);
  return known ? fmt::format("{} ({})", known->description, known->tag) : start;
}

}  // namespace

// The noise floor over all classes per iteration (R ≥ 2), drawn in the gap figure.
Series noise_series(const std::vector<double>& noise_floor, const std::string& start, bool dashed) {
  Series band{"noise floor (" + start + ")", {}, {}};
  band.dashed = dashed;
  band.colour_index = 7;
  for (std::size_t i = 0; i < noise_floor.size(); ++i)
    if (std::isfinite(noise_floor[i])) band.x.push_back(static_cast<double>(i + 1)), band.y.push_back(noise_floor[i]);
  return band;
}

std::string gap_text(double gap) { return std::isfinite(gap) ? fmt::format("{:.4f}", gap) : "–"; }

// The relative gap per iteration over all classes, beside the part beyond noise and the noise floor,
// and a warning when the stop was within a noise far above the tolerance.
void report_gap_table(Report& report, const std::vector<StartResult>& assignments, const std::vector<std::string>& starts,
                      const AssignmentSettings& settings) {
  std::vector<std::string> header{"iteration"};
  for (const std::string& st : starts)
    for (const char* what : {"relative gap", "significant gap", "noise floor"})
      header.push_back(fmt::format("{} ({})", what, start_label(st)));
  std::size_t n = 0;
  for (const StartResult& a : assignments) n = std::max(n, a.relative_gap.size());
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::string> row{std::to_string(i + 1)};
    for (const StartResult& a : assignments)
      for (const std::vector<double>* v : {&a.relative_gap, &a.significant_gap, &a.noise_floor})
        row.push_back(i < v->size() ? gap_text((*v)[i]) : "");
    rows.push_back(std::move(row));
  }
  report.table(header, rows);
  report.paragraph(fmt::format(
      "Over all classes. The significant gap counts only the part of each route's excess over its class's fastest route "
      "beyond {:g} standard errors of the difference (from the spread of the {} replications' route means; probe "
      "pedestrians left out); the noise floor is the gap noise alone could produce at that margin; the better methods "
      "stop when every class's significant gap is ≤ {:g}, with a noise floor of at most {:g} × that, in {} consecutive "
      "iterations{}.",
      MethodParameters{}.gap_noise_z, settings.replications, settings.gap_tolerance,
      MethodParameters{}.max_noise_floor_ratio, MethodParameters{}.consecutive_gap_iterations,
      settings.replications < 2 ? " (with one replication there is no spread: significant = raw)" : ""));
  for (std::size_t k = 0; k < assignments.size(); ++k)
    if (!assignments[k].noise_warning.empty())
      report.paragraph("**Warning** (" + start_label(starts[k]) + "): " + assignments[k].noise_warning + ".");
}

void run_study(const Scenario& scenario, const StudyConfig& config, const StudyOptions& options) {
  const int threads = thread_count(options.threads);
  const fs::path out = options.out;
  fs::path partial = out;
  partial += ".partial";
  create_output_directory(partial);
  const KeepOnlyCacheOnFailure keep_only_cache(partial);
  const std::string key = fmt::format("{:016x} {:016x} runs={} seed={} replications={} v4",
                                      fnv1a(scenario_to_json(scenario)), fnv1a(study_config_to_json(config)),
                                      options.runs, options.seed, options.assignment_replications);
  const StageCache cache(partial / "cache", key, options.resume);
  std::mutex progress_mutex;

  // 1. Routes (seed §2, Fig. 6), cut on the fields pedestrians walk by.
  const World world_direct = build_world(scenario, /*with_dynamic_potential=*/true);  // also the one-shot column's
  const GeneratedRoutes generated = with_generated_routes(scenario, scenario.routes);
  const RouteGeneratorSettings& route_settings = generated.settings;
  const RouteSet& routes = generated.routes;
  const Scenario& with_routes = generated.scenario;
  // Every group with alternatives is assigned, all together (multi-class; with assignment.slice_s,
  // per departure-time slice too).
  const std::vector<int> assigned = groups_with_routes(with_routes.demand);
  if (assigned.empty()) throw std::runtime_error("the route generator found no alternative routes for any demand group");
  const World world_routes = build_world(with_routes);
  write_file_atomically(partial / "routes.json", routes_json(routes, world_direct.grid.spec.h, scenario.grid.wall_penalty));
  render_routes(partial / "routes.png", scenario, world_direct.grid, routes,
                fmt::format("{}: {} routes, Δ = {:g} m", scenario.name, routes.routes.size(), route_settings.band_width_m));
  write_file_atomically(partial / "scenario-with-routes.json", scenario_to_json(with_routes));

  // 2. Assignment from each configured start (seed §3, Figs. 7 and 8).
  AssignmentSettings settings = scenario.assignment;
  if (options.assignment_replications > 0) settings.replications = options.assignment_replications;
  const AssignmentClasses classes =
      assignment_classes(with_routes.demand, assigned, settings.slice_s, settings.min_class_pedestrians);
  const std::vector<ClassLabel> labels = class_labels(classes, with_routes.demand);
  // The starts are independent: run them side by side (each is deterministic on its own).
  const std::vector<std::string>& starts = config.assignment_starts;
  std::string starts_text;
  for (const std::string& s : starts) starts_text += (starts_text.empty() ? "" : " and ") + start_label(s);
  Progress assignment_progress("assignment (" + starts_text + ")",
                               static_cast<long>(starts.size()) * settings.max_iterations);
  std::atomic<long> iterations_done{0};
  auto assignment = [&](const std::string& init) {
    if (auto cached = cache.get("assignment_" + init)) return start_from_json(*cached);
    AssignmentSettings s = settings;
    s.init = init;
    const WorldAssignment a =
        assign_world(world_routes, s, {assigned, {}}, options.seed, 1, [&](const ClassIterationRecord& it) {
          stop_if_asked(options);
          const long k = ++iterations_done;
          std::lock_guard lock(progress_mutex);
          assignment_progress.update(k, fmt::format("{} it {}: gap {:.4f}", init, it.iteration, it.relative_gap));
        });
    StartResult r;
    for (std::size_t c = 0; c < a.classes.list.size(); ++c) r.classes.push_back(a.result.class_result(static_cast<int>(c)));
    for (const ClassIterationRecord& it : a.result.iterations) {
      r.relative_gap.push_back(it.relative_gap);
      r.significant_gap.push_back(it.significant_gap);
      r.noise_floor.push_back(it.noise_floor);
    }
    r.min_pedestrians_per_route = a.result.min_pedestrians_per_route;
    r.noise_warning = noise_warning(a.result, s.gap_tolerance);
    cache.put("assignment_" + init, to_json(r));
    return r;
  };
  std::vector<StartResult> assignments(starts.size());
  if (world_ranks().size > 1) {
    // Under mpirun the ranks exchange every iteration's replications from this thread (MPI is
    // initialised for the main thread only), so the starts run one after the other.
    for (std::size_t k = 0; k < starts.size(); ++k) assignments[k] = assignment(starts[k]);
  } else {
    tbb::task_arena(std::max(1, threads)).execute([&] {
      tbb::parallel_for(std::size_t{0}, starts.size(), [&](std::size_t k) { assignments[k] = assignment(starts[k]); });
    });
  }
  assignment_progress.finish();
  // Files per start and class (one class: the names of the single-group study); Figs. 7–8 of the
  // first class; the relative gap of every class and overall.
  for (std::size_t c = 0; c < classes.list.size(); ++c) {
    // The first class keeps the single-group names; further classes add their number.
    const std::string suffix = c == 0 ? "" : fmt::format("_class{}", c + 1);
    const std::vector<std::string>& names = labels[c].route_names;
    std::vector<AssignmentCurve> curves;
    for (std::size_t k = 0; k < starts.size(); ++k) {
      write_iterations_csv(partial / ("assignment_" + starts[k] + suffix + ".csv"), assignments[k].classes[c]);
      write_assignment_json(partial / ("assignment_" + starts[k] + suffix + ".json"), assignments[k].classes[c], names);
      curves.push_back({&assignments[k].classes[c], start_label(starts[k])});
    }
    render_assignment_figures(partial / ("fig7_travel_times" + suffix + ".png"),
                              partial / ("fig8_route_choice" + suffix + ".png"), curves, names);
  }
  {
    std::vector<Series> gaps;
    for (std::size_t k = 0; k < starts.size(); ++k) {
      for (std::size_t c = 0; c < classes.list.size() && classes.list.size() > 1; ++c) {
        Series sr{class_window(labels[c]) + " (" + start_label(starts[k]) + ")", {}, {}};
        sr.dashed = k > 0;
        sr.colour_index = static_cast<int>(c) + 1;
        for (const IterationRecord& it : assignments[k].classes[c].iterations)
          if (std::isfinite(it.relative_gap) && it.relative_gap > 0.0) sr.x.push_back(it.iteration), sr.y.push_back(it.relative_gap);
        gaps.push_back(std::move(sr));
      }
      Series all{"all classes (" + start_label(starts[k]) + ")", {}, {}};
      all.dashed = k > 0;
      for (std::size_t i = 0; i < assignments[k].relative_gap.size(); ++i)
        if (std::isfinite(assignments[k].relative_gap[i]))
          all.x.push_back(static_cast<double>(i + 1)), all.y.push_back(assignments[k].relative_gap[i]);
      gaps.push_back(std::move(all));
      if (Series band = noise_series(assignments[k].noise_floor, start_label(starts[k]), k > 0); !band.x.empty())
        gaps.push_back(std::move(band));
    }
    PlotOptions gap_options;
    gap_options.title = "Relative gap per iteration";
    gap_options.x_label = "iteration";
    gap_options.y_label = "relative gap";
    gap_options.y_from_zero = true;
    render_plot(partial / "assignment_gap.png", gaps, gap_options);
  }
  auto start_index = [&](const std::string& start) {
    return static_cast<std::size_t>(std::find(starts.begin(), starts.end(), start) - starts.begin());
  };

  // 3. Table 1: many seeded runs of each configuration. A dynamic-potential column with its own queue
  // estimate runs on a world whose potentials were set up with it.
  std::deque<World> queue_worlds;
  std::vector<std::string> queue_names;
  auto world_with_queue = [&](const std::string& name) -> const World& {
    const auto known = std::find(queue_names.begin(), queue_names.end(), name);
    if (known != queue_names.end()) return queue_worlds[static_cast<std::size_t>(known - queue_names.begin())];
    Scenario variant = scenario;
    variant.dynamic_potential.queue = name == "capacity" ? QueueEstimate::Capacity : QueueEstimate::Reference;
    queue_names.push_back(name);
    return queue_worlds.emplace_back(build_world(variant, /*with_dynamic_potential=*/true));
  };
  std::vector<Column> columns;
  for (const StudyColumn& sc : config.columns) {
    Column c{sc.key, sc.title, &world_direct, {}, {}};
    if (sc.routing == ColumnRouting::Equilibrium) {
      c.world = &world_routes;
      const StartResult& a = assignments[start_index(sc.start)];
      std::vector<std::vector<double>> shares;
      for (const AssignmentResult& r : a.classes) shares.push_back(r.final_shares);
      c.options = equilibrium_run_options(world_routes, classes, shares, options.seed, a.min_pedestrians_per_route);
    }
    if (sc.routing == ColumnRouting::DynamicPotential) {
      c.options.dynamic_potential = true;
      if (!sc.queue.empty()) c.world = &world_with_queue(sc.queue);
    }
    columns.push_back(std::move(c));
  }
  for (Column& c : columns) {
    if (auto cached = cache.get("runs_" + c.key)) {
      c.result = reduce_column(runs_from_json(*cached));
      continue;
    }
    Progress progress(fmt::format("runs: {}", c.key), options.runs);
    std::atomic<int> done{0};
    c.result = run_replications(*c.world, c.options, options.runs, options.seed, threads, [&] {
      stop_if_asked(options);
      const int k = ++done;
      std::lock_guard lock(progress_mutex);
      progress.update(k);
    });
    cache.put("runs_" + c.key, to_json(c.result.runs));
  }

  stop_if_asked(options);
  // 4. Density maps (Figs. 9–11) from one representative seed per configuration.
  const std::vector<double>& density_times = scenario.output.density_times_s;
  std::vector<std::vector<std::string>> density_files;
  std::vector<std::vector<DoorDischarge>> discharge;  // per column, from the same representative run
  std::vector<Playback> players;                      // the same runs, played back side by side (view/)
  std::vector<std::vector<std::vector<double>>> read_back;  // per column and assigned group: route shares walked
  std::vector<Area> intermediate_areas;
  for (const Area& a : with_routes.geometry.areas)
    if (a.kind == AreaKind::Intermediate) intermediate_areas.push_back(a);

  for (const Column& c : columns) {
    RunOptions o = c.options;
    o.seed = options.seed;
    o.threads = threads;
    o.density_times_s = density_times;
    PlaybackRecorder recorder(5.0, c.world->input.model.time_step_s);
    // The routes walked, read back from the intermediate areas each path stepped on.
    AreaVisits visits(intermediate_areas, 2, &recorder);
    o.trajectories = &visits;
    const RunResult r = simulate(*c.world, o);
    players.push_back(recorder.playback(*c.world, r, c.title));
    std::vector<std::vector<double>> per_group;
    for (int g : assigned)
      per_group.push_back(read_back_shares(visits, r, c.world->input.geometry, g,
                                           with_routes.demand[static_cast<std::size_t>(g)].routes));
    read_back.push_back(std::move(per_group));
    std::vector<std::string> files;
    for (const DensityMap& m : r.density_maps) {
      const std::string stem = fmt::format("density_{}_{:g}s", c.key, m.time_s);
      write_density_csv(partial / (stem + ".csv"), m);
      render_density(partial / (stem + ".png"), c.world->input.geometry, m.lattice, m.density,
                     fmt::format("{}: density at t = {:g} s (seed {})", c.title, m.time_s, options.seed));
      files.push_back(stem + ".png");
    }
    density_files.push_back(files);
    discharge.push_back(door_discharge(r));
  }
  {
    std::vector<std::vector<Series>> panels;
    std::vector<PlotOptions> panel_options;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      std::vector<Series> series;
      for (const DoorDischarge& d : discharge[k]) {
        Series s{d.line, {0.0}, {0.0}};
        for (std::size_t i = 0; i < d.times_s.size(); ++i) {
          s.x.push_back(d.times_s[i]);
          s.y.push_back(static_cast<double>(i + 1));
        }
        series.push_back(std::move(s));
      }
      panels.push_back(std::move(series));
      panel_options.push_back({columns[k].key, "time [s]", "cumulative crossings", 560, 460, true});
    }
    render_plots(partial / "door_discharge.png", panels, panel_options);
  }

  // 5. Table 1 and every number behind the report.
  const bool has_reference = !config.reference_label.empty();
  auto reference_of = [&](const std::string& key) {
    const auto it = config.reference.find(key);
    return it == config.reference.end() ? ReferenceValues{} : it->second;
  };
  json table1 = {{"runs", options.runs}};
  for (const Column& c : columns)
    table1[c.key] = {{"average", {{"mean", c.result.average.mean}, {"sd", c.result.average.sd}}},
                     {"last", {{"mean", c.result.last.mean}, {"sd", c.result.last.sd}}}};
  write_file_atomically(partial / "table1.json", table1.dump(2) + "\n");
  {
    std::ostringstream csv;
    csv << "column,average_mean_s,average_sd_s,last_mean_s,last_sd_s";
    if (has_reference) csv << fmt::format(",{0}_average_s,{0}_last_s", config.reference_label);
    csv << "\n";
    for (const Column& c : columns) {
      csv << fmt::format("{},{:.3f},{:.3f},{:.3f},{:.3f}", c.key, c.result.average.mean, c.result.average.sd,
                         c.result.last.mean, c.result.last.sd);
      if (has_reference) csv << "," << csv_number(reference_of(c.key).average_s) << "," << csv_number(reference_of(c.key).last_s);
      csv << "\n";
    }
    write_file_atomically(partial / "table1.csv", csv.str());
    std::ostringstream runs_csv;
    runs_csv << "column,seed,created,arrived,timed_out,mean_travel_time_s,last_arrival_s,mean_measured_travel_time_s,"
                "speed_arrival_correlation,last_decile_speed_ratio";
    for (const CountingLine& l : scenario.geometry.lines) runs_csv << "," << csv_field("line_" + l.name);
    runs_csv << "\n";
    for (const Column& c : columns)
      for (const RunSummary& s : c.result.runs) {
        runs_csv << fmt::format("{},{},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}", c.key, s.seed, s.created,
                                s.arrived, s.timed_out ? 1 : 0, s.mean_travel_time_s, s.last_arrival_s,
                                s.mean_measured_travel_time_s, s.speed_arrival_correlation, s.last_decile_speed_ratio);
        for (int t : s.line_totals) runs_csv << "," << t;
        runs_csv << "\n";
      }
    write_file_atomically(partial / "runs.csv", runs_csv.str());
  }

  // Per group and per exit: the columns side by side (groups.csv, exits.csv beside the report).
  const std::vector<int> exit_areas = destination_areas(world_direct);
  {
    std::ostringstream groups_csv, exits_csv;
    groups_csv << "column,group,mean_travel_time_s,sd_s\n";
    exits_csv << "column,exit,arrived_mean,arrived_sd,mean_travel_time_s,sd_s\n";
    for (const Column& c : columns) {
      for (std::size_t g = 0; g < c.result.group_average.size(); ++g)
        groups_csv << fmt::format("{},{},{},{}\n", c.key, csv_field(scenario.demand[g].name),
                                  csv_number(c.result.group_average[g].mean), csv_number(c.result.group_average[g].sd));
      for (std::size_t e = 0; e < c.result.exit_arrived.size(); ++e)
        exits_csv << fmt::format("{},{},{},{},{},{}\n", c.key, csv_field(scenario.geometry.areas[exit_areas[e]].name),
                                 csv_number(c.result.exit_arrived[e].mean), csv_number(c.result.exit_arrived[e].sd),
                                 csv_number(c.result.exit_average[e].mean), csv_number(c.result.exit_average[e].sd));
    }
    write_file_atomically(partial / "groups.csv", groups_csv.str());
    write_file_atomically(partial / "exits.csv", exits_csv.str());
  }

  // 6. The report.
  Report report(config.title);
  report.paragraph(fmt::format("Scenario `{}`: {}", scenario.name, scenario.description));
  report.paragraph(fmt::format(
      "{} seeded runs per configuration (seeds {}…{}), {} threads. Every number below was computed by this run of "
      "`pedroute study`{}.",
      options.runs, options.seed, options.seed + static_cast<std::uint64_t>(options.runs) - 1, threads,
      has_reference ? fmt::format("; the {}'s values ({}) are quoted beside them", config.reference_label,
                                  config.reference_source.empty() ? "reference" : config.reference_source)
                    : std::string()));
  report.heading("Global travel times (creation → arrival), the columns of the seed's Table 1");
  std::vector<std::vector<std::string>> rows;
  for (int which = 0; which < 2; ++which) {
    std::vector<std::string> row{which == 0 ? "average" : "last"};
    std::vector<std::string> ref_row{config.reference_label + (which == 0 ? ": average" : ": last")};
    const ReferenceValues ref0 = reference_of(columns[0].key);
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const MeanSd v = which == 0 ? columns[k].result.average : columns[k].result.last;
      const MeanSd base_v = which == 0 ? columns[0].result.average : columns[0].result.last;
      row.push_back(k == 0 ? seconds(v) : fmt::format("{} ({})", seconds(v), percent_change(v.mean, base_v.mean)));
      const double p = which == 0 ? reference_of(columns[k].key).average_s : reference_of(columns[k].key).last_s;
      const double p0 = which == 0 ? ref0.average_s : ref0.last_s;
      ref_row.push_back(!std::isfinite(p) ? "–"
                        : k == 0 || !std::isfinite(p0) ? fmt::format("{:.1f} s", p)
                                                        : fmt::format("{:.1f} s ({})", p, percent_change(p, p0)));
    }
    rows.push_back(row);
    if (has_reference) rows.push_back(ref_row);
  }
  std::vector<std::string> header{""};
  for (const Column& c : columns) header.push_back(c.title);
  report.table(header, rows);
  // The order of the columns, slowest first, against the order the configuration expects.
  auto order = [&](bool use_last) {
    std::vector<std::size_t> idx(columns.size());
    for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = k;
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
      const double va = use_last ? columns[a].result.last.mean : columns[a].result.average.mean;
      const double vb = use_last ? columns[b].result.last.mean : columns[b].result.average.mean;
      return va > vb;
    });
    std::vector<std::string> keys;
    for (std::size_t k : idx) keys.push_back(columns[k].key);
    return keys;
  };
  if (!config.expected_order.empty()) {
    auto holds = [&](bool use_last) {
      std::vector<std::string> got = order(use_last), want = config.expected_order;
      std::erase_if(got, [&](const std::string& k) { return std::find(want.begin(), want.end(), k) == want.end(); });
      return got == want;
    };
    report.paragraph(fmt::format(
        "The {}'s result is {} for both times. Here the order is {} for the average (**{}**) and {} for the last "
        "arrival (**{}**).",
        config.reference_label.empty() ? "expected" : config.reference_label, fmt::join(config.expected_order, " > "),
        fmt::join(order(false), " > "), holds(false) ? "as expected" : "not as expected", fmt::join(order(true), " > "),
        holds(true) ? "as expected" : "not as expected"));
  } else {
    report.paragraph(fmt::format("Slowest first: {} (average), {} (last arrival).", fmt::join(order(false), " > "),
                                 fmt::join(order(true), " > ")));
  }
  if (scenario.demand.size() > 1 || exit_areas.size() > 1) {
    report.heading("Per group and per exit");
    std::vector<std::vector<std::string>> group_rows;
    for (std::size_t g = 0; g < scenario.demand.size(); ++g) {
      std::vector<std::string> row{scenario.demand[g].name};
      for (const Column& c : columns)
        row.push_back(g < c.result.group_average.size() ? seconds(c.result.group_average[g]) : "–");
      group_rows.push_back(row);
    }
    std::vector<std::string> group_header{"group: mean travel time"};
    for (const Column& c : columns) group_header.push_back(c.key);
    report.table(group_header, group_rows);
    std::vector<std::vector<std::string>> exit_rows;
    for (std::size_t e = 0; e < exit_areas.size(); ++e) {
      std::vector<std::string> row{scenario.geometry.areas[exit_areas[e]].name};
      for (const Column& c : columns)
        row.push_back(e < c.result.exit_arrived.size()
                          ? fmt::format("{:.1f} P, {}", c.result.exit_arrived[e].mean, seconds(c.result.exit_average[e]))
                          : "–");
      exit_rows.push_back(row);
    }
    std::vector<std::string> exit_header{"exit: pedestrians, mean travel time"};
    for (const Column& c : columns) exit_header.push_back(c.key);
    report.table(exit_header, exit_rows);
    report.paragraph("Files: `groups.csv`, `exits.csv` (mean ± sd over the runs of each column).");
  }

  report.heading("Routes (Fig. 6)");
  std::vector<std::vector<std::string>> route_rows;
  for (const Route& r : routes.routes) {
    std::string seq = r.origin;
    for (const std::string& a : r.areas) seq += " → " + a;
    route_rows.push_back({r.name, seq, fmt::format("{:.1f} m", r.length_m)});
  }
  report.table({"route", "areas", "length"}, route_rows);
  report.paragraph((config.route_note.empty() ? std::string() : config.route_note + " ") + "The band width is " +
                   fmt::format("Δ = {:g} m.", scenario.routes.band_width_m));
  report.figure("routes.png", "Routes and intermediate destination areas found by the generator");

  report.heading("Route choice: the equilibrium's shares and those walked in each column");
  {
    std::ostringstream shares_csv;
    shares_csv << "column,group,route,share_walked\n";
    for (std::size_t i = 0; i < assigned.size(); ++i) {
      const int g = assigned[i];
      const std::vector<RouteChoice>& routes = with_routes.demand[static_cast<std::size_t>(g)].routes;
      std::vector<std::vector<std::string>> share_rows;
      for (std::size_t r = 0; r <= routes.size(); ++r) {
        const std::string name = r < routes.size() ? routes[r].name : "none of them";
        std::vector<std::string> row{r < routes.size() ? name + " (" + routes[r].areas.back() + ")" : name};
        for (std::size_t k = 0; k < columns.size(); ++k) {
          const double v = read_back[k][i][r];
          row.push_back(std::isfinite(v) ? fmt::format("{:.1f} %", 100.0 * v) : "–");
          shares_csv << fmt::format("{},{},{},{}\n", columns[k].key, csv_field(with_routes.demand[static_cast<std::size_t>(g)].name),
                                    csv_field(name), csv_number(v));
        }
        // The assigned shares of the group's classes (one per departure slice when sliced).
        for (std::size_t k = 0; k < starts.size(); ++k)
          for (std::size_t c = 0; c < classes.list.size(); ++c) {
            if (classes.list[c].group != g) continue;
            const std::vector<double>& f = assignments[k].classes[c].final_shares;
            row.push_back(r < f.size() ? fmt::format("{:.1f} %", 100.0 * f[r]) : "–");
          }
        share_rows.push_back(row);
      }
      std::vector<std::string> share_header{with_routes.demand[static_cast<std::size_t>(g)].name + ": route (exit)"};
      for (const Column& c : columns) share_header.push_back("walked: " + c.key);
      for (const std::string& st : starts)
        for (std::size_t c = 0; c < classes.list.size(); ++c)
          if (classes.list[c].group == g)
            share_header.push_back("assigned (" + start_label(st) + ")" +
                                   (classes.slice_s > 0.0 ? ": " + class_window(labels[c]) : std::string()));
      report.table(share_header, share_rows);
    }
    write_file_atomically(partial / "route_shares.csv", shares_csv.str());
    report.paragraph(fmt::format(
        "Representative run (seed {}) of each column. \"Walked\" reads the route back from the intermediate areas "
        "each pedestrian's path stepped on (and its exit): the route whose areas it visited all of, the one with the "
        "most areas when several match. For the dynamic potential these are the route choice ratios the one-shot "
        "assignment implies, to compare with the assignment's final shares (\"assigned\"). File: `route_shares.csv`.",
        options.seed));
  }

  report.heading("Assignment (Figs. 7 and 8)");
  std::vector<std::vector<std::string>> assignment_rows;
  std::string stop_reasons;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const std::string start = start_description(starts[k]);
    for (std::size_t c = 0; c < classes.list.size(); ++c) {
      const AssignmentResult& a = assignments[k].classes[c];
      const std::vector<std::string>& names = labels[c].route_names;
      std::string shares;
      for (std::size_t r = 0; r < a.final_shares.size(); ++r)
        shares += fmt::format("{}{}: {:.1f} %", r ? ", " : "", names[r], 100.0 * a.final_shares[r]);
      const IterationRecord& last = a.iterations.back();
      assignment_rows.push_back({start, class_window(labels[c]), std::to_string(a.iterations.size()), a.converged ? "yes" : "no",
                                 fmt::format("{:.2f} s", last.spread_s), fmt::format("{:.4f}", last.relative_gap),
                                 fmt::format("{:.4f}", last.significant_gap), gap_text(last.noise_floor), shares});
    }
    stop_reasons += (k ? " / " : "") + assignments[k].classes.front().stop_reason;
  }
  report.table({"initial condition", "class", "iterations", "converged", "spread", "relative gap", "significant gap",
                "noise floor", "final shares"},
               assignment_rows);
  report.paragraph(fmt::format("Method `{}`; stop: {}. Figs. 7–8 show the first class ({}){}.", method_name(settings.method),
                               stop_reasons, class_window(labels[0]),
                               classes.list.size() > 1 ? "; class k ≥ 2 in `fig7_travel_times_class<k>.png`, `fig8_route_choice_class<k>.png` and `assignment_<start>_class<k>.csv|json`" : ""));
  report.figure("fig7_travel_times.png", "Fig. 7: mean travel time (measurement area → destination) per iteration");
  report.figure("fig8_route_choice.png", "Fig. 8: route choice ratios per iteration");
  report.figure("assignment_gap.png", "Relative gap per iteration, per class and over all classes (the convergence of the "
                                      "assignment), with the noise floor over all classes (R ≥ 2)");
  report_gap_table(report, assignments, starts, settings);

  report.heading("Door usage (mean crossings per run)");
  std::vector<std::vector<std::string>> door_rows;
  for (std::size_t l = 0; l < scenario.geometry.lines.size(); ++l) {
    std::vector<std::string> row{scenario.geometry.lines[l].name};
    for (const Column& c : columns)
      row.push_back(l < c.result.line_totals.size() ? fmt::format("{:.1f}", c.result.line_totals[l].mean) : "–");
    door_rows.push_back(row);
  }
  std::vector<std::string> keys_header{"counting line"};
  for (const Column& c : columns) keys_header.push_back(c.key);
  report.table(keys_header, door_rows);

  report.heading("The long tail: who arrives last, and do the doors keep discharging?");
  std::vector<std::vector<std::string>> tail_rows;
  for (const Column& c : columns)
    tail_rows.push_back({c.key, fmt::format("{:.1f}", c.result.last.mean / c.result.average.mean),
                         fmt::format("{:.2f} ± {:.2f}", c.result.speed_arrival_correlation.mean,
                                     c.result.speed_arrival_correlation.sd),
                         fmt::format("{:.2f} ± {:.2f}", c.result.last_decile_speed_ratio.mean,
                                     c.result.last_decile_speed_ratio.sd)});
  report.table({"column", "last / average", "Spearman ρ(v0, arrival time)", "v0 of the last 10 % / mean v0"}, tail_rows);
  report.paragraph("ρ near −1 means arrival order follows desired speed: the slowest walkers arrive last, so the "
                   "spread of free speeds stretches the tail. The door discharge below is from the representative run (seed " +
                   std::to_string(options.seed) +
                   "): a door at capacity discharges along a straight line; a bend near the end means the "
                   "queue ran dry before the last walkers arrived.");
  std::vector<std::vector<std::string>> discharge_rows;
  for (std::size_t l = 0; l < scenario.geometry.lines.size(); ++l) {
    std::vector<std::string> row{scenario.geometry.lines[l].name};
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const DoorDischarge& d = discharge[k][l];
      row.push_back(d.crossings == 0 ? "–"
                                     : fmt::format("{} P, {:.2f} P/s, {:.0f}–{:.0f} s", d.crossings, d.flow_p_s,
                                                   d.first_s, d.last_s));
    }
    discharge_rows.push_back(row);
  }
  report.table(keys_header, discharge_rows);
  report.figure("door_discharge.png", "Cumulative crossings of every counting line over time, in the direction most crossed (seed " +
                                          std::to_string(options.seed) + ")");

  report.heading("The columns at seed " + std::to_string(options.seed));
  write_player_page(partial / "players.html", players, scenario.name + ": the study's columns, seed " + std::to_string(options.seed));
  report.page("players.html", "The representative runs of the columns on one clock (players.html; pedroute view)", 900);

  report.heading("Density (Figs. 9–11)");
  for (std::size_t k = 0; k < columns.size(); ++k)
    for (const std::string& f : density_files[k]) report.figure(f, columns[k].title + ": " + f);

  report.paragraph("Files: `table1.json`, `table1.csv`, `runs.csv` (every run), `assignment_*.csv|json`, `routes.json`, "
                   "`density_*.csv`, and the pictures above.");
  write_file_atomically(partial / "report.md", report.markdown());
  write_file_atomically(partial / "report.html", report.html(partial));

  // 7. Swap into place: the previous study (if any) is replaced only now, whole.
  fs::remove_all(partial / "cache");
  fs::path old = out;
  old += ".old";
  fs::remove_all(old);
  if (fs::exists(out)) fs::rename(out, old);
  fs::rename(partial, out);
  fs::remove_all(old);
}

StudyConfig default_study_config(const Scenario& scenario) {
  StudyConfig config;
  const bool exit_choice = std::any_of(scenario.demand.begin(), scenario.demand.end(),
                                       [](const DemandGroup& d) { return d.destinations.size() > 1; });
  if (exit_choice)
    config.columns.push_back({"one_shot_capacity", "one-shot assignment (dynamic potential, capacity estimate)",
                              ColumnRouting::DynamicPotential, "", "capacity"});
  return config;
}

}  // namespace pedroute
