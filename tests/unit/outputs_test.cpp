// Output files: the trajectory database must be exactly what PedPy's JuPedSim loader reads (schema,
// index, metadata, one row per pedestrian and frame); result files must agree with hand-computed
// statistics; fields must round-trip bit for bit; nothing may be left half-written.
#include <sqlite3.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "outputs/field_files.hpp"
#include "common/files.hpp"
#include "outputs/run_results.hpp"
#include "outputs/trajectory_writer.hpp"

namespace pedroute {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            (std::string("pedroute_outputs_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool has_temp_file(const fs::path& dir) {
  for (const auto& name : files_in(dir))
    if (name.find(".tmp-") != std::string::npos) return true;
  return false;
}

// Minimal RFC 4180 reader (quoted fields with doubled quotes); rows of cells.
std::vector<std::vector<std::string>> read_csv(const fs::path& file) {
  const std::string text = read_file(file);
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (quoted) {
      if (c == '"' && k + 1 < text.size() && text[k + 1] == '"') {
        cell += '"';
        ++k;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      row.push_back(cell);
      cell.clear();
      rows.push_back(row);
      row.clear();
    } else {
      cell += c;
    }
  }
  EXPECT_TRUE(row.empty() && cell.empty()) << file << " does not end with a newline";
  return rows;
}

// --- SQLite helpers -------------------------------------------------------------------------

class Db {
 public:
  explicit Db(const fs::path& file) {
    EXPECT_EQ(sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK) << file;
  }
  ~Db() { sqlite3_close(db_); }
  // All rows of a query as text (NULL → "<null>").
  std::vector<std::vector<std::string>> rows(const std::string& sql) const {
    sqlite3_stmt* stmt = nullptr;
    std::vector<std::vector<std::string>> out;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db_);
      return out;
    }
    while (sqlite3_step(stmt) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
        const auto* text = sqlite3_column_text(stmt, c);
        row.push_back(text ? reinterpret_cast<const char*>(text) : "<null>");
      }
      out.push_back(row);
    }
    sqlite3_finalize(stmt);
    return out;
  }
  // All rows as doubles (exact for REAL columns, unlike their text rendering).
  std::vector<std::vector<double>> numbers(const std::string& sql) const {
    sqlite3_stmt* stmt = nullptr;
    std::vector<std::vector<double>> out;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db_);
      return out;
    }
    while (sqlite3_step(stmt) == SQLITE_ROW) {
      std::vector<double> row;
      for (int c = 0; c < sqlite3_column_count(stmt); ++c) row.push_back(sqlite3_column_double(stmt, c));
      out.push_back(row);
    }
    sqlite3_finalize(stmt);
    return out;
  }
  double number(const std::string& sql) const {
    sqlite3_stmt* stmt = nullptr;
    double v = NAN;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK && sqlite3_step(stmt) == SQLITE_ROW)
      v = sqlite3_column_double(stmt, 0);
    else
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db_);
    sqlite3_finalize(stmt);
    return v;
  }

 private:
  sqlite3* db_ = nullptr;
};

// --- A synthetic run: three pedestrians on analytic paths --------------------------------------

constexpr double kDt = 0.05;
constexpr double kFps = 10.0;  // every 2nd step
constexpr long kSteps = 41;    // steps 0..40 → output frames 0..20
const std::string kWkt = "MULTIPOLYGON(((0 0,10 0,10 4,0 4,0 0)))";

struct Frame {
  std::vector<int> id;
  std::vector<Vec2> position, velocity;
  AgentsView view(long step) const {
    AgentsView v;
    v.frame = step;
    v.time_s = static_cast<double>(step) * kDt;
    v.id = id;
    v.position = position;
    v.velocity = velocity;
    return v;
  }
};

// Pedestrian 0 walks +x at 1 m/s, 1 walks diagonally, 2 walks −y until t = 1 s and then stands.
Frame synthetic_frame(long step) {
  const double t = static_cast<double>(step) * kDt;
  Frame f;
  f.id = {0, 1, 2};
  f.position = {{1.0 + t, 1.0}, {2.0 + 0.6 * t, 1.0 + 0.8 * t}, {5.0, 3.5 - std::min(t, 1.0)}};
  f.velocity = {{1.0, 0.0}, {0.6, 0.8}, {0.0, t < 1.0 ? -0.5 : 0.0}};
  return f;
}

void write_synthetic(TrajectoryWriter& writer) {
  for (long step = 0; step < kSteps; ++step) {
    if (!writer.wants(step)) continue;
    const Frame f = synthetic_frame(step);
    writer.write(f.view(step));
  }
}

TEST(TrajectoryWriter, SchemaIndexAndMetadataAreJuPedSimVersion2) {
  TempDir dir;
  const fs::path db_path = dir.path() / "trajectories.sqlite";
  {
    TrajectoryWriter writer(db_path, kWkt, kFps, kDt);
    write_synthetic(writer);
    EXPECT_FALSE(fs::exists(db_path)) << "visible before finish()";
    writer.finish();
  }
  EXPECT_EQ(files_in(dir.path()), std::vector<std::string>{"trajectories.sqlite"});
  Db db(db_path);

  // Columns, in order, with the types JuPedSim declares.
  const std::vector<std::vector<std::string>> expected_columns = {
      {"frame", "INTEGER"}, {"id", "INTEGER"}, {"pos_x", "REAL"}, {"pos_y", "REAL"}, {"ori_x", "REAL"}, {"ori_y", "REAL"}};
  EXPECT_EQ(db.rows("SELECT name, type FROM pragma_table_info('trajectory_data')"), expected_columns);
  EXPECT_EQ(db.rows("SELECT name, type, pk FROM pragma_table_info('metadata')"),
            (std::vector<std::vector<std::string>>{{"key", "TEXT", "1"}, {"value", "TEXT", "0"}}));
  EXPECT_EQ(db.rows("SELECT name, type FROM pragma_table_info('geometry')"),
            (std::vector<std::vector<std::string>>{{"hash", "INTEGER"}, {"wkt", "TEXT"}}));
  EXPECT_EQ(db.rows("SELECT name, type FROM pragma_table_info('frame_data')"),
            (std::vector<std::vector<std::string>>{{"frame", "INTEGER"}, {"geometry_hash", "INTEGER"}}));

  // The (frame, id) index under JuPedSim's name.
  EXPECT_EQ(db.rows("SELECT tbl_name FROM sqlite_master WHERE type = 'index' AND name = 'frame_id_idx'"),
            std::vector<std::vector<std::string>>{{"trajectory_data"}});
  EXPECT_EQ(db.rows("SELECT name FROM pragma_index_info('frame_id_idx') ORDER BY seqno"),
            (std::vector<std::vector<std::string>>{{"frame"}, {"id"}}));

  // Metadata: exactly these keys; version 2; fps such that frame / fps is the simulated time.
  EXPECT_EQ(db.rows("SELECT key FROM metadata ORDER BY key"),
            (std::vector<std::vector<std::string>>{{"fps"}, {"version"}, {"xmax"}, {"xmin"}, {"ymax"}, {"ymin"}}));
  EXPECT_EQ(db.rows("SELECT value FROM metadata WHERE key = 'version'"), std::vector<std::vector<std::string>>{{"2"}});
  EXPECT_DOUBLE_EQ(std::stod(db.rows("SELECT value FROM metadata WHERE key = 'fps'")[0][0]), kFps);

  // Extent = range of written positions (independently: the analytic paths at t = 0 and 2 s).
  auto meta = [&](const char* key) { return std::stod(db.rows(std::string("SELECT value FROM metadata WHERE key = '") + key + "'")[0][0]); };
  EXPECT_DOUBLE_EQ(meta("xmin"), 1.0);
  EXPECT_DOUBLE_EQ(meta("xmax"), 5.0);
  EXPECT_DOUBLE_EQ(meta("ymin"), 1.0);
  EXPECT_DOUBLE_EQ(meta("ymax"), 3.5);

  // Rows: 21 frames × 3 pedestrians, frames numbered 0..20, each (frame, id) once.
  const int frames = 21;
  EXPECT_EQ(db.number("SELECT COUNT(*) FROM trajectory_data"), frames * 3);
  EXPECT_EQ(db.number("SELECT COUNT(DISTINCT frame) FROM trajectory_data"), frames);
  EXPECT_EQ(db.number("SELECT MIN(frame) FROM trajectory_data"), 0);
  EXPECT_EQ(db.number("SELECT MAX(frame) FROM trajectory_data"), frames - 1);
  EXPECT_EQ(db.number("SELECT COUNT(*) FROM (SELECT DISTINCT frame, id FROM trajectory_data)"), frames * 3);
  EXPECT_EQ(db.number("SELECT COUNT(*) FROM trajectory_data WHERE typeof(frame) != 'integer' OR typeof(pos_x) != 'real'"), 0);

  // PedPy's own query; positions are stored exactly (frame k is step 2k, t = k / fps).
  for (const auto& row : db.numbers("SELECT frame, id, pos_x AS x, pos_y AS y FROM trajectory_data")) {
    const long step = static_cast<long>(row[0]) * 2;
    const Frame f = synthetic_frame(step);
    const int id = static_cast<int>(row[1]);
    EXPECT_EQ(row[2], f.position[id].x);
    EXPECT_EQ(row[3], f.position[id].y);
  }

  // Orientation: unit walking direction; pedestrian 2 keeps facing −y after stopping at t = 1 s.
  EXPECT_LT(db.number("SELECT MAX(ABS(ori_x*ori_x + ori_y*ori_y - 1)) FROM trajectory_data"), 1e-12);
  EXPECT_NEAR(db.number("SELECT MAX(ABS(ori_x - 0.6) + ABS(ori_y - 0.8)) FROM trajectory_data WHERE id = 1"), 0.0, 1e-12);
  EXPECT_EQ(db.number("SELECT COUNT(*) FROM trajectory_data WHERE id = 2 AND (ori_x != 0 OR ori_y != -1)"), 0);
  EXPECT_EQ(db.number("SELECT COUNT(*) FROM trajectory_data WHERE id = 2 AND frame > 10"), 10);

  // One geometry row with the walkable WKT; every frame points at it (PedPy v2 walkable-area loader).
  EXPECT_EQ(db.rows("SELECT wkt FROM geometry"), std::vector<std::vector<std::string>>{{kWkt}});
  EXPECT_EQ(db.number("SELECT COUNT(*) FROM frame_data"), frames);
  EXPECT_EQ(db.number("SELECT COUNT(*) FROM frame_data JOIN geometry ON frame_data.geometry_hash = geometry.hash"), frames);
}

TEST(TrajectoryWriter, FrameCadenceMatchesFpsAndCsvMirrorsDatabase) {
  TempDir dir;
  const fs::path db_path = dir.path() / "t.sqlite", csv_path = dir.path() / "t.csv";
  // fps 8 at dt 0.05: every round(2.5) = 3 steps; the file must say the true rate 1/(3·0.05).
  const double fps = 8.0;
  {
    TrajectoryWriter writer(db_path, kWkt, fps, kDt, csv_path);
    for (long step = 0; step < kSteps; ++step) {
      EXPECT_EQ(writer.wants(step), step % 3 == 0) << step;
      if (writer.wants(step)) writer.write(synthetic_frame(step).view(step));
    }
    writer.write(synthetic_frame(1).view(1));  // not an output step: ignored
    writer.finish();
  }
  Db db(db_path);
  const double written_fps = std::stod(db.rows("SELECT value FROM metadata WHERE key = 'fps'")[0][0]);
  EXPECT_NEAR(written_fps, 1.0 / (3 * kDt), 1e-12);

  const auto csv = read_csv(csv_path);
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv[0], (std::vector<std::string>{"frame", "time_s", "id", "x", "y", "vx", "vy"}));
  const int frames = 14;  // steps 0, 3, ..., 39
  ASSERT_EQ(csv.size(), 1u + frames * 3);
  EXPECT_EQ(db.number("SELECT COUNT(*) FROM trajectory_data"), frames * 3);
  for (std::size_t r = 1; r < csv.size(); ++r) {
    const long frame = std::stol(csv[r][0]);
    const double time = std::stod(csv[r][1]);
    EXPECT_NEAR(frame / written_fps, time, 1e-9) << "frame numbers must be time × fps";
    const Frame f = synthetic_frame(frame * 3);
    const int id = std::stoi(csv[r][2]);
    EXPECT_NEAR(std::stod(csv[r][3]), f.position[id].x, 1e-4);
    EXPECT_NEAR(std::stod(csv[r][4]), f.position[id].y, 1e-4);
    EXPECT_NEAR(std::stod(csv[r][5]), f.velocity[id].x, 1e-4);
    EXPECT_NEAR(std::stod(csv[r][6]), f.velocity[id].y, 1e-4);
  }
  EXPECT_FALSE(has_temp_file(dir.path()));
}

TEST(TrajectoryWriter, ManyPedestriansAreAllWrittenExactly) {
  // 130 pedestrians × 5 frames = 650 rows: crosses the writer's internal batch size, with a remainder.
  TempDir dir;
  const int n = 130, frames = 5;
  std::vector<int> id(n);
  std::vector<Vec2> position(n), velocity(n, Vec2{0.3, -0.4});
  for (int k = 0; k < n; ++k) id[k] = n - 1 - k;  // ids need not be in order
  {
    TrajectoryWriter writer(dir.path() / "t.sqlite", kWkt, kFps, kDt);
    for (long step = 0; step < 2 * frames; step += 2) {
      for (int k = 0; k < n; ++k) position[k] = {0.01 * id[k] + 0.1 * step, 1.0 / (1 + id[k])};
      AgentsView v;
      v.frame = step;
      v.id = id;
      v.position = position;
      v.velocity = velocity;
      writer.write(v);
    }
    writer.finish();
  }
  Db db(dir.path() / "t.sqlite");
  const auto rows = db.numbers("SELECT frame, id, pos_x, pos_y, ori_x, ori_y FROM trajectory_data ORDER BY frame, id");
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(n * frames));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int frame = static_cast<int>(r / n), pid = static_cast<int>(r % n);
    ASSERT_EQ(rows[r][0], frame);
    ASSERT_EQ(rows[r][1], pid);
    EXPECT_EQ(rows[r][2], 0.01 * pid + 0.1 * (2 * frame));
    EXPECT_EQ(rows[r][3], 1.0 / (1 + pid));
    EXPECT_NEAR(rows[r][4], 0.6, 1e-15);
    EXPECT_NEAR(rows[r][5], -0.8, 1e-15);
  }
}

TEST(TrajectoryWriter, UnfinishedWriterLeavesNothing) {
  TempDir dir;
  {
    TrajectoryWriter writer(dir.path() / "t.sqlite", kWkt, kFps, kDt, dir.path() / "t.csv");
    write_synthetic(writer);
    EXPECT_TRUE(has_temp_file(dir.path()));  // work in progress lives under temporary names
  }
  EXPECT_TRUE(files_in(dir.path()).empty());
}

TEST(TrajectoryWriter, EmptyRunUsesGeometryExtent) {
  TempDir dir;
  {
    TrajectoryWriter writer(dir.path() / "t.sqlite", kWkt, kFps, kDt);
    writer.finish();
  }
  Db db(dir.path() / "t.sqlite");
  EXPECT_EQ(db.number("SELECT COUNT(*) FROM trajectory_data"), 0);
  EXPECT_EQ(db.rows("SELECT key, value FROM metadata WHERE key IN ('xmin','xmax','ymin','ymax') ORDER BY key"),
            (std::vector<std::vector<std::string>>{{"xmax", "10"}, {"xmin", "0"}, {"ymax", "4"}, {"ymin", "0"}}));
}

TEST(TrajectoryWriter, UnwritablePathThrowsAndLeavesNothing) {
  TempDir dir;
  write_file_atomically(dir.path() / "plain_file", "x");
  EXPECT_ANY_THROW(TrajectoryWriter(dir.path() / "plain_file" / "t.sqlite", kWkt, kFps, kDt));
  EXPECT_ANY_THROW(TrajectoryWriter(dir.path() / "t.sqlite", kWkt, kFps, kDt, dir.path() / "plain_file" / "t.csv"));
  EXPECT_ANY_THROW(TrajectoryWriter(dir.path() / "t.sqlite", kWkt, 0.0, kDt));
  EXPECT_EQ(files_in(dir.path()), std::vector<std::string>{"plain_file"});
}

// --- Run results ------------------------------------------------------------------------------

World tiny_world() {
  World world;
  world.input.name = "tiny, \"quoted\"";
  world.input.model.types = builtin_pedestrian_types(SocialForceParams{});
  DemandGroup north;
  north.name = "north";
  north.routes = {RouteChoice{{"A", "exit"}, 0.5, "left"}, RouteChoice{{"exit"}, 0.5, ""}};
  DemandGroup south;
  south.name = "south";
  world.input.demand = {north, south};
  return world;
}

PedestrianRecord record(int id, int group, int route, double created, double entry, double arrival) {
  PedestrianRecord p;
  p.id = id;
  p.group = group;
  p.route = route;
  p.type = 4;  // M30-50 among the built-ins
  p.v0 = 1.25 + 0.01 * id;
  p.radius = 0.22;
  p.created_s = created;
  p.scheduled_s = created;  // entered when due
  p.measurement_entry_s = entry;
  p.arrival_s = arrival;
  return p;
}

// Travel times (arrival − creation): 12, 14, 16 (route "left"), 20 (route 2), 8 (south, direct).
// Measured (arrival − entry): 10, 11 (left), 16 (route 2), 7 (south). Two never arrive.
RunResult tiny_result() {
  RunResult r;
  r.pedestrians = {record(0, 0, 0, 0, 2, 12),   record(1, 0, 0, 0, 3, 14), record(2, 0, 0, 1, NAN, 17),
                   record(3, 0, 1, 0, 4, 20),   record(4, 0, 1, 2, 5, NAN), record(5, 1, -1, 0, 1, 8),
                   record(6, 1, -1, 0, NAN, NAN)};
  r.end_time_s = 12.5;
  r.present_at_end = 2;
  r.timed_out = true;
  LineCounts door;
  door.name = "door";
  door.crossings = {{0.5, 0, +1}, {1.0, 1, +1}, {1.2, 5, -1}, {3.7, 3, +1}};
  door.forward = 3;
  door.backward = 1;
  LineCounts gate;
  gate.name = "gate";
  r.lines = {door, gate};
  DensityMap map;
  map.lattice = GridSpec{0.0, 0.0, 0.2, 3, 2};
  map.time_s = 10.0;
  map.density = {0.5, NAN, 1.0, 1.5, 2.0, NAN};
  r.density_maps = {map};
  return r;
}

TEST(RunOutputs, PedestriansCsvHasOneRowPerPedestrianWithEmptyCellsForNaN) {
  TempDir dir;
  const World world = tiny_world();
  const RunResult result = tiny_result();
  write_run_outputs(dir.path(), world, result, 42);
  EXPECT_EQ(files_in(dir.path()),
            (std::vector<std::string>{"density_10s.csv", "exits.csv", "lines.csv", "pedestrians.csv", "summary.json"}));

  const auto rows = read_csv(dir.path() / "pedestrians.csv");
  ASSERT_EQ(rows.size(), 1 + result.pedestrians.size());
  const std::vector<std::string> header = {"id", "group", "group_name", "type", "v0", "radius", "route", "route_index",
                                           "created_s", "measurement_entry_s", "arrival_s", "travel_time_s",
                                           "measured_travel_time_s", "premovement_s", "scheduled_s", "entry_delay_s",
                                           "exit"};
  EXPECT_EQ(rows[0], header);
  std::map<std::string, int> column;
  for (std::size_t c = 0; c < header.size(); ++c) column[header[c]] = static_cast<int>(c);
  for (std::size_t k = 0; k < result.pedestrians.size(); ++k) {
    const auto& row = rows[k + 1];
    const PedestrianRecord& p = result.pedestrians[k];
    ASSERT_EQ(row.size(), header.size());
    EXPECT_EQ(std::stoi(row[column["id"]]), p.id);
    EXPECT_EQ(row[column["type"]], "M30-50");
    EXPECT_EQ(std::stod(row[column["v0"]]), p.v0);  // shortest round-trip text: exact
    EXPECT_EQ(row[column["arrival_s"]].empty(), std::isnan(p.arrival_s));
    EXPECT_EQ(row[column["measurement_entry_s"]].empty(), std::isnan(p.measurement_entry_s));
    EXPECT_EQ(row[column["measured_travel_time_s"]].empty(), std::isnan(p.arrival_s - p.measurement_entry_s));
    if (!std::isnan(p.arrival_s)) {
      EXPECT_EQ(std::stod(row[column["travel_time_s"]]), p.arrival_s - p.created_s);
    }
  }
  EXPECT_EQ(rows[1][column["route"]], "left");
  EXPECT_EQ(rows[4][column["route"]], "route 2");  // unnamed second route
  EXPECT_EQ(rows[6][column["route"]], "direct");
  EXPECT_EQ(rows[6][column["group_name"]], "south");
  EXPECT_EQ(rows[6][column["route_index"]], "-1");
}

TEST(RunOutputs, SummaryMatchesHandComputedStatistics) {
  TempDir dir;
  write_run_outputs(dir.path(), tiny_world(), tiny_result(), 42);
  const auto j = nlohmann::json::parse(read_file(dir.path() / "summary.json"));
  EXPECT_EQ(j["scenario"], "tiny, \"quoted\"");
  EXPECT_EQ(j["seed"], 42u);
  EXPECT_EQ(j["created"], 7);
  EXPECT_EQ(j["arrived"], 5);
  EXPECT_EQ(j["present_at_end"], 2);
  EXPECT_EQ(j["created"].get<int>() - j["arrived"].get<int>(), j["present_at_end"].get<int>());
  EXPECT_EQ(j["timed_out"], true);
  EXPECT_DOUBLE_EQ(j["end_time_s"].get<double>(), 12.5);
  // {12, 14, 16, 20, 8}: mean 14, sample variance 80/4.
  EXPECT_DOUBLE_EQ(j["mean_travel_time_s"].get<double>(), 14.0);
  EXPECT_DOUBLE_EQ(j["sd_travel_time_s"].get<double>(), std::sqrt(20.0));
  EXPECT_DOUBLE_EQ(j["last_arrival_s"].get<double>(), 20.0);
  // {10, 11, 16, 7}: mean 11, sample variance 42/3.
  EXPECT_EQ(j["measured"], 4);
  EXPECT_DOUBLE_EQ(j["mean_measured_travel_time_s"].get<double>(), 11.0);
  EXPECT_DOUBLE_EQ(j["sd_measured_travel_time_s"].get<double>(), std::sqrt(14.0));

  const auto& routes = j["routes"];
  ASSERT_EQ(routes.size(), 3u);
  const auto& left = routes.at("north: left");
  EXPECT_EQ(left["created"], 3);
  EXPECT_EQ(left["arrived"], 3);
  EXPECT_DOUBLE_EQ(left["mean_travel_time_s"].get<double>(), 14.0);
  EXPECT_DOUBLE_EQ(left["sd_travel_time_s"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(left["mean_measured_travel_time_s"].get<double>(), 10.5);
  EXPECT_DOUBLE_EQ(left["sd_measured_travel_time_s"].get<double>(), std::sqrt(0.5));
  const auto& second = routes.at("north: route 2");
  EXPECT_EQ(second["route_index"], 1);
  EXPECT_EQ(second["created"], 2);
  EXPECT_EQ(second["arrived"], 1);
  EXPECT_DOUBLE_EQ(second["mean_travel_time_s"].get<double>(), 20.0);
  EXPECT_TRUE(second["sd_travel_time_s"].is_null());  // one value: no sample sd
  const auto& direct = routes.at("south: direct");
  EXPECT_EQ(direct["route_index"], -1);
  EXPECT_DOUBLE_EQ(direct["mean_measured_travel_time_s"].get<double>(), 7.0);
  // Per-route counts add up to the totals.
  int created = 0, arrived = 0;
  for (const auto& [name, r] : routes.items()) {
    created += r["created"].get<int>();
    arrived += r["arrived"].get<int>();
  }
  EXPECT_EQ(created, 7);
  EXPECT_EQ(arrived, 5);

  EXPECT_EQ(j["lines"]["door"], (nlohmann::json{{"forward", 3}, {"backward", 1}, {"total", 4}}));
  EXPECT_EQ(j["lines"]["gate"]["total"], 0);
}

TEST(RunOutputs, LinesCsvIsCumulativePerSecondAndEndsAtTheTotals) {
  TempDir dir;
  const RunResult result = tiny_result();
  write_lines_csv(dir.path() / "lines.csv", result);
  const auto rows = read_csv(dir.path() / "lines.csv");
  EXPECT_EQ(rows[0], (std::vector<std::string>{"line", "time_s", "forward", "backward", "total"}));
  // Bins end at t = 0, 1, ..., ceil(12.5) = 13 for each of the two lines.
  ASSERT_EQ(rows.size(), 1u + 2 * 14);
  std::map<std::pair<std::string, int>, std::vector<int>> at;
  for (std::size_t r = 1; r < rows.size(); ++r)
    at[{rows[r][0], std::stoi(rows[r][1])}] = {std::stoi(rows[r][2]), std::stoi(rows[r][3]), std::stoi(rows[r][4])};
  auto door = [&](int t) { return at[std::make_pair(std::string("door"), t)]; };
  using Counts = std::vector<int>;
  EXPECT_EQ(door(0), (Counts{0, 0, 0}));
  EXPECT_EQ(door(1), (Counts{2, 0, 2}));  // crossings at 0.5 and exactly 1.0
  EXPECT_EQ(door(2), (Counts{2, 1, 3}));
  EXPECT_EQ(door(3), (Counts{2, 1, 3}));
  EXPECT_EQ(door(4), (Counts{3, 1, 4}));
  EXPECT_EQ(door(13), (Counts{result.lines[0].forward, result.lines[0].backward, 4}));
  EXPECT_EQ(at[std::make_pair(std::string("gate"), 13)], (Counts{0, 0, 0}));
  for (int t = 1; t <= 13; ++t)
    for (int c = 0; c < 3; ++c) EXPECT_GE(door(t)[c], door(t - 1)[c]) << "not cumulative at " << t;
}

TEST(RunOutputs, DensityCsvListsWalkableLatticePoints) {
  TempDir dir;
  const DensityMap map = tiny_result().density_maps[0];
  EXPECT_EQ(density_file_name(10.0), "density_10s.csv");
  EXPECT_EQ(density_file_name(62.5), "density_62.5s.csv");
  write_density_csv(dir.path() / "d.csv", map);
  const auto rows = read_csv(dir.path() / "d.csv");
  EXPECT_EQ(rows[0], (std::vector<std::string>{"x", "y", "density"}));
  ASSERT_EQ(rows.size(), 1u + 4);  // 6 lattice points, 2 outside (NaN)
  double sum = 0.0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const double x = std::stod(rows[r][0]), y = std::stod(rows[r][1]);
    const int i = static_cast<int>(std::floor(x / 0.2)), j = static_cast<int>(std::floor(y / 0.2));
    EXPECT_NEAR(x, (i + 0.5) * 0.2, 1e-12);
    EXPECT_NEAR(y, (j + 0.5) * 0.2, 1e-12);
    EXPECT_EQ(std::stod(rows[r][2]), map.density[j * 3 + i]);
    sum += std::stod(rows[r][2]);
  }
  EXPECT_DOUBLE_EQ(sum, 5.0);
}

TEST(RunOutputs, UnwritableDirectoryThrowsAndLeavesNothing) {
  TempDir dir;
  write_file_atomically(dir.path() / "plain_file", "x");
  EXPECT_ANY_THROW(write_run_outputs(dir.path() / "plain_file" / "out", tiny_world(), tiny_result(), 1));
  // A directory that exists but where a file name is taken by a directory: rename fails.
  fs::create_directories(dir.path() / "out" / "summary.json" / "blocker");
  EXPECT_ANY_THROW(write_run_outputs(dir.path() / "out", tiny_world(), tiny_result(), 1));
  EXPECT_FALSE(has_temp_file(dir.path() / "out"));
  EXPECT_EQ(read_file(dir.path() / "plain_file"), "x");
}

// --- Distance fields ---------------------------------------------------------------------------

TEST(FieldIo, RoundTripIsBitExactAndCsvMarksUnreachable) {
  TempDir dir;
  Grid grid;
  grid.spec = GridSpec{0.1 + 0.2, -1.0 / 3.0, 0.15, 4, 3};  // coordinates that need all 17 digits
  grid.walkable = {1, 1, 1, 0, 1, 1, 1, 0, 1, 1, 1, 1};
  std::vector<double> values = {0.0, 0.15, std::nextafter(0.3, 1.0), kInfinity, -0.0, 1e-310,  // subnormal
                                std::numbers::pi, kInfinity, kInfinity, 2.0 / 3.0, 1e300, 7.25};
  const DistanceField field(grid.spec, values);
  write_field(dir.path() / "exit", field, "exit", grid, true);
  EXPECT_EQ(files_in(dir.path() / "exit"), (std::vector<std::string>{"field.bin", "field.csv", "field.json"}));

  // Raw layout: 8 bytes per cell, little-endian; cell 1 (i=1, j=0) is 0.15.
  const std::string bin = read_file(dir.path() / "exit" / "field.bin");
  ASSERT_EQ(bin.size(), values.size() * 8);
  std::uint64_t bits = 0;
  for (int b = 0; b < 8; ++b) bits |= std::uint64_t(static_cast<unsigned char>(bin[8 + b])) << (8 * b);
  EXPECT_EQ(bits, std::bit_cast<std::uint64_t>(0.15));

  const StoredField back = read_field(dir.path() / "exit");
  EXPECT_EQ(back.target, "exit");
  EXPECT_EQ(back.field.spec().nx, 4);
  EXPECT_EQ(back.field.spec().ny, 3);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.field.spec().x0), std::bit_cast<std::uint64_t>(grid.spec.x0));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.field.spec().y0), std::bit_cast<std::uint64_t>(grid.spec.y0));
  EXPECT_EQ(back.field.spec().h, grid.spec.h);
  ASSERT_EQ(back.field.values().size(), values.size());
  for (std::size_t k = 0; k < values.size(); ++k)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back.field.values()[k]), std::bit_cast<std::uint64_t>(values[k])) << k;

  const auto json = nlohmann::json::parse(read_file(dir.path() / "exit" / "field.json"));
  EXPECT_EQ(json["dtype"], "float64");
  EXPECT_EQ(json["byte_order"], "little");
  EXPECT_EQ(json["target"], "exit");

  // CSV: one row per walkable cell (10), "inf" exactly where a walkable cell is unreachable (index 8).
  const auto rows = read_csv(dir.path() / "exit" / "field.csv");
  EXPECT_EQ(rows[0], (std::vector<std::string>{"x", "y", "value"}));
  ASSERT_EQ(rows.size(), 1u + 10);
  int inf_rows = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r][2] == "inf") {
      ++inf_rows;
      EXPECT_NEAR(std::stod(rows[r][0]), grid.spec.centre(8).x, 1e-12);
      EXPECT_NEAR(std::stod(rows[r][1]), grid.spec.centre(8).y, 1e-12);
    }
  }
  EXPECT_EQ(inf_rows, 1);
}

TEST(FieldIo, TruncatedValuesAreRejected) {
  TempDir dir;
  Grid grid;
  grid.spec = GridSpec{0.0, 0.0, 1.0, 2, 2};
  grid.walkable = {1, 1, 1, 1};
  write_field(dir.path(), DistanceField(grid.spec, {0.0, 1.0, 1.0, 1.5}), "t", grid);
  EXPECT_NO_THROW(read_field(dir.path()));
  const std::string bin = read_file(dir.path() / "field.bin");
  write_file_atomically(dir.path() / "field.bin", bin.substr(0, bin.size() - 1));
  EXPECT_THROW(read_field(dir.path()), std::runtime_error);
  EXPECT_THROW(read_field(dir.path() / "missing"), std::runtime_error);
}

}  // namespace
}  // namespace pedroute

namespace pedroute {
namespace {

// Per-exit outputs against a hand count: two exits, arrivals at 3, 4.2 (west) and 4.5 (east).
TEST(RunOutputs, ExitsCsvAndSummaryCountEachExit) {
  World world;
  world.input.name = "two exits";
  world.input.model.types = builtin_pedestrian_types(SocialForceParams{});
  world.input.geometry.areas = {{"west", AreaKind::Destination, {}}, {"east", AreaKind::Destination, {}}};
  DemandGroup g;
  g.name = "g";
  g.destinations = {"west", "east"};
  world.input.demand = {g};
  RunResult r;
  r.pedestrians = {record(0, 0, -1, 0, NAN, 3.0), record(1, 0, -1, 1, NAN, 4.2), record(2, 0, -1, 0.5, NAN, 4.5),
                   record(3, 0, -1, 2, NAN, NAN)};
  r.pedestrians[0].exit = 0, r.pedestrians[1].exit = 0, r.pedestrians[2].exit = 1;
  r.pedestrians[3].scheduled_s = 0.5;  // entered 1.5 s late
  r.end_time_s = 5.0;
  TempDir dir;
  write_run_outputs(dir.path(), world, r, 1);
  const auto rows = read_csv(dir.path() / "exits.csv");
  ASSERT_EQ(rows.size(), 1u + 2u * 6u);  // header, bins t = 0..5 per exit
  EXPECT_EQ(rows[0], (std::vector<std::string>{"exit", "time_s", "arrived", "cumulative"}));
  EXPECT_EQ(rows[4], (std::vector<std::string>{"west", "3", "1", "1"}));
  EXPECT_EQ(rows[6], (std::vector<std::string>{"west", "5", "1", "2"}));
  EXPECT_EQ(rows[12], (std::vector<std::string>{"east", "5", "1", "1"}));
  const auto j = nlohmann::json::parse(read_file(dir.path() / "summary.json"));
  EXPECT_EQ(j["exits"]["west"]["arrived"], 2);
  EXPECT_DOUBLE_EQ(j["exits"]["west"]["mean_travel_time_s"].get<double>(), (3.0 + 3.2) / 2);
  EXPECT_DOUBLE_EQ(j["exits"]["east"]["share"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(j["entry_delay"]["delayed"], 1);
  EXPECT_DOUBLE_EQ(j["entry_delay"]["max_s"].get<double>(), 1.5);
}

}  // namespace
}  // namespace pedroute
