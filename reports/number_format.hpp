// Numbers as a reader sees them: six significant digits (a CSV keeps every digit; a page that
// shows 0.11999999999999988 helps nobody), and a dash for a value that is not there.
#pragma once

#include <optional>
#include <string>

namespace tramp::reports {

std::string display_number(double value, int significant = 6);
std::string display_number(const std::optional<double>& value, int significant = 6);

}  // namespace tramp::reports
