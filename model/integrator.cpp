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

std::vector<std::string> integrator_names() { return {"symplectic_euler", "velocity_verlet", "rk4", "implicit_euler", "contact_substep"}; }

std::unique_ptr<Integrator> make_integrator(const std::string& name) {
    if (name == "symplectic_euler") return std::make_unique<SymplecticEuler>();
    if (name == "velocity_verlet") return std::make_unique<VelocityVerlet>();
    if (name == "rk4") return std::make_unique<Rk4>();
    if (name == "contact_substep") return std::make_unique<ContactSubstep>();
    if (name == "implicit_euler") return std::make_unique<ImplicitEuler>();
    std::string known;
    for (const auto& n : integrator_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown integrator '" + name + "' (known: " + known + ")");
}

}  // namespace tramp
