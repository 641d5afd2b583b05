// Frictionless penalty contact between the ball and every node (docs/physics.md): a node with
// |X − C| ≤ r is pushed by k_c·(r − |X − C|)·(X − C)/|X − C|, the ball by the opposite force.
//
// Cost follows the ball, not the net: each step one pass per trampoline bounds how far its nodes
// have moved from their flat grid positions (in the plate's own frame). A trampoline whose bound
// box, grown by r, misses the ball is skipped; otherwise only the index window of grid nodes the
// ball can reach is tested, node by node, with the exact world-space test.
#pragma once

#include "model/drift_bounds.hpp"
#include "model/forces.hpp"

#include <vector>

namespace tramp {

struct ContactTally {
    int contact_nodes = 0;  // nodes with |X − C| ≤ ball_radius
    int first_trampoline = -1;  // lowest trampoline index among them, −1 if none
};

// The push on each node in contact, in the order the search visits them (trampoline, row,
// column: increasing node index), so that the ball's reaction sums in the same order as
// ContactTerm::accumulate and comes out the same bits.
struct ContactPush {
    int node;
    Vec3 push;  // N, on the node; the ball takes −push
};
struct ContactPushes {
    std::vector<ContactPush> pushes;
    ContactTally tally;
    void clear() {
        pushes.clear();
        tally = {};
    }
};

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
    // The nodes within ball_radius + margin (m), in increasing index.
    void nodes_within(const State& state, double margin, std::vector<int>& out) const;
    // The same forces as accumulate, as a list; `bounds` (one per trampoline, of this state's
    // nodes) spares the drift pass when the caller already has them, nullptr computes them.
    void pushes(const State& state, const DriftBounds* bounds, ContactPushes& out) const;
    ContactWindow window(const State& state, int trampoline, double margin = 0) const;
    ContactWindow window(const State& state, int trampoline, const DriftBounds& bounds, double margin = 0) const;
    // Whether the ball, grown by `margin` (m), overlaps the slab of w the bounds' nodes lie in.
    bool reaches_slab(const State& state, int trampoline, const DriftBounds& bounds, double margin) const;
    const PlateFrame& plate_frame(int trampoline) const { return frames_[trampoline]; }
    DriftBounds drift_bounds_of(const State& state, int trampoline) const {
        return drift_bounds(frames_[trampoline], state, offsets_[trampoline]);
    }

private:
    double search_radius(const TrampolineSpec& t, const Vec3& ball_local, double margin) const;
    template <bool WithForces, class PushSink>
    void visit(const State& state, const DriftBounds* known_bounds, double margin, ContactTally& tally,
               PushSink&& apply_push) const;

    std::vector<TrampolineSpec> trampolines_;
    std::vector<int> offsets_;
    std::vector<PlateFrame> frames_;
    double radius_;  // m
    double contact_stiffness_;  // N/m
};

}  // namespace tramp
