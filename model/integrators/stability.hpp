// Explicit stability estimate (docs/integrators.md), safe for every integrator, dashpots and rest
// length included.
//
// Linearised, a scene is M·ẍ + C·ẋ + K·x = 0 with M the masses, C the dashpots and K the springs'
// tangent stiffness (links, and the penalty contact while the ball touches). Every integrator here
// is a linear recursion whose characteristic matrix is a polynomial combination of M, C and K with
// scalar coefficients; multiplying it by an eigenvector v on both sides gives the scalar recursion
// of one damped mode x'' + 2γ·x' + ω²·x = 0 with ω² = vᴴKv/vᴴMv and 2γ = vᴴCv/vᴴMv. So every
// amplification eigenvalue of the whole scene is one of a damped mode whose (ω², 2γ) lie in the box
// [0, Ω²] × [0, Γ], Ω² ≥ λmax(M⁻¹K) and Γ ≥ λmax(M⁻¹C): an integrator is stable on the scene when
// its own damped-mode condition (stated in its header, derived from its amplification matrix)
// holds on the whole box. ModeBounds are those Ω² and Γ:
//
// - links: a link's tangent stiffness k·[(1 − L0/L)·I + (L0/L)·d̂d̂ᵀ] lies between ∓‖K_link‖·I with
//   ‖K_link‖ = k·max(1, |1 − L0/L|), taken at the flat length L = spacing (the rest-length tangent
//   effect), so K ⪯ ‖K_link‖·(Λ ⊗ I₃) with Λ the link Laplacian of the free nodes. Per node, Gershgorin
//   bounds λmax(Λ) by 8 (four links on the diagonal, four towards free neighbours); the grid's
//   exact value 4 + 4·cos(π/(n − 1)) (7.46 for n = 7; 4 for n = 3, 6 for n = 4) is used:
//   Ω²_links = ‖K_link‖·λmax(Λ)/node_mass. With rest length above the spacing the transverse
//   tangent k·(1 − L0/L) is negative (compressed links); its magnitude is bounded the same way
//   (omega2_compression).
// - dashpots: along each link, c·d̂d̂ᵀ ⪯ c·I whatever the direction, so C ⪯ c·(Λ ⊗ I₃) in any deformed
//   state: Γ = c·λmax(Λ)/node_mass (746 1/s on the seed net).
// - contact, only when the ball can reach a net within the run (ball_can_reach_a_net): the penalty
//   springs k_c·(e_node/√m − e_ball/√m_b)(…)ᵀ ⊗ n̂n̂ᵀ, one per node in contact; Gershgorin on their Gram
//   matrix gives λmax ≤ k_c·(1/m + N_c/m_b) for N_c nodes in contact at once (the ball held by N_c
//   springs is a real mode), added to the links by Weyl's inequality. N_c is the number of grid
//   nodes a flat net holds within the ball's radius (14 for the seed ball on the seed net; the
//   most any case touches at once is 9, hard_heavy_100), summed over nets the ball can touch at
//   once. A ball held for the whole run has no row: k_c/m alone. The transverse penalty tangent
//   k_c·(r/d − 1) is left out: it matters only for contacts deeper than half the radius, which the
//   blow-up guard names as a likely cause.
#pragma once

#include "core/ball_reach.hpp"
#include "core/engine_errors.hpp"
#include "core/scene.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace tramp {

inline constexpr double kUnlimitedDuration = std::numeric_limits<double>::infinity();

// One damped mode x'' + 2γ·x' + ω²·x = 0 as an integrator sees it: ω² split into the links' part
// (implicit_euler treats it implicitly) and the contact's part (explicit in every scheme).
struct DampedMode {
    double omega2_links = 0;  // rad²/s²
    double omega2_contact = 0;  // rad²/s²
    double two_gamma = 0;  // 1/s
    double omega2() const { return omega2_links + omega2_contact; }
};

// Upper bounds on the modes of a scene's linearisation (see the top of this file).
struct ModeBounds {
    double omega2_links = 0;  // rad²/s², ≥ λmax(M⁻¹·K_links)
    double omega2_compression = 0;  // rad²/s², ≥ |λmin| of the links' negative (compressed) tangent
    double omega2_contact = 0;  // rad²/s², ≥ λmax(M⁻¹·K_contact); 0 when the ball cannot reach a net
    double omega2_contact_pair = 0;  // rad²/s², k_c·(1/m_lightest node + 1/m_ball): one node on the ball
    double damping = 0;  // Γ (1/s), ≥ λmax(M⁻¹·C): the largest 2γ of any mode
    bool contact_reachable = false;
    long contact_nodes = 0;  // N_c, nodes that may touch the ball at once
    std::string links_from, damping_from, contact_from;  // what sets each bound, for messages
    double omega2() const { return omega2_links + omega2_contact; }
    // "omega_max = … rad/s (links …; contact …), damping up to … 1/s (dashpots …)": one line.
    std::string describe() const;
};

// The bounds for `scene` run for `duration` seconds (the contact counts only if the ball can reach
// a net by then).
ModeBounds mode_bounds(const Scene& scene, double duration = kUnlimitedDuration);

// k_c·(1/m_lightest node + ball_inverse_mass) (rad²/s²): the stiffest pair mode of one node on the
// ball, the one contact_substep and contact_events resolve. The scene has a ball.
double omega2_contact_pair(const Scene& scene, double ball_inverse_mass);

// The most grid nodes of a flat net within `radius` of one point of its plane.
int nodes_within_radius(const TrampolineSpec& t, double radius);

// Largest h with Ω²·h² + 2Γ·h < 4: the damped-mode condition of symplectic Euler (and of velocity
// Verlet and implicit_euler's explicit part), 4/(Γ + √(Γ² + 4Ω²)); 2/Ω without damping.
double leapfrog_dt(double omega2, double damping, double bound = 4.0);

class Integrator;

// Throws StabilityRefusal when dt exceeds the integrator's limit for this scene run for
// `duration` s ("dt = … s exceeds the stability estimate X s of …; use dt <= …"), and
// std::invalid_argument for a dt that is not a positive finite number.
void require_stable_dt(const Scene& scene, double dt, double duration, const Integrator& integrator);

// A round number at or below 0.9 of the limit.
double suggested_dt(double dt_limit);

}  // namespace tramp
