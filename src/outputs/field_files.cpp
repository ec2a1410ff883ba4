#include "outputs/field_files.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/files.hpp"

namespace pedroute {
namespace {

constexpr const char* kFormat = "pedroute-field";
constexpr int kVersion = 1;

// Byte order is fixed by the format, not by the host: emit/parse bytes least significant first.
void append_le(std::string& out, double value) {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  for (int b = 0; b < 8; ++b) out.push_back(static_cast<char>((bits >> (8 * b)) & 0xffu));
}

double read_le(const char* bytes) {
  std::uint64_t bits = 0;
  for (int b = 0; b < 8; ++b) bits |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[b])) << (8 * b);
  return std::bit_cast<double>(bits);
}

}  // namespace

void write_field(const std::filesystem::path& dir, const DistanceField& field, const std::string& target_name,
                 const Grid& grid, bool csv) {
  const GridSpec& spec = field.spec();
  const auto values = field.values();
  if (values.size() != static_cast<std::size_t>(spec.size()))
    throw std::invalid_argument(fmt::format("write_field: {} values for a {}x{} grid", values.size(), spec.nx, spec.ny));
  if (csv && (grid.spec.nx != spec.nx || grid.spec.ny != spec.ny || grid.walkable.size() != values.size()))
    throw std::invalid_argument("write_field: grid does not match the field");

  std::string bin;
  bin.reserve(values.size() * 8);
  for (double v : values) append_le(bin, v);

  nlohmann::ordered_json header;
  header["format"] = kFormat;
  header["version"] = kVersion;
  header["target"] = target_name;
  header["nx"] = spec.nx;
  header["ny"] = spec.ny;
  header["x0"] = spec.x0;
  header["y0"] = spec.y0;
  header["cell_size"] = spec.h;
  header["values_file"] = "field.bin";
  header["dtype"] = "float64";
  header["byte_order"] = "little";
  header["layout"] = "row-major: value of cell (i, j) at index j*nx + i, i along x; cell centre (x0+(i+0.5)h, y0+(j+0.5)h)";
  header["inf_encoding"] = "IEEE 754 +infinity (non-walkable or unreachable)";
  header["units"] = "metres of effective walking distance (travel time at 1 m/s free speed)";

  create_output_directory(dir);
  write_file_atomically(dir / "field.bin", bin);
  if (csv) {
    std::string out = "x,y,value\n";
    auto it = std::back_inserter(out);
    for (int idx = 0; idx < spec.size(); ++idx) {
      if (grid.walkable[idx] == 0) continue;
      const Vec2 c = spec.centre(idx);
      const double v = values[idx];
      if (std::isfinite(v)) fmt::format_to(it, "{},{},{}\n", c.x, c.y, v);
      else fmt::format_to(it, "{},{},inf\n", c.x, c.y);
    }
    write_file_atomically(dir / "field.csv", out);
  }
  write_file_atomically(dir / "field.json", header.dump(2) + "\n");  // last: marks a complete field
}

StoredField read_field(const std::filesystem::path& dir) {
  const auto json_path = dir / "field.json";
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(read_file(json_path));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(json_path.string() + ": " + e.what());
  }
  GridSpec spec;
  std::string target, values_file;
  try {
    if (header.at("format") != kFormat || header.at("version") != kVersion || header.at("dtype") != "float64" ||
        header.at("byte_order") != "little")
      throw std::runtime_error("unsupported format, version, dtype or byte order");
    spec.nx = header.at("nx").get<int>();
    spec.ny = header.at("ny").get<int>();
    spec.x0 = header.at("x0").get<double>();
    spec.y0 = header.at("y0").get<double>();
    spec.h = header.at("cell_size").get<double>();
    target = header.at("target").get<std::string>();
    values_file = header.value("values_file", std::string("field.bin"));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(json_path.string() + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(json_path.string() + ": " + e.what());
  }
  if (spec.nx < 0 || spec.ny < 0) throw std::runtime_error(json_path.string() + ": negative grid size");

  const auto bin_path = dir / values_file;
  const std::string bin = read_file(bin_path);
  const std::size_t n = static_cast<std::size_t>(spec.nx) * static_cast<std::size_t>(spec.ny);
  if (bin.size() != n * 8)
    throw std::runtime_error(fmt::format("{}: {} bytes, expected {} for {}x{} float64", bin_path.string(), bin.size(),
                                         n * 8, spec.nx, spec.ny));
  std::vector<double> values(n);
  for (std::size_t k = 0; k < n; ++k) values[k] = read_le(bin.data() + 8 * k);
  return {target, DistanceField(spec, std::move(values))};
}

}  // namespace pedroute
