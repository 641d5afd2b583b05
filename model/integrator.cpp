#include "model/integrator.hpp"

#include "model/contact_substep.hpp"
#include "model/implicit_euler.hpp"
#include "model/rk4.hpp"
#include "model/stability.hpp"
#include "model/symplectic_euler.hpp"
#include "model/velocity_verlet.hpp"

#include <stdexcept>

namespace tramp {

double Integrator::dt_limit(const Scene& scene) const { return estimate_stability(scene).dt_limit(stability_limit()); }

namespace {

// The one list of integrators: its order is the order every listing (errors, sweeps) uses.
struct IntegratorEntry {
    const char* name;
    std::unique_ptr<Integrator> (*make)();
};

template <class Scheme>
std::unique_ptr<Integrator> make_scheme() { return std::make_unique<Scheme>(); }

constexpr IntegratorEntry kIntegrators[] = {
    {"symplectic_euler", make_scheme<SymplecticEuler>}, {"velocity_verlet", make_scheme<VelocityVerlet>},
    {"rk4", make_scheme<Rk4>}, {"implicit_euler", make_scheme<ImplicitEuler>},
    {"contact_substep", make_scheme<ContactSubstep>},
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
