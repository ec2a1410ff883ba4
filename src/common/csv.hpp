// CSV cells shared by every writer: RFC 4180 quoting only where needed, numbers as the shortest
// text that reads back to the same double, and an empty cell for a missing (non-finite) number.
#pragma once

#include <string>

namespace pedroute {

std::string csv_field(const std::string& text);
std::string csv_number(double value);

}  // namespace pedroute
