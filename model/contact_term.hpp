// Frictionless penalty contact between the ball and every node (spec §2): a node with
// |X − C| ≤ r is pushed by k_c·(r − |X − C|)·(X − C)/|X − C|, the ball by the opposite force.
//
// Cost follows the ball, not the net: each step one pass per trampoline bounds how far its nodes
// have moved from their flat grid positions (in the plate's own frame). A trampoline whose bound
// box, grown by r, misses the ball is skipped; otherwise only the index window of grid nodes the
// ball can reach is tested, node by node, with the exact world-space test.
#pragma once

#include "model/forces.hpp"

namespace tramp {

// Grid index ranges [ix_begin, ix_end) × [iy_begin, iy_end) that may hold nodes in contact.
struct ContactWindow {
    int ix_begin = 0, ix_end = 0, iy_begin = 0, iy_end = 0;
    bool empty() const { return ix_begin >= ix_end || iy_begin >= iy_end; }
};

class ContactTerm final : public ForceTerm {
public:
    explicit ContactTerm(const Scene& scene);
    std::string name() const override { return "contact"; }
    void accumulate(const State& state, Forces& forces) const override;
    // The same search without forces.
    void count(const State& state, Forces& forces) const;
    // Whether any node is within ball_radius + margin (m): contact may begin within a step.
    bool within_reach(const State& state, double margin) const;
    ContactWindow window(const State& state, int trampoline, double margin = 0) const;

private:
    template <bool WithForces>
    void visit(const State& state, Forces& forces, double margin) const;

    std::vector<TrampolineSpec> trampolines_;
    std::vector<int> offsets_;
    double radius_;              // m
    double contact_stiffness_;   // N/m
};

}  // namespace tramp
