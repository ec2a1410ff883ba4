#include "view/packed_positions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace pedroute {

PackedPositions pack_positions(const Playback& playback) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kMargin = 0.5;  // m: room for pedestrians pushed onto a wall's edge
  Box box{{kInf, kInf}, {-kInf, -kInf}};
  auto grow = [&](Vec2 p) {
    box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y)};
    box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y)};
  };
  for (const Polygon& poly : playback.geometry.walkable)
    for (Vec2 p : poly.outer) grow(p);
  for (const TrackedPedestrian& t : playback.pedestrians)
    for (Vec2 p : t.positions) grow(p);
  if (!(box.min.x <= box.max.x)) box = {{0.0, 0.0}, {1.0, 1.0}};
  box.min = box.min - Vec2{kMargin, kMargin};
  box.max = box.max + Vec2{kMargin, kMargin};

  PackedPositions out;
  out.box = box;
  out.q = std::max(box.max.x - box.min.x, box.max.y - box.min.y) / 65535.0;
  std::size_t n = 0;
  for (const TrackedPedestrian& t : playback.pedestrians) n += t.positions.size();
  out.bytes.reserve(4 * n);
  auto put = [&](double value, double origin) {
    const auto v = static_cast<std::uint16_t>(std::clamp(std::lround((value - origin) / out.q), 0L, 65535L));
    out.bytes += static_cast<char>(v & 0xff);
    out.bytes += static_cast<char>(v >> 8);
  };
  for (const TrackedPedestrian& t : playback.pedestrians)
    for (Vec2 p : t.positions) {
      put(p.x, box.min.x);
      put(p.y, box.min.y);
    }
  return out;
}

}  // namespace pedroute
