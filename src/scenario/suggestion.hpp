// scenario: the hints error messages give — a close name for a likely typo and the list of names
// that would have been valid.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pedroute {

// " (did you mean 'x'?)" if some candidate is close enough to be a plausible typo; "" otherwise.
// Case slips count less than other edits, so "m30-50" suggests "M30-50", not "F30-50".
std::string suggestion(std::string_view word, const std::vector<std::string>& candidates);
// "'a', 'b', 'c'"
std::string quoted_list(const std::vector<std::string>& items);

}  // namespace pedroute
