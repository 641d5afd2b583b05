// The force terms of the hand-written model (docs/physics.md), each a separate piece assembled from what
// the scene contains: gravity always, one link term per trampoline, ball contact only when the
// case has a ball. An integrator sees only ForceModel::evaluate and the inverse masses.
#pragma once

#include "core/scene.hpp"
#include "core/state.hpp"

#include <memory>
#include <string>
#include <vector>

namespace tramp {

// Below this many nodes in one net a step is too short for a second thread to pay for waking up
// (tramp bench at n = 101 and 301), so smaller nets run on one: the threads one net of
// `net_nodes` nodes gets out of `requested`.
inline constexpr int kThreadedNodes = 20000;
constexpr int threads_for_net(int requested, int net_nodes) { return net_nodes >= kThreadedNodes ? requested : 1; }

// Working memory of one link term's evaluation: the force on the first end of each link (N),
// before the scatter onto nodes; zero-padded so that node i receives horizontal[i+1] −
// horizontal[i] + vertical[i+n] − vertical[i].
struct LinkScratch {
    NodeArrays horizontal, vertical;
};

// Forces at one state (N), same layout as State, and the scratch their evaluation needs. The
// scratch lives here, with the caller, not in the terms: ForceModel::evaluate is const and two
// threads may evaluate one model at once, each into its own Forces.
struct Forces {
    NodeArrays node;
    std::vector<LinkScratch> link_scratch;  // per trampoline, sized by its link term on first use
    Vec3 ball = Vec3::Zero();
    int contact_nodes = 0;  // nodes with |X − C| ≤ ball_radius at this state
    int first_trampoline = -1;  // lowest trampoline index among them, −1 if none
    void resize(int nodes) { node.resize(nodes); }
    void clear() {
        node.set_zero();
        ball.setZero();
        contact_nodes = 0;
        first_trampoline = -1;
    }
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
    // Adds a term beyond what the scene builds (a drag, a bending force): evaluate() sums it
    // after the others; a constant one joins the base force.
    void add_term(std::unique_ptr<ForceTerm> term);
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
    int threads_for(int net_nodes) const { return threads_for_net(threads_, net_nodes); }
    std::vector<std::string> term_names() const;

    // The pieces evaluate() sums, for the row sweep (row_sweep.hpp) that rebuilds it row by row.
    const Forces& base_force() const { return base_; }
    // Whether the base force has this component (0 = x, 1 = y, 2 = z) zero at every node.
    bool base_is_zero(int axis) const { return base_is_zero_[axis]; }
    // The link term of a trampoline, nullptr if its links carry no force (stiffness = damping = 0).
    const class LinkTerm* links_of(int trampoline) const { return links_of_[trampoline]; }
    const class ContactTerm* contact() const { return contact_; }
    // Whether every state-dependent term is one of links_of() or contact(): what the row sweep
    // rebuilds. A term it does not know makes the sweep refuse to run (row_sweep.hpp), so no
    // physics can silently drop out of the fast path.
    bool row_sweep_covers_every_term() const { return unknown_to_row_sweep_.empty(); }
    // Names of the terms the row sweep does not know, in evaluation order.
    const std::vector<std::string>& terms_unknown_to_row_sweep() const { return unknown_to_row_sweep_; }

private:
    Scene scene_;
    Eigen::ArrayXd inverse_mass_;
    double ball_inverse_mass_ = 0;
    int threads_ = 1;
    std::vector<std::unique_ptr<ForceTerm>> terms_;  // state-dependent terms, in order
    std::vector<std::string> constant_term_names_;
    Forces base_;  // sum of the constant terms
    bool base_is_zero_[3] = {true, true, true};
    std::vector<const class LinkTerm*> links_of_;  // one per trampoline
    const class ContactTerm* contact_ = nullptr;
    std::vector<std::string> unknown_to_row_sweep_;

    void add_to_base(const ForceTerm& constant_term);
};

}  // namespace tramp
