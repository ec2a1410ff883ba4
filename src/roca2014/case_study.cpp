#include "roca2014/case_study.hpp"

#include <fmt/format.h>

namespace pedroute {
namespace {

Polygon rectangle(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}; }

// A wall across the hall at x with doors (centre y, width); its solid parts become obstacles.
void add_wall(Scenario& s, double x, const std::vector<double>& door_centres, double width) {
  const double half_thickness = 0.15, height = 16.0;
  double y = 0.0;
  for (double c : door_centres) {
    s.geometry.obstacles.push_back(rectangle(x - half_thickness, y, x + half_thickness, c - 0.5 * width));
    y = c + 0.5 * width;
    const std::string name = door_centres.size() == 1 ? fmt::format("door-x{:g}", x) : fmt::format("door-x{:g}-y{:g}", x, c);
    s.geometry.lines.push_back({name, {{x, c - 0.5 * width}, {x, c + 0.5 * width}}});
  }
  s.geometry.obstacles.push_back(rectangle(x - half_thickness, y, x + half_thickness, height));
}

}  // namespace

Scenario case_study_scenario(const CaseStudyDimensions& d) {
  Scenario s;
  s.name = "case-study";
  s.description = fmt::format(
      "RECONSTRUCTION of the case study of Roca, Torres, Kretz, Lehmann & Hofsaess (2014) §3 (= case study 1 of "
      "Hoogendoorn et al. 2014): the papers give no dimensions, so walls, doors and areas follow the clues of the seed "
      "(321 pedestrians at 2.5 P/m2, two single doors, then two walls with two doors each, four routes). Door widths "
      "w_s = {:g} m, w_d = {:g} m, calibrated against the 'before assignment' column only (docs/case-study.md).",
      d.door_single_m, d.door_double_m);
  s.geometry.walkable.push_back(rectangle(0, 0, 56, 16));
  add_wall(s, 12.0, {8.0}, d.door_single_m);
  add_wall(s, 20.0, {8.0}, d.door_single_m);
  add_wall(s, 30.0, {5.0, 14.0}, d.door_double_m);
  add_wall(s, 40.0, {4.0, 12.0}, d.door_double_m);
  s.geometry.areas.push_back({"origin", AreaKind::Origin, rectangle(0, 0, 8.025, 16)});
  s.geometry.areas.push_back({"measurement", AreaKind::Measurement, rectangle(9, 0, 10, 16)});
  s.geometry.areas.push_back({"destination", AreaKind::Destination, rectangle(54, 0, 56, 16)});
  DemandGroup group;
  group.name = "evacuees";
  group.origin = "origin";
  group.destinations = {"destination"};
  group.count = 321;
  s.demand.push_back(group);
  s.model.types = builtin_pedestrian_types(s.model.params);
  s.model.time_step_s = 0.05;
  s.model.max_time_s = 900.0;
  s.output.density_times_s = {50.0, 125.0};
  return s;
}

}  // namespace pedroute
