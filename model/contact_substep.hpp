// contact_substep — velocity Verlet at the case's dt, subdivided while the ball is within reach of
// a node. The penalty contact is the stiffest term in a scene (ω_c = √(k_c·(1/m_node + 1/m_ball)),
// about 1050 rad/s for the seed against 200 rad/s for its links), yet it acts for a few percent
// of a run: resolving it with ω_c·dt_sub ≤ 0.1 only while it can act buys its accuracy without
// paying the small step in flight. Velocity Verlet is exact in free fall.
// Order 2 (first order in the dashpot, as velocity_verlet). The case's dt is limited by the links
// alone, ω_links·dt < 2; contact sets the substep, so the contact stiffness never refuses a dt.
#pragma once

#include "model/integrator.hpp"
#include "model/velocity_verlet.hpp"

namespace tramp {

class ContactSubstep final : public Integrator {
public:
    // Largest ω_c·dt_sub while in reach of contact.
    static constexpr double kContactResolution = 0.1;

    std::string name() const override { return "contact_substep"; }
    int order() const override { return 2; }
    double stability_limit() const override { return 2.0; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;
    void reset() override { base_.reset(); }
    double dt_limit(const Scene& scene) const override;

    // Substeps per step of dt while contact is within reach.
    static int substeps(const Scene& scene, double dt);

private:
    VelocityVerlet base_;
};

}  // namespace tramp
