#include "truth/convergence.hpp"

#include <cmath>

namespace tramp {

Extrapolation richardson(double coarse, double medium, double fine) {
    Extrapolation e;
    const double d_coarse = coarse - medium, d_fine = medium - fine;
    const double ratio = d_fine != 0 ? d_coarse / d_fine : 0;
    // Monotone convergence needs both changes of one sign and shrinking (ratio > 1); an order
    // above 8 says the changes are round-off, not truncation.
    if (d_fine == 0 || ratio <= 1) {
        e.value = fine;
        e.error_estimate = std::abs(d_fine);
        return e;
    }
    const double p = std::log2(ratio);
    const double factor = std::pow(2.0, std::min(p, 8.0)) - 1;
    e.observed_order = p;
    e.value = fine + (fine - medium) / factor;
    e.error_estimate = 1.25 * std::abs(fine - medium) / factor;
    return e;
}

}  // namespace tramp
