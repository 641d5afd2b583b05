#include "model/integrators/shape_stable_dt.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <string>
#include <utility>

namespace tramp {

namespace {

constexpr double kGrid = 1.01;  // ratio of successive grid points of q = Γ/Ω

}  // namespace

double shape_stable_dt(const Integrator& method, const ModeBounds& bounds) {
    const double omega = std::sqrt(bounds.omega2()), damping = bounds.damping;
    // No spring (Ω = 0) or no finite bound: nothing to scale by; the method answers directly.
    if (!(omega > 0) || !std::isfinite(omega) || !std::isfinite(damping)) return method.stable_dt(bounds);
    // The grid point at or above q (q = 0, no dashpot, is its own point: index below every other).
    const double q = damping / omega;
    const long index = q > 0 ? std::lround(std::ceil(std::log(q) / std::log(kGrid))) : std::numeric_limits<long>::min();
    static std::mutex guard;
    static std::map<std::pair<std::string, long>, double> memo;  // g at the grid point, per method
    const std::lock_guard<std::mutex> lock(guard);
    auto [at, fresh] = memo.try_emplace({method.name(), index}, 0.0);
    if (fresh) {
        ModeBounds unit;
        unit.omega2_links = 1;
        unit.damping = q > 0 ? std::pow(kGrid, static_cast<double>(index)) : 0;
        at->second = method.stable_dt(unit);
    }
    return at->second / omega;
}

}  // namespace tramp
