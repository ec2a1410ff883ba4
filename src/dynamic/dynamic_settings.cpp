#include "dynamic/dynamic_settings.hpp"

namespace pedroute {

const char* occupancy_name(Occupancy o) {
  switch (o) {
    case Occupancy::Density: return "density";
    case Occupancy::BodyCentre: return "body-centre";
    case Occupancy::BodyOverlap: return "body-overlap";
  }
  return "density";
}

const char* dynamic_direction_name(DynamicDirection d) {
  switch (d) {
    case DynamicDirection::DelayAhead: return "delay-ahead";
    case DynamicDirection::TravelTime: return "travel-time";
  }
  return "delay-ahead";
}

const char* queue_estimate_name(QueueEstimate q) {
  switch (q) {
    case QueueEstimate::Reference: return "reference";
    case QueueEstimate::Capacity: return "capacity";
  }
  return "reference";
}

}  // namespace pedroute
