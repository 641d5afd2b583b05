// implicit_euler — backward Euler on the link springs, explicit in the rest (linearly implicit,
// one Newton step a step): (M + dt²·K)·v_{k+1} = M·v_k + dt·F(x_k, v_k), then x_{k+1} = x_k + dt·v_{k+1},
// with K the springs' tangent stiffness at x_k. Dashpots, gravity and contact stay explicit.
// With rest length 0 the springs are linear and K is the link Laplacian, the same for x, y and z:
// M + dt²·K is factored once per trampoline (Cholesky) and each step is three solves. With rest
// length > 0 K depends on the link directions and is factored every step.
// Order 1.
//
// Stability, on a damped mode x'' + 2γ·x' + (ω_s² + ω_c²)·x = 0 with ω_s² from the (implicit) links
// and ω_c² from the (explicit) contact, h = dt, s = 1 + ω_s²h²:
//   s·v' = (1 − 2γh)·v − (ω_s² + ω_c²)h·x,  x' = x + h·v'
//   A = [[1 − h²W/s, h(1 − 2γh)/s], [−hW/s, (1 − 2γh)/s]], W = ω_s² + ω_c²,
//   det A = (1 − 2γh)/s, tr A = 1 − h²W/s + (1 − 2γh)/s. Jury: stable iff
//   ω_c²·h² − ω_s²·h² + 2·(2γ)·h < 4. The implicit springs only help; the worst mode of the box is a
//   pure dashpot mode (ω_s = 0) with the full contact: (Ω_c² + Ω_compression²)·h² + 2Γ·h < 4 — a
//   compressed link (rest length above its length) has a negative tangent, which enters as −ω_s².
//   Without ball or slack links that is Γ·dt < 2.
#pragma once

#include "model/integrators/integrator.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <memory>
#include <vector>

namespace tramp {

class ImplicitEuler final : public Integrator {
public:
    ImplicitEuler();
    ~ImplicitEuler() override;
    std::string name() const override { return "implicit_euler"; }
    int order() const override { return 1; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;
    // mode.omega2_links is implicit, mode.omega2_contact explicit.
    Eigen::Matrix2d amplification(const DampedMode& mode, double dt) const override;
    double stable_dt(const ModeBounds& bounds) const override {
        return leapfrog_dt(bounds.omega2_contact + bounds.omega2_compression, bounds.damping);
    }

private:
    struct Net;  // one trampoline's free nodes and its factorisation
    void prepare(const ForceModel& model, double dt);
    // The new free velocities of one net: one scalar factor for all three axes (rest length 0),
    // or a 3×3-block system at the current link directions (rest length > 0).
    void solve_linear_springs(const Net& net, State& state, double dt) const;
    void solve_tangent_springs(const Net& net, State& state, double dt) const;

    Forces forces_;
    std::vector<std::unique_ptr<Net>> nets_;
    double prepared_dt_ = 0;
};

}  // namespace tramp
