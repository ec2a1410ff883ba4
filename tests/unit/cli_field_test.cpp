// `pedroute field`: the written field is the geodesic distance (checked against the analytic value in
// a straight corridor) and every promised file exists; a bad target is exit status 2.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "../support/cli.hpp"

#include "outputs/field_files.hpp"

namespace pedroute {
namespace {

using test_support::run_cli;

TEST(CliField, WritesFieldPictureAndCsv) {
  const auto out = std::filesystem::temp_directory_path() / "pedroute_cli_field";
  std::filesystem::remove_all(out);
  const std::string scenario = std::string(PEDROUTE_SOURCE_DIR) + "/scenarios/corridor.json";
  ASSERT_EQ(run_cli("field " + scenario + " --target end --no-wall-penalty --csv --out " + out.string()), 0);
  for (const char* f : {"field.bin", "field.json", "field.csv", "field.png"}) EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  const StoredField stored = read_field(out);
  EXPECT_EQ(stored.target, "end");
  // Destination [39, 40] × [0, 2]: distance at x is 39 − x up to the half-cell source offset.
  for (double x : {2.0, 10.0, 30.0}) EXPECT_NEAR(stored.field.value({x, 1.0}), 39.0 - x, 0.1) << x;
  std::filesystem::remove_all(out);
}

TEST(CliField, UnknownTargetIsExitStatus2) {
  const std::string scenario = std::string(PEDROUTE_SOURCE_DIR) + "/scenarios/corridor.json";
  EXPECT_EQ(run_cli("field " + scenario + " --target nowhere --out /tmp/pedroute_cli_field_bad"), 2);
  EXPECT_FALSE(std::filesystem::exists("/tmp/pedroute_cli_field_bad/field.bin"));
}

}  // namespace
}  // namespace pedroute
