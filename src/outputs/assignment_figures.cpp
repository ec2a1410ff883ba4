// Kept apart from assignment_output.cpp so that the writers link without the render module.
#include "outputs/assignment_files.hpp"
#include "render/figures.hpp"

namespace pedroute {

void render_assignment_figures(const std::filesystem::path& figure7_path, const std::filesystem::path& figure8_path,
                               const AssignmentResult& equal, const AssignmentResult& shortest,
                               const std::vector<std::string>& route_names) {
  render_assignment_figures(figure7_path, figure8_path, {{&equal, "eq"}, {&shortest, "s"}}, route_names);
}

void render_assignment_figures(const std::filesystem::path& figure7_path, const std::filesystem::path& figure8_path,
                               const std::vector<AssignmentCurve>& starts, const std::vector<std::string>& route_names) {
  render_plots(figure7_path, figure7_panels(starts, route_names), figure7_options());
  render_plot(figure8_path, figure8_series(starts, route_names), figure8_options());
}

}  // namespace pedroute
