#include "model/stability.hpp"

#include "model/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tramp {

StabilityEstimate estimate_stability(const Scene& scene) {
    StabilityEstimate estimate;
    const double contact_stiffness = scene.ball ? scene.ball->contact_stiffness : 0.0;
    for (std::size_t i = 0; i < scene.trampolines.size(); ++i) {
        const auto& t = scene.trampolines[i];
        const double link_norm = t.stiffness * std::max(1.0, std::abs(1.0 - t.rest_length / t.spacing));
        const double omega = std::sqrt((8.0 * link_norm + 2.0 * contact_stiffness) / t.node_mass);
        if (omega > estimate.omega_max) {
            std::ostringstream why;
            why << "links of " << t.stiffness << " N/m";
            if (contact_stiffness > 0) why << " and contact_stiffness " << contact_stiffness << " N/m";
            why << " on a " << t.node_mass << " kg node of trampoline " << i;
            estimate = {omega, why.str()};
        }
    }
    if (scene.ball && contact_stiffness > 0) {
        const double omega = std::sqrt(2.0 * contact_stiffness / scene.ball->mass);
        if (omega > estimate.omega_max) {
            std::ostringstream why;
            why << "contact_stiffness " << contact_stiffness << " N/m on the " << scene.ball->mass << " kg ball";
            estimate = {omega, why.str()};
        }
    }
    return estimate;
}

double suggested_dt(double dt_limit) {
    const double target = 0.9 * dt_limit;
    const double decade = std::pow(10.0, std::floor(std::log10(target)));
    for (double mantissa : {5.0, 2.0, 1.0})
        if (mantissa * decade <= target) return mantissa * decade;
    return decade;
}

void require_stable_dt(const Scene& scene, double dt, const Integrator& integrator) {
    if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("dt must be > 0 (got " + std::to_string(dt) + ")");
    const double limit = integrator.dt_limit(scene);
    if (dt <= limit) return;
    const StabilityEstimate estimate = estimate_stability(scene);
    std::ostringstream message;
    message << "dt = " << dt << " s exceeds the stability estimate " << limit << " s of " << integrator.name()
            << " (omega_max = " << estimate.omega_max << " rad/s from " << estimate.stiffest << ")";
    // A stiffness near the double range overflows ω_max, and then no dt > 0 would do.
    if (limit > 0) message << "; use dt <= " << suggested_dt(limit);
    else message << "; no dt > 0 is stable: lower that stiffness or raise the node mass";
    throw std::invalid_argument(message.str());
}

}  // namespace tramp
