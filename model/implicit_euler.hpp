// implicit_euler — backward Euler on the link springs, explicit in the rest (linearly implicit,
// one Newton step a step): (M + dt²·K)·v_{k+1} = M·v_k + dt·F(x_k, v_k), then x_{k+1} = x_k + dt·v_{k+1},
// with K the springs' tangent stiffness at x_k. Dashpots, gravity and contact stay explicit.
// With rest length 0 the springs are linear and K is the link Laplacian, the same for x, y and z:
// M + dt²·K is factored once per trampoline (Cholesky) and each step is three solves. With rest
// length > 0 K depends on the link directions and is factored every step.
// Order 1. The springs never limit dt; the explicit terms do: ω_c·dt < 2 for the contact
// (Gershgorin 2·k_c/node_mass) and dt·8·c/node_mass < 2 for the dashpots.
#pragma once

#include "model/integrator.hpp"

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
    double stability_limit() const override { return 2.0; }
    void step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) override;
    double dt_limit(const Scene& scene) const override;

private:
    struct Net;   // one trampoline's free nodes and its factorisation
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
