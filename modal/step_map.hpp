// One step of each fixed-step scheme of docs/integrators.md on one undamped mode
// q'' = −ω²·q + a (a a constant acceleration), written from the scheme's definition, never taken
// from model/: the step is the affine map (q, q̇) → A·(q, q̇) + b. On a linear net with rest length
// 0 and no dashpots every mode of the free nodes obeys this equation, so a scheme's discrete
// trajectory is each mode's powers of A, exact to round-off (docs/engines.md derives each A).
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>

namespace tramp {

// The distinct one-step maps on a net without contact.
enum class ModalScheme { symplectic_euler, velocity_verlet, rk4, implicit_euler, dormand_prince5 };

// The scheme a case's `integrator` runs on a net without contact, and why when it is not the
// integrator's own name: `contact_substep` without a ball within reach is velocity Verlet's step,
// `contact_events` is Dormand–Prince's fifth-order step at the case's dt.
struct SchemeChoice {
    ModalScheme scheme;
    std::string_view note;  // empty when the integrator is the scheme itself
};

// The scheme for `integrator` (core/integrator_names.hpp), or nothing for a name it has no map for.
std::optional<SchemeChoice> modal_scheme(std::string_view integrator);

std::string_view scheme_name(ModalScheme scheme);

struct AffineStep {
    Eigen::Matrix2d A;  // acts on (q, q̇)
    Eigen::Vector2d b;  // the constant acceleration's part
};

// The step of length h (s) of `scheme` on q'' = −omega2·q + accel (omega2 in rad²/s², accel in
// m/s²): the scheme applied to the state 0 and to the unit states gives b and A's columns.
AffineStep one_step(ModalScheme scheme, double omega2, double accel, double h);

}  // namespace tramp
