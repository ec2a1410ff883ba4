// A distance field on disk: field.bin (raw little-endian IEEE-754 float64, row-major, index
// j*nx + i, +∞ for non-walkable / unreachable cells), field.json (the header: grid placement,
// target, encoding) and optionally field.csv (x, y, value at every walkable cell centre).
#pragma once

#include <filesystem>
#include <string>

#include "field/distance_field.hpp"

namespace pedroute {

// grid: the walkable mask for the CSV (must have the field's nx × ny). Files are written atomically.
void write_field(const std::filesystem::path& dir, const DistanceField& field, const std::string& target_name,
                 const Grid& grid, bool csv = false);

struct StoredField {
  std::string target;
  DistanceField field;
};

// Reads field.json + field.bin from dir; throws std::runtime_error naming the file on any mismatch.
StoredField read_field(const std::filesystem::path& dir);

}  // namespace pedroute
