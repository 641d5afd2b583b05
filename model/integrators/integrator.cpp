#include "model/integrators/integrator.hpp"

#include "model/integrators/adaptive.hpp"
#include "model/integrators/contact_events.hpp"
#include "model/integrators/contact_substep.hpp"
#include "model/integrators/implicit_euler.hpp"
#include "model/integrators/rk4.hpp"
#include "model/integrators/symplectic_euler.hpp"
#include "model/integrators/velocity_verlet.hpp"

#include <Eigen/Eigenvalues>

#include <iterator>
#include <stdexcept>
#include <string_view>
#include <type_traits>

namespace tramp {

double Integrator::dt_limit(const Scene& scene, double duration) const {
    return stable_dt(mode_bounds(scene, duration));
}

void require_stable_step(const Scene& scene, const RunSettings& run, const Integrator& integrator) {
    if (integrator.error_controlled() && integrator.dt_limit(scene, run.duration) > 0) return;
    require_stable_dt(scene, run.dt, run.duration, integrator);
}

double first_unstable_dt(const Integrator& integrator, const DampedMode& mode, double dt_max) {
    // Round-off puts |λ| = 1 (an undamped mode, the ω → 0 end) at 1 ± 1e-15.
    auto unstable = [&](double dt) {
        return integrator.amplification(mode, dt).eigenvalues().cwiseAbs().maxCoeff() > 1 + 1e-12;
    };
    double stable = 0, dt = dt_max * 1e-9;
    while (dt < dt_max && !unstable(dt)) stable = dt, dt *= 1.1;
    if (dt >= dt_max) return dt_max;
    while (dt - stable > 1e-9 * dt) {
        const double middle = 0.5 * (stable + dt);
        (unstable(middle) ? dt : stable) = middle;
    }
    return dt;
}

namespace {

// How each of core's integrator names is made, in core's order (checked below).
struct IntegratorEntry {
    std::string_view name;
    std::unique_ptr<Integrator> (*make)(double tolerance);
};

// A fixed-step scheme has no tolerance.
template <class Scheme>
std::unique_ptr<Integrator> make_scheme(double tolerance) {
    if constexpr (std::is_constructible_v<Scheme, double>)
        return std::make_unique<Scheme>(tolerance);
    else
        return std::make_unique<Scheme>();
}

constexpr IntegratorEntry kIntegrators[] = {
    {"symplectic_euler", make_scheme<SymplecticEuler>},
    {"velocity_verlet", make_scheme<VelocityVerlet>},
    {"rk4", make_scheme<Rk4>},
    {"implicit_euler", make_scheme<ImplicitEuler>},
    {"contact_substep", make_scheme<ContactSubstep>},
    {"contact_events", make_scheme<ContactEvents>},
    {"adaptive", make_scheme<Adaptive>},
};

constexpr bool same_names_as_core() {
    if (std::size(kIntegrators) != kIntegratorNames.size()) return false;
    for (std::size_t i = 0; i < kIntegratorNames.size(); ++i)
        if (kIntegrators[i].name != kIntegratorNames[i]) return false;
    return true;
}
static_assert(same_names_as_core(), "model/integrators/integrator.cpp makes exactly core/integrator_names.hpp's list");

}  // namespace

std::unique_ptr<Integrator> make_integrator(const std::string& name, double tolerance) {
    for (const IntegratorEntry& e : kIntegrators)
        if (name == e.name) return e.make(tolerance);
    std::string known;
    for (const auto& n : integrator_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown integrator '" + name + "' (known: " + known + ")");
}

}  // namespace tramp
