#include "model/integrator.hpp"

#include "model/contact_events.hpp"
#include "model/contact_substep.hpp"
#include "model/implicit_euler.hpp"
#include "model/rk4.hpp"
#include "model/symplectic_euler.hpp"
#include "model/velocity_verlet.hpp"

#include <Eigen/Eigenvalues>

#include <stdexcept>

namespace tramp {

double Integrator::dt_limit(const Scene& scene, double duration) const {
    return stable_dt(mode_bounds(scene, duration));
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

// The one list of integrators: its order is the order every listing (errors, sweeps) uses.
struct IntegratorEntry {
    const char* name;
    std::unique_ptr<Integrator> (*make)();
};

template <class Scheme>
std::unique_ptr<Integrator> make_scheme() {
    return std::make_unique<Scheme>();
}

constexpr IntegratorEntry kIntegrators[] = {
    {"symplectic_euler", make_scheme<SymplecticEuler>},
    {"velocity_verlet", make_scheme<VelocityVerlet>},
    {"rk4", make_scheme<Rk4>},
    {"implicit_euler", make_scheme<ImplicitEuler>},
    {"contact_substep", make_scheme<ContactSubstep>},
    {"contact_events", make_scheme<ContactEvents>},
};

}  // namespace

std::vector<std::string> integrator_names() {
    std::vector<std::string> names;
    for (const IntegratorEntry& e : kIntegrators) names.emplace_back(e.name);
    return names;
}

std::unique_ptr<Integrator> make_integrator(const std::string& name) {
    for (const IntegratorEntry& e : kIntegrators)
        if (name == e.name) return e.make();
    std::string known;
    for (const auto& n : integrator_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown integrator '" + name + "' (known: " + known + ")");
}

}  // namespace tramp
