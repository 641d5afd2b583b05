// The force terms of the hand-written model (spec §2), each a separate piece assembled from what
// the scene contains: gravity always, one link term per trampoline, ball contact only when the
// case has a ball. An integrator sees only ForceModel::evaluate and the inverse masses.
#pragma once

#include "core/scene.hpp"
#include "core/state.hpp"

#include <memory>
#include <string>
#include <vector>

namespace tramp {

// Forces at one state (N), same layout as State.
struct Forces {
    NodeArrays node;
    Vec3 ball = Vec3::Zero();
    int contact_nodes = 0;          // nodes with |X − C| ≤ ball_radius at this state
    int first_trampoline = -1;      // lowest trampoline index among them, −1 if none
    void resize(int nodes) { node.resize(nodes); }
    void clear() { node.set_zero(); ball.setZero(); contact_nodes = 0; first_trampoline = -1; }
};

class ForceTerm {
public:
    virtual ~ForceTerm() = default;
    virtual std::string name() const = 0;
    // Adds this term's forces at `state` to `forces`.
    virtual void accumulate(const State& state, Forces& forces) const = 0;
    // A force that never changes (gravity) is summed once into the model's base force, which
    // every evaluation starts from, instead of costing a pass over the nodes each time.
    virtual bool is_constant() const { return false; }
};

class ForceModel {
public:
    explicit ForceModel(const Scene& scene, int threads = 1);
    ForceModel(const ForceModel&) = delete;
    ForceModel& operator=(const ForceModel&) = delete;
    ~ForceModel();

    // Every force from the state at one instant.
    void evaluate(const State& state, Forces& forces) const;
    // Contacts only, through the same search window as the contact term.
    void count_contacts(const State& state, Forces& forces) const;

    // Whether contact may begin within `margin` (m) of the ball's surface (false without a ball).
    bool contact_within_reach(const State& state, double margin) const;

    // 1/node_mass for free nodes, 0 for fixed (boundary) nodes (1/kg).
    const Eigen::ArrayXd& inverse_mass() const { return inverse_mass_; }
    double ball_inverse_mass() const { return ball_inverse_mass_; }
    const Scene& scene() const { return scene_; }
    int node_count() const { return static_cast<int>(inverse_mass_.size()); }
    int threads() const { return threads_; }
    // Below this many nodes in one net a step is too short for a second thread to pay for
    // waking up (tramp bench at n = 101 and 301), so smaller nets run on one.
    static constexpr int kThreadedNodes = 20000;
    int threads_for(int net_nodes) const { return net_nodes >= kThreadedNodes ? threads_ : 1; }
    std::vector<std::string> term_names() const;

    // The pieces evaluate() sums, for the row sweep (row_sweep.hpp) that rebuilds it row by row.
    const Forces& base_force() const { return base_; }
    // Whether the base force has this component (0 = x, 1 = y, 2 = z) zero at every node.
    bool base_is_zero(int axis) const { return base_is_zero_[axis]; }
    // The link term of a trampoline, nullptr if its links carry no force (stiffness = damping = 0).
    const class LinkTerm* links_of(int trampoline) const { return links_of_[trampoline]; }
    const class ContactTerm* contact() const { return contact_; }

private:
    Scene scene_;
    Eigen::ArrayXd inverse_mass_;
    double ball_inverse_mass_ = 0;
    int threads_ = 1;
    std::vector<std::unique_ptr<ForceTerm>> terms_;   // state-dependent terms, in order
    std::vector<std::string> constant_term_names_;
    Forces base_;                                     // sum of the constant terms
    bool base_is_zero_[3] = {true, true, true};
    std::vector<const class LinkTerm*> links_of_;     // one per trampoline
    const class ContactTerm* contact_ = nullptr;
};

}  // namespace tramp
