#include "reports/number_format.hpp"

#include <cmath>
#include <cstdio>

namespace tramp::reports {

std::string display_number(double value, int significant) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", significant, value);
    return text;
}

std::string display_number(const std::optional<double>& value, int significant) {
    return value ? display_number(*value, significant) : "—";
}

}  // namespace tramp::reports
