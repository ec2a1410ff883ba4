// The one length below which two geometric things count as the same: points closer than this are
// one point, a vertex closer than this to the line through its neighbours is not a corner, a polygon
// thinner than this is a sliver, and an area may leave the walkable region by at most this much.
// Drawings exported from CAD (rotated, moved, converted) only meet up to floating-point rounding;
// 1 mm is far above rounding for any coordinate pedroute accepts (|x|, |y| ≤ 10⁷ m: spacing of
// doubles ≤ 2·10⁻⁹ m) and far below anything a pedestrian notices. docs/scenario-format.md, "Limits".
#pragma once

namespace pedroute {

inline constexpr double kGeometryTolerance_m = 1e-3;
// Largest |x| or |y| of any point in a scenario [m]: 10 000 km covers every projected coordinate
// system on Earth (UTM northings reach 10⁷ m).
inline constexpr double kMaxCoordinate_m = 1e7;

}  // namespace pedroute
