// Text for HTML pages the tools write (the study report, the viewer's page).
#pragma once

#include <string>
#include <string_view>

namespace pedroute {

// &, <, > and " as entities: safe in element text and in double-quoted attributes.
std::string escape_html(std::string_view text);

}  // namespace pedroute
