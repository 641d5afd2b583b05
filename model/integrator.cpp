#include "model/integrator.hpp"

#include "model/symplectic_euler.hpp"

#include <stdexcept>

namespace tramp {

std::vector<std::string> integrator_names() { return {"symplectic_euler"}; }

std::unique_ptr<Integrator> make_integrator(const std::string& name) {
    if (name == "symplectic_euler") return std::make_unique<SymplecticEuler>();
    std::string known;
    for (const auto& n : integrator_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown integrator '" + name + "' (known: " + known + ")");
}

}  // namespace tramp
