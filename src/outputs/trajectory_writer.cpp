// SQLite trajectory file in JuPedSim's layout, database version 2 (what PedPy's
// load_trajectory_from_jupedsim_sqlite / load_walkable_area_from_jupedsim_sqlite read):
//   trajectory_data(frame INTEGER, id INTEGER, pos_x REAL, pos_y REAL, ori_x REAL, ori_y REAL)
//   index frame_id_idx ON trajectory_data(frame, id)
//   metadata(key TEXT PRIMARY KEY, value TEXT): version "2", fps, xmin, xmax, ymin, ymax
//   geometry(hash INTEGER, wkt TEXT) and frame_data(frame INTEGER, geometry_hash INTEGER)
// Speed matters (a run writes millions of rows): one transaction for the whole file, prepared
// statements, no journal and no fsync (the file is a temporary until finish() renames it, so a
// crash can never leave a broken file under the real name), and the index is built once at the end.
#include "outputs/trajectory_writer.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "common/files.hpp"
#include "common/hash.hpp"

namespace pedroute {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr const char* kSchema =
    "CREATE TABLE trajectory_data ("
    " frame INTEGER NOT NULL, id INTEGER NOT NULL,"
    " pos_x REAL NOT NULL, pos_y REAL NOT NULL,"
    " ori_x REAL NOT NULL, ori_y REAL NOT NULL);"
    "CREATE TABLE metadata (key TEXT NOT NULL UNIQUE PRIMARY KEY, value TEXT NOT NULL);"
    "CREATE TABLE geometry (hash INTEGER NOT NULL, wkt TEXT NOT NULL);"
    "CREATE TABLE frame_data (frame INTEGER NOT NULL, geometry_hash INTEGER NOT NULL);";

// Bounding box of all coordinates in a WKT string (numbers alternate x, y); used for the metadata
// extent when no pedestrian was ever written.
std::optional<Box> wkt_bounds(const std::string& wkt) {
  std::vector<double> numbers;
  const char* p = wkt.c_str();
  while (*p != '\0') {
    if ((*p >= '0' && *p <= '9') || *p == '-' || *p == '+' || *p == '.') {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      if (end == p) {
        ++p;
        continue;
      }
      numbers.push_back(v);
      p = end;
    } else {
      ++p;
    }
  }
  if (numbers.size() < 2) return std::nullopt;
  Box box{{kInf, kInf}, {-kInf, -kInf}};
  for (std::size_t k = 0; k + 1 < numbers.size(); k += 2) {
    box.min = {std::min(box.min.x, numbers[k]), std::min(box.min.y, numbers[k + 1])};
    box.max = {std::max(box.max.x, numbers[k]), std::max(box.max.y, numbers[k + 1])};
  }
  return box;
}

}  // namespace

struct TrajectoryWriter::Impl {
  AtomicFile db_file;
  std::optional<AtomicFile> csv_file;
  sqlite3* db = nullptr;
  sqlite3_stmt* insert_row = nullptr;    // one row (for the remainder at the end)
  sqlite3_stmt* insert_batch = nullptr;  // kBatch rows per statement: less per-row VM overhead
  struct Row {
    long frame;
    int id;
    double x, y, ori_x, ori_y;
  };
  static constexpr int kBatch = 64;
  std::vector<Row> pending;
  sqlite3_stmt* insert_frame = nullptr;
  std::ofstream csv;
  std::string csv_buffer;

  std::string wkt;
  std::int64_t geometry_hash = 0;
  long every_n = 1;
  double fps = 0.0;  // the frame rate actually written: 1 / (every_n · dt)
  std::vector<Vec2> orientation;  // last non-zero walking direction per pedestrian id
  Box extent{{kInf, kInf}, {-kInf, -kInf}};
  bool any_row = false;
  bool finished = false;

  explicit Impl(const std::filesystem::path& sqlite_path) : db_file(sqlite_path) {}

  ~Impl() { close(); }

  void close() {
    finalize_statements();
    if (db != nullptr) sqlite3_close(db);
    db = nullptr;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw FileError(db_file.target(), fmt::format("{}: {}", what, db != nullptr ? sqlite3_errmsg(db) : "cannot open"));
  }

  void exec(const char* sql) {
    if (sqlite3_exec(db, sql, nullptr, nullptr, nullptr) != SQLITE_OK) fail(sql);
  }

  sqlite3_stmt* prepare(const char* sql) {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr) != SQLITE_OK) fail(sql);
    return stmt;
  }

  void finalize_statements() {
    sqlite3_finalize(insert_row);
    sqlite3_finalize(insert_batch);
    sqlite3_finalize(insert_frame);
    insert_row = insert_batch = insert_frame = nullptr;
  }

  static void bind_row(sqlite3_stmt* stmt, int first, const Row& r) {
    sqlite3_bind_int64(stmt, first, r.frame);
    sqlite3_bind_int64(stmt, first + 1, r.id);
    sqlite3_bind_double(stmt, first + 2, r.x);
    sqlite3_bind_double(stmt, first + 3, r.y);
    sqlite3_bind_double(stmt, first + 4, r.ori_x);
    sqlite3_bind_double(stmt, first + 5, r.ori_y);
  }

  // Full batches go through insert_batch; with all = true the remainder row by row.
  void flush_rows(bool all) {
    if (pending.size() == static_cast<std::size_t>(kBatch)) {
      for (int k = 0; k < kBatch; ++k) bind_row(insert_batch, 6 * k + 1, pending[k]);
      step_and_reset(insert_batch, "insert trajectory_data");
      pending.clear();
    }
    if (!all) return;
    for (const Row& r : pending) {
      bind_row(insert_row, 1, r);
      step_and_reset(insert_row, "insert trajectory_data");
    }
    pending.clear();
  }

  void step_and_reset(sqlite3_stmt* stmt, const char* what) {
    if (sqlite3_step(stmt) != SQLITE_DONE) fail(what);
    sqlite3_reset(stmt);
  }

  void put_metadata(const char* key, const std::string& value) {
    sqlite3_stmt* stmt = prepare("INSERT OR REPLACE INTO metadata (key, value) VALUES (?, ?)");
    sqlite3_bind_text(stmt, 1, key, -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(stmt, 2, value.c_str(), -1, SQLITE_TRANSIENT);
    const int rc = sqlite3_step(stmt);
    sqlite3_finalize(stmt);
    if (rc != SQLITE_DONE) fail("insert metadata");
  }

  void flush_csv() {
    csv.write(csv_buffer.data(), static_cast<std::streamsize>(csv_buffer.size()));
    csv_buffer.clear();
    if (!csv) throw FileError(csv_file->target(), "cannot write the file");
  }
};

long frame_stride(double fps, double dt_s) { return std::max(1L, std::lround(1.0 / (fps * dt_s))); }

TrajectoryWriter::TrajectoryWriter(const std::filesystem::path& sqlite_path, const std::string& walkable_wkt,
                                   double fps, double dt_s, const std::filesystem::path& csv_path) {
  if (!(fps > 0.0) || !(dt_s > 0.0))
    throw std::invalid_argument(fmt::format("trajectory writer: fps ({}) and dt ({}) must be > 0", fps, dt_s));
  auto impl = std::make_unique<Impl>(sqlite_path);
  impl->every_n = frame_stride(fps, dt_s);
  impl->fps = 1.0 / (static_cast<double>(impl->every_n) * dt_s);
  impl->wkt = walkable_wkt;
  // JuPedSim stores Python's (salted) hash(wkt); any stable 64-bit value linking frame_data to
  // geometry will do, so FNV-1a keeps the file a pure function of its content.
  impl->geometry_hash = static_cast<std::int64_t>(fnv1a(walkable_wkt));

  std::error_code ignored;
  std::filesystem::remove(impl->db_file.temp_path(), ignored);  // stale temp of a crashed run
  if (sqlite3_open_v2(impl->db_file.temp_path().c_str(), &impl->db,
                      SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK)
    impl->fail("cannot create database");
  impl->exec("PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF; PRAGMA locking_mode=EXCLUSIVE;"
             " PRAGMA page_size=16384;");
  impl->exec(kSchema);
  impl->exec("BEGIN");
  {
    sqlite3_stmt* stmt = impl->prepare("INSERT INTO geometry (hash, wkt) VALUES (?, ?)");
    sqlite3_bind_int64(stmt, 1, impl->geometry_hash);
    sqlite3_bind_text(stmt, 2, impl->wkt.c_str(), -1, SQLITE_TRANSIENT);
    const int rc = sqlite3_step(stmt);
    sqlite3_finalize(stmt);
    if (rc != SQLITE_DONE) impl->fail("insert geometry");
  }
  impl->insert_row = impl->prepare(
      "INSERT INTO trajectory_data (frame, id, pos_x, pos_y, ori_x, ori_y) VALUES (?, ?, ?, ?, ?, ?)");
  std::string batch_sql = "INSERT INTO trajectory_data (frame, id, pos_x, pos_y, ori_x, ori_y) VALUES ";
  for (int k = 0; k < Impl::kBatch; ++k) batch_sql += k == 0 ? "(?, ?, ?, ?, ?, ?)" : ", (?, ?, ?, ?, ?, ?)";
  impl->insert_batch = impl->prepare(batch_sql.c_str());
  impl->pending.reserve(Impl::kBatch);
  impl->insert_frame = impl->prepare("INSERT INTO frame_data (frame, geometry_hash) VALUES (?, ?)");

  if (!csv_path.empty()) {
    impl->csv_file.emplace(csv_path);
    impl->csv.open(impl->csv_file->temp_path(), std::ios::binary | std::ios::trunc);
    if (!impl->csv) throw FileError(impl->csv_file->target(), "cannot create the file");
    impl->csv_buffer = "frame,time_s,id,x,y,vx,vy\n";
  }
  impl_ = std::move(impl);
}

TrajectoryWriter::~TrajectoryWriter() = default;  // unfinished: Impl closes, AtomicFiles remove temps

bool TrajectoryWriter::wants(long step) const { return step >= 0 && step % impl_->every_n == 0; }

void TrajectoryWriter::write(const AgentsView& agents) {
  Impl& s = *impl_;
  if (s.finished) throw std::logic_error("TrajectoryWriter::write after finish()");
  if (!wants(agents.frame)) return;  // not an output step (as JuPedSim: silently skipped)
  const long frame = agents.frame / s.every_n;  // output frames count 0, 1, 2, ... at rate fps

  sqlite3_bind_int64(s.insert_frame, 1, frame);
  sqlite3_bind_int64(s.insert_frame, 2, s.geometry_hash);
  s.step_and_reset(s.insert_frame, "insert frame_data");

  for (std::size_t k = 0; k < agents.size(); ++k) {
    const int id = agents.id[k];
    const Vec2 p = agents.position[k];
    const Vec2 v = agents.velocity[k];
    if (id >= static_cast<int>(s.orientation.size()))
      s.orientation.resize(static_cast<std::size_t>(id) + 1, Vec2{1.0, 0.0});
    // Orientation = walking direction; a standing pedestrian keeps the last one it had.
    const double speed = norm(v);
    if (speed > 1e-9) s.orientation[id] = (1.0 / speed) * v;
    const Vec2 ori = s.orientation[id];

    s.pending.push_back({frame, id, p.x, p.y, ori.x, ori.y});
    if (s.pending.size() == static_cast<std::size_t>(Impl::kBatch)) s.flush_rows(false);

    s.extent.min = {std::min(s.extent.min.x, p.x), std::min(s.extent.min.y, p.y)};
    s.extent.max = {std::max(s.extent.max.x, p.x), std::max(s.extent.max.y, p.y)};
    s.any_row = true;

    if (s.csv_file) {
      fmt::format_to(std::back_inserter(s.csv_buffer), "{},{:.3f},{},{:.4f},{:.4f},{:.4f},{:.4f}\n", frame,
                     agents.time_s, id, p.x, p.y, v.x, v.y);
    }
  }
  if (s.csv_file && s.csv_buffer.size() > (1u << 20)) s.flush_csv();
}

void TrajectoryWriter::finish() {
  Impl& s = *impl_;
  if (s.finished) return;
  // Extent as JuPedSim v2: the range of written positions (geometry bounds if nobody was written).
  Box extent = s.extent;
  if (!s.any_row) extent = wkt_bounds(s.wkt).value_or(Box{});
  s.flush_rows(true);
  s.put_metadata("version", "2");
  s.put_metadata("fps", fmt::format("{}", s.fps));
  s.put_metadata("xmin", fmt::format("{}", extent.min.x));
  s.put_metadata("xmax", fmt::format("{}", extent.max.x));
  s.put_metadata("ymin", fmt::format("{}", extent.min.y));
  s.put_metadata("ymax", fmt::format("{}", extent.max.y));
  s.exec("CREATE INDEX frame_id_idx ON trajectory_data (frame, id)");
  s.exec("COMMIT");
  s.finalize_statements();
  if (sqlite3_close(s.db) != SQLITE_OK) s.fail("close");
  s.db = nullptr;
  if (s.csv_file) {
    s.flush_csv();
    s.csv.close();
    if (!s.csv) throw FileError(s.csv_file->target(), "cannot write the file");
    s.csv_file->commit();
  }
  s.db_file.commit();
  s.finished = true;
}

}  // namespace pedroute
