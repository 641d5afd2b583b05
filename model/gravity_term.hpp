// Gravity −m·g·ẑ on every free node and on the ball (docs/physics.md).
#pragma once

#include "model/forces.hpp"

namespace tramp {

class GravityTerm final : public ForceTerm {
public:
    GravityTerm(const Scene& scene, const Eigen::ArrayXd& inverse_mass);
    std::string name() const override { return "gravity"; }
    void accumulate(const State& state, Forces& forces) const override;
    bool is_constant() const override { return true; }

private:
    Eigen::ArrayXd node_weight_;  // m·g on free nodes, 0 on fixed ones (N)
    double ball_weight_ = 0;  // N
};

}  // namespace tramp
