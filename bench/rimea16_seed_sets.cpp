// rimea-16's verdict over disjoint sets of seeds (docs/verification.md, rimea-16, "Why 10 seeds"): the rings
// of verify's rimea-16 (verify/single_file_reading.hpp) with the default model, seeds first .. first +
// sets·per − 1 cut into `sets` sets of `per` seeds, each set's samples judged as the test judges them. One
// line per set: the failing bins (model median against the experiments' 10-90 %), and how many bins were judged.
//
//   rimea16_seed_sets [per=10] [sets=4] [first=1]
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "model/model_settings.hpp"
#include "model/parameters.hpp"
#include "model/pedestrian_type.hpp"
#include "verify/single_file_reading.hpp"

int main(int argc, char** argv) {
  using namespace pedroute;
  std::map<std::string, int> arg{{"per", 10}, {"sets", 4}, {"first", 1}};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    if (eq == std::string::npos || !arg.contains(a.substr(0, eq))) {
      std::fprintf(stderr, "rimea16_seed_sets: unknown argument '%s'\n", argv[i]);
      return 2;
    }
    arg[a.substr(0, eq)] = std::atoi(a.c_str() + eq + 1);
  }
  const PeriodicCorridor ring = verify::single_file_ring(PedestrianType{}, ModelSettings{}.time_step_s);
  const SocialForceParams params;
  int failed_sets = 0;
  for (int set = 0; set < arg["sets"]; ++set) {
    const int from = arg["first"] + set * arg["per"], to = from + arg["per"] - 1;
    std::vector<LineSample> samples;
    for (int n : verify::single_file_walkers())
      for (int seed = from; seed <= to; ++seed) {
        const FdPoint p = periodic_fd(n / (ring.length_m * ring.width_m), static_cast<std::uint64_t>(seed), params, ring);
        samples.insert(samples.end(), p.line_samples.begin(), p.line_samples.end());
      }
    int judged = 0, failed = 0;
    std::string fails;
    for (const verify::SingleFileBinReading& r : verify::read_single_file(samples)) {
      if (!r.judged) continue;
      ++judged;
      if (r.pass) continue;
      ++failed;
      char b[160];
      std::snprintf(b, sizeof b, " %.1f-%.1f P/m: %.3f not in %.3f-%.3f m/s;", r.bin->rho_min, r.bin->rho_max, r.m50, r.bin->v10,
                    r.bin->v90);
      fails += b;
    }
    failed_sets += failed > 0 ? 1 : 0;
    std::printf("seeds %d-%d: %d of %d judged bins fail%s\n", from, to, failed, judged, fails.c_str());
  }
  std::printf("%d of %d sets fail\n", failed_sets, arg["sets"]);
  return 0;
}
