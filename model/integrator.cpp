#include "model/integrator.hpp"

#include "model/contact_substep.hpp"
#include "model/implicit_euler.hpp"
#include "model/rk4.hpp"
#include "model/symplectic_euler.hpp"
#include "model/velocity_verlet.hpp"

#include <Eigen/Eigenvalues>

#include <stdexcept>

namespace tramp {

double Integrator::dt_limit(const Scene& scene, double duration) const { return stable_dt(mode_bounds(scene, duration)); }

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
