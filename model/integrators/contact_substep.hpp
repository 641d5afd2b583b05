// contact_substep — velocity Verlet at the case's dt, subdivided while the ball is within reach of
// a node. The penalty contact is the stiffest term in a scene (ω_c = √(k_c·(1/m_node + 1/m_ball)),
// about 1050 rad/s for the seed against 200 rad/s for its links), yet it acts for a few percent
// of a run: resolving it with ω_c·dt_sub ≤ 0.1 only while it can act buys its accuracy without
// paying the small step in flight. Velocity Verlet is exact in free fall.
// Order 2 (first order in the dashpot, as velocity_verlet).
//
// Stability: away from contact a step is velocity Verlet's, whose damped-mode condition is
// ω²·h² + 2·(2γ)·h < 4 (velocity_verlet.hpp) with the links alone. Within reach of contact a
// substep h_s = dt/count has ω_p·h_s ≤ 0.1, ω_p² = k_c·(1/m_node + 1/m_ball) (one node against
// the ball), and must satisfy the same condition with the contact's Ω_c² added: since h_s ≤ dt,
// (Ω_links² + Ω_c²)·h_s² + 2Γ·h_s ≤ Ω_links²·dt² + 2Γ·dt + 0.01·Ω_c²/ω_p². So the case's dt needs
// Ω_links²·dt² + 2Γ·dt < 4 − 0.01·Ω_c²/ω_p²: the contact stiffness sets the substep and shrinks the
// bound only by that sliver (0.02 for the seed), never refusing a stiff contact outright.
#pragma once

#include "model/integrators/integrator.hpp"
#include "model/integrators/velocity_verlet.hpp"

namespace tramp {

class ContactSubstep final : public Integrator {
public:
    // Largest ω_c·dt_sub while in reach of contact.
    static constexpr double kContactResolution = 0.1;

    std::string name() const override { return "contact_substep"; }
    int order() const override { return 2; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;
    void reset() override { base_.reset(); }
    // Velocity Verlet's on the links (contact is subcycled), on (x, u).
    Eigen::Matrix2d amplification(const DampedMode& mode, double dt) const override;
    double stable_dt(const ModeBounds& bounds) const override;

    // Substeps per step of dt while contact is within reach.
    static int substeps(const Scene& scene, double dt);

private:
    VelocityVerlet base_;
};

}  // namespace tramp
