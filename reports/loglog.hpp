// The shared body of the log-log study charts: lines with round markers on a log-log frame.
#pragma once

#include "reports/plot.hpp"
#include "reports/series_groups.hpp"

#include <string>
#include <vector>

namespace tramp::reports {

struct StyledLine {
    DataLine data;
    Stroke stroke;
    bool markers = true;
};

// Draws a complete chart; points that a log axis cannot show (≤ 0, non-finite) are left out
// and counted in a note under the title.
std::string loglog_chart(const std::string& title, const std::string& x_label, const std::string& y_label,
                         const std::vector<StyledLine>& lines);

}  // namespace tramp::reports
