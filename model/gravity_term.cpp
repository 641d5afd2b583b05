#include "model/gravity_term.hpp"

namespace tramp {

GravityTerm::GravityTerm(const Scene& scene, const Eigen::ArrayXd& inverse_mass) {
    node_weight_ = Eigen::ArrayXd::Zero(inverse_mass.size());
    int offset = 0;
    for (const auto& t : scene.trampolines) {
        for (int i = 0; i < t.node_count(); ++i)
            if (inverse_mass[offset + i] > 0) node_weight_[offset + i] = t.node_mass * scene.gravity;
        offset += t.node_count();
    }
    if (scene.ball) ball_weight_ = scene.ball->mass * scene.gravity;
}

void GravityTerm::accumulate(const State&, Forces& forces) const {
    forces.node.z -= node_weight_;
    forces.ball.z() -= ball_weight_;
}

}  // namespace tramp
