#include "modal/step_map.hpp"

#include <array>

namespace tramp {

namespace {

using Vec2 = Eigen::Vector2d;

// The mode's right-hand side: d/dt (q, q̇) = (q̇, −ω²·q + a).
struct Mode {
    double omega2, accel;
    Vec2 rate(const Vec2& y) const { return {y[1], -omega2 * y[0] + accel}; }
    double acceleration(double q) const { return -omega2 * q + accel; }
};

// Forces at t; q̇ += h·F/m; q += h·q̇ with the new q̇.
Vec2 symplectic_euler(const Mode& m, const Vec2& y, double h) {
    const double v = y[1] + h * m.acceleration(y[0]);
    return {y[0] + h * v, v};
}

// Kick h/2, drift h, kick h/2 with the force after the drift.
Vec2 velocity_verlet(const Mode& m, const Vec2& y, double h) {
    const double half = y[1] + 0.5 * h * m.acceleration(y[0]);
    const double q = y[0] + h * half;
    return {q, half + 0.5 * h * m.acceleration(q)};
}

// (1 + h²ω²)·q̇' = q̇ + h·(−ω²·q + a), q' = q + h·q̇': the link springs backward, the rest
// explicit (on a mode the mass divides out of (M + h²K)·v' = M·v + h·F).
Vec2 implicit_euler(const Mode& m, const Vec2& y, double h) {
    const double v = (y[1] + h * m.acceleration(y[0])) / (1.0 + h * h * m.omega2);
    return {y[0] + h * v, v};
}

// The classical fourth-order Runge–Kutta step.
Vec2 rk4(const Mode& m, const Vec2& y, double h) {
    const Vec2 k1 = m.rate(y);
    const Vec2 k2 = m.rate(y + 0.5 * h * k1);
    const Vec2 k3 = m.rate(y + 0.5 * h * k2);
    const Vec2 k4 = m.rate(y + h * k3);
    return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// Dormand & Prince (1980), RK5(4)7M: the six stages of the fifth-order solution (the seventh,
// first-same-as-last, only serves the embedded error estimate, which a fixed step does not use).
constexpr std::array<std::array<double, 5>, 6> kDormandPrinceA = {{
    {0, 0, 0, 0, 0},
    {1.0 / 5, 0, 0, 0, 0},
    {3.0 / 40, 9.0 / 40, 0, 0, 0},
    {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
}};
constexpr std::array<double, 6> kDormandPrinceB = {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84};

Vec2 dormand_prince5(const Mode& m, const Vec2& y, double h) {
    std::array<Vec2, 6> k;
    for (std::size_t s = 0; s < k.size(); ++s) {
        Vec2 stage = y;
        for (std::size_t j = 0; j < s; ++j) stage += h * kDormandPrinceA[s][j] * k[j];
        k[s] = m.rate(stage);
    }
    Vec2 next = y;
    for (std::size_t s = 0; s < k.size(); ++s) next += h * kDormandPrinceB[s] * k[s];
    return next;
}

Vec2 advance(ModalScheme scheme, const Mode& m, const Vec2& y, double h) {
    switch (scheme) {
        case ModalScheme::symplectic_euler:
            return symplectic_euler(m, y, h);
        case ModalScheme::velocity_verlet:
            return velocity_verlet(m, y, h);
        case ModalScheme::rk4:
            return rk4(m, y, h);
        case ModalScheme::implicit_euler:
            return implicit_euler(m, y, h);
        case ModalScheme::dormand_prince5:
            break;
    }
    return dormand_prince5(m, y, h);
}

}  // namespace

std::optional<SchemeChoice> modal_scheme(std::string_view integrator) {
    if (integrator == "symplectic_euler") return SchemeChoice{ModalScheme::symplectic_euler, ""};
    if (integrator == "velocity_verlet") return SchemeChoice{ModalScheme::velocity_verlet, ""};
    if (integrator == "rk4") return SchemeChoice{ModalScheme::rk4, ""};
    if (integrator == "implicit_euler") return SchemeChoice{ModalScheme::implicit_euler, ""};
    if (integrator == "contact_substep")
        return SchemeChoice{ModalScheme::velocity_verlet,
                            "contact_substep without a ball within reach is velocity Verlet's step"};
    if (integrator == "contact_events")
        return SchemeChoice{ModalScheme::dormand_prince5,
                            "contact_events without contact is Dormand-Prince's fifth-order step at dt"};
    return std::nullopt;
}

std::string_view scheme_name(ModalScheme scheme) {
    constexpr std::array<std::string_view, 5> names = {"symplectic_euler", "velocity_verlet", "rk4", "implicit_euler",
                                                       "dormand_prince5"};
    return names[static_cast<std::size_t>(scheme)];
}

AffineStep one_step(ModalScheme scheme, double omega2, double accel, double h) {
    // The map is affine in (q, q̇): the image of 0 is b, and with a = 0 the images of the unit
    // states are A's columns.
    const Mode forced{omega2, accel}, free{omega2, 0.0};
    AffineStep step;
    step.b = advance(scheme, forced, Vec2::Zero(), h);
    step.A.col(0) = advance(scheme, free, Vec2(1, 0), h);
    step.A.col(1) = advance(scheme, free, Vec2(0, 1), h);
    return step;
}

}  // namespace tramp
