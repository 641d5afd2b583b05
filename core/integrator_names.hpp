// The integrators a case may name (docs/integrators.md), by the names the case tables, the command
// line and the output tables use. The one list: its order is the order every listing (errors,
// sweeps) uses; model/integrators/integrator.cpp makes each of them (a static_assert there holds its table to
// these names in this order).
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace tramp {

inline constexpr std::array<std::string_view, 7> kIntegratorNames = {
    "symplectic_euler", "velocity_verlet", "rk4", "implicit_euler", "contact_substep", "contact_events", "adaptive",
};

inline bool is_integrator_name(std::string_view name) {
    return std::find(kIntegratorNames.begin(), kIntegratorNames.end(), name) != kIntegratorNames.end();
}

inline std::vector<std::string> integrator_names() { return {kIntegratorNames.begin(), kIntegratorNames.end()}; }

}  // namespace tramp
