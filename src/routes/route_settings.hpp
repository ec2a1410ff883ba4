// routes: what a scenario says about the route generator (scenario "routes" object).
#pragma once

namespace pedroute {

struct RouteGeneratorSettings {
  double band_width_m = 2.0;   // Δ of the seed §2
  double slice_m = 0.25;       // δ, thin slices used to detect splits (spec §5)
};

}  // namespace pedroute
