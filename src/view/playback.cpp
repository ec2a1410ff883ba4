#include "view/playback.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace pedroute {

int present_in_frame(const Playback& playback, long frame) {
  int n = 0;
  for (const TrackedPedestrian& p : playback.pedestrians)
    if (frame >= p.first_frame && frame < p.first_frame + static_cast<long>(p.positions.size())) ++n;
  return n;
}

long decimation_step(double source_fps, double requested_fps) {
  // Keep every n-th frame, n the smallest whole number that brings the rate down to the request.
  return std::max(1L, static_cast<long>(std::ceil(source_fps / requested_fps - 1e-9)));
}

void label_pedestrians(Playback& playback, const std::vector<PedestrianLabel>& labels) {
  if (labels.size() != playback.pedestrians.size()) throw std::logic_error("label_pedestrians: one label per pedestrian");
  std::map<int, std::string> groups;
  std::map<std::pair<int, int>, std::string> routes;
  for (const PedestrianLabel& l : labels) {
    groups.emplace(l.group, l.group_name);
    routes.emplace(std::pair{l.group, l.route_index}, l.route_name);
  }
  std::map<int, int> group_index;
  playback.group_names.clear();
  for (const auto& [g, name] : groups) {
    group_index[g] = static_cast<int>(playback.group_names.size());
    playback.group_names.push_back(name);
  }
  std::map<std::pair<int, int>, int> route_index;
  playback.route_names.clear();
  for (const auto& [key, name] : routes) {
    route_index[key] = static_cast<int>(playback.route_names.size());
    playback.route_names.push_back(groups.size() > 1 ? groups[key.first] + ": " + name : name);
  }
  for (std::size_t k = 0; k < labels.size(); ++k) {
    playback.pedestrians[k].group = group_index[labels[k].group];
    playback.pedestrians[k].route = route_index[{labels[k].group, labels[k].route_index}];
  }
}

}  // namespace pedroute
