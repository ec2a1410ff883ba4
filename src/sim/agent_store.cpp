#include "sim/agent_store.hpp"

namespace pedroute {

void AgentStore::add(const Agent& a) {
  id.push_back(a.id), type.push_back(a.type), destination.push_back(a.destination), target.push_back(a.target);
  leg.push_back(a.leg), position.push_back(a.position), velocity.push_back(a.velocity), desired.push_back(a.desired);
  v0.push_back(a.v0), radius.push_back(a.radius);
}

void AgentStore::truncate(std::size_t n) {
  for_each_array([n](auto& v) { v.resize(n); });
}

void AgentStore::remove(const std::vector<std::uint8_t>& removed) {
  for_each_array([&removed](auto& v) {
    std::size_t w = 0;
    for (std::size_t a = 0; a < v.size(); ++a)
      if (!removed[a]) v[w++] = v[a];
    v.resize(w);
  });
}

void AgentStore::permute(const std::vector<int>& order) {
  for_each_array([&order](auto& v) {
    const auto copy = v;
    for (std::size_t k = 0; k < order.size(); ++k) v[k] = copy[static_cast<std::size_t>(order[k])];
  });
}

}  // namespace pedroute
