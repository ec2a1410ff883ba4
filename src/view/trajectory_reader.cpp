#include "view/trajectory_reader.hpp"

#include <sqlite3.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "geometry/geometry.hpp"
#include "view/walkable_region.hpp"

namespace pedroute {
namespace {

namespace fs = std::filesystem;

using Database = std::unique_ptr<sqlite3, decltype(&sqlite3_close)>;
using Statement = std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)>;

Statement prepare(sqlite3* db, const fs::path& file, const std::string& pointer, const char* sql) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr) != SQLITE_OK)
    throw ScenarioError(file.string(), pointer, fmt::format("not a pedroute trajectory file ({})", sqlite3_errmsg(db)));
  return {stmt, &sqlite3_finalize};
}

std::string text_column(sqlite3_stmt* stmt, int column) {
  const unsigned char* t = sqlite3_column_text(stmt, column);
  return t != nullptr ? reinterpret_cast<const char*>(t) : "";
}

// One CSV record (RFC 4180 quoting, as io/results writes it).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') fields.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else fields.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

struct PedestrianRow {
  PedestrianLabel label;
  double radius = 0.0;
};

std::vector<PedestrianRow> read_pedestrians_csv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw ScenarioError(file.string(), "", "cannot read (is this a pedroute run directory?)");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = csv_fields(line);
  auto column = [&](const char* name) {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    throw ScenarioError(file.string(), fmt::format("/columns/{}", name), "missing column");
  };
  const std::size_t c_id = column("id"), c_group = column("group"), c_group_name = column("group_name"),
                    c_radius = column("radius"), c_route = column("route"), c_route_index = column("route_index");
  std::vector<PedestrianRow> rows;
  long row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    const std::vector<std::string> f = csv_fields(line);
    const std::string where = fmt::format("/rows/{}", row);
    if (f.size() != header.size()) throw ScenarioError(file.string(), where, "wrong number of fields");
    auto number = [&](std::size_t c) {
      char* end = nullptr;
      const double v = std::strtod(f[c].c_str(), &end);
      if (f[c].empty() || *end != '\0') throw ScenarioError(file.string(), where + "/" + header[c], "not a number");
      return v;
    };
    if (static_cast<std::size_t>(number(c_id)) != rows.size())
      throw ScenarioError(file.string(), where + "/id", "ids must count 0, 1, 2, … (one row per pedestrian)");
    rows.push_back({.label = {.group = static_cast<int>(number(c_group)), .group_name = f[c_group_name],
                              .route_index = static_cast<int>(number(c_route_index)), .route_name = f[c_route]},
                    .radius = number(c_radius)});
  }
  return rows;
}

std::string default_title(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (in) {
    const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
    if (s.is_object() && s.contains("scenario") && s.contains("seed"))
      return fmt::format("{}, seed {}", s["scenario"].get<std::string>(), s["seed"].dump());
  }
  return fs::absolute(dir).lexically_normal().filename().string();
}

}  // namespace

Playback read_run_directory(const fs::path& dir, const RunDirectoryOptions& options) {
  const fs::path db_file = dir / "trajectories.sqlite";
  if (!fs::is_regular_file(db_file))
    throw ScenarioError(db_file.string(), "", "no trajectory file (the run needs trajectories: not --no-trajectories)");
  if (!(options.fps > 0.0)) throw ScenarioError(db_file.string(), "", fmt::format("--fps must be > 0, not {}", options.fps));
  const std::vector<PedestrianRow> people = read_pedestrians_csv(dir / "pedestrians.csv");

  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(db_file.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
  Database db(raw, &sqlite3_close);
  if (rc != SQLITE_OK) throw ScenarioError(db_file.string(), "", "cannot open as SQLite");

  Playback out;
  double file_fps = 0.0;
  {
    Statement s = prepare(db.get(), db_file, "/metadata", "SELECT value FROM metadata WHERE key = 'fps'");
    if (sqlite3_step(s.get()) == SQLITE_ROW) file_fps = std::strtod(text_column(s.get(), 0).c_str(), nullptr);
    if (!(file_fps > 0.0)) throw ScenarioError(db_file.string(), "/metadata/fps", "missing or not a positive number");
  }
  std::string wkt;
  {
    Statement s = prepare(db.get(), db_file, "/geometry", "SELECT wkt FROM geometry LIMIT 1");
    if (sqlite3_step(s.get()) == SQLITE_ROW) wkt = text_column(s.get(), 0);
  }
  const Geometry* scenario_geometry = options.scenario != nullptr ? &options.scenario->geometry : nullptr;
  if (scenario_geometry != nullptr && walkable_wkt(*scenario_geometry) != wkt)
    throw ScenarioError(options.scenario->source.string(), "/geometry",
                        fmt::format("not the geometry of the run in {}", dir.string()));
  try {
    out.geometry = playback_geometry(wkt, scenario_geometry);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(db_file.string(), "/geometry/wkt", e.what());
  }
  if (options.scenario != nullptr) {
    const DensitySettings& d = options.scenario->output.density;
    out.density = {.lattice_m = d.lattice_m, .diameter_m = d.diameter_m, .window_s = d.average_s};
  }

  const long step = decimation_step(file_fps, options.fps);
  out.fps = file_fps / static_cast<double>(step);
  out.title = options.title.empty() ? default_title(dir) : options.title;

  std::vector<TrackedPedestrian> tracks(people.size());
  Statement rows = prepare(db.get(), db_file, "/trajectory_data",
                           "SELECT frame, id, pos_x, pos_y FROM trajectory_data WHERE frame % ?1 = 0 ORDER BY frame, id");
  sqlite3_bind_int64(rows.get(), 1, step);
  int status = SQLITE_ROW;
  while ((status = sqlite3_step(rows.get())) == SQLITE_ROW) {
    const long frame = static_cast<long>(sqlite3_column_int64(rows.get(), 0)) / step;
    const long id = static_cast<long>(sqlite3_column_int64(rows.get(), 1));
    if (id < 0 || id >= static_cast<long>(tracks.size()))
      throw ScenarioError(db_file.string(), "/trajectory_data/id",
                          fmt::format("pedestrian {} is not in pedestrians.csv ({} rows)", id, tracks.size()));
    TrackedPedestrian& t = tracks[static_cast<std::size_t>(id)];
    if (t.positions.empty()) t.first_frame = frame;
    else if (t.first_frame + static_cast<long>(t.positions.size()) != frame)
      throw ScenarioError(db_file.string(), "/trajectory_data",
                          fmt::format("pedestrian {} is missing from frame {}", id, (t.first_frame + t.positions.size()) * step));
    t.positions.push_back({sqlite3_column_double(rows.get(), 2), sqlite3_column_double(rows.get(), 3)});
    out.frames = std::max(out.frames, frame + 1);
  }
  if (status != SQLITE_DONE)
    throw ScenarioError(db_file.string(), "/trajectory_data", fmt::format("cannot read: {}", sqlite3_errmsg(db.get())));

  // Pedestrians never written (created and gone between two frames) are left out.
  std::vector<PedestrianLabel> labels;
  for (std::size_t id = 0; id < tracks.size(); ++id) {
    if (tracks[id].positions.empty()) continue;
    tracks[id].id = static_cast<int>(id);
    tracks[id].radius = people[id].radius;
    out.pedestrians.push_back(std::move(tracks[id]));
    labels.push_back(people[id].label);
  }
  label_pedestrians(out, labels);
  return out;
}

}  // namespace pedroute
