// The player page: one self-contained HTML file (no network access) that plays one or more runs
// side by side on one clock. The page's HTML, CSS and JavaScript (src/view/web/) are compiled into
// the binary; the data goes in as a JSON block and one base64 block of packed positions per run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "view/playback.hpp"

namespace pedroute {

std::string player_page(const std::vector<Playback>& runs, const std::string& title);

// Writes player_page atomically; returns the file size in bytes.
std::uintmax_t write_player_page(const std::filesystem::path& file, const std::vector<Playback>& runs,
                                 const std::string& title);

}  // namespace pedroute
