// Base64 (RFC 4648, with padding) for binary data embedded in self-contained HTML files.
#pragma once

#include <string>
#include <string_view>

namespace pedroute {

std::string base64_encode(std::string_view bytes);

}  // namespace pedroute
