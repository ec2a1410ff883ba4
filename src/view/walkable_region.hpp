// The walkable region as the trajectory file stores it (WKT MULTIPOLYGON: walkable polygons minus
// obstacles, docs/outputs.md) back into polygons with holes, for drawing.
#pragma once

#include <string>
#include <vector>

#include "geometry/geometry.hpp"

namespace pedroute {

// Throws std::invalid_argument with a reason if the text is not a (MULTI)POLYGON.
std::vector<Polygon> polygons_from_wkt(const std::string& wkt);

// What a player draws: the walkable region from its WKT and, when the scenario is known, its areas
// and counting lines (the trajectory file stores the region only).
Geometry playback_geometry(const std::string& walkable_wkt, const Geometry* scenario_geometry);

}  // namespace pedroute
