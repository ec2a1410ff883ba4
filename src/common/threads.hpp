// The thread count of a command: the one asked for, or with 0 every core (at least one).
#pragma once

#include <algorithm>
#include <thread>

namespace pedroute {

inline int thread_count(int requested) {
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace pedroute
