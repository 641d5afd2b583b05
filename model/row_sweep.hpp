// ForceModel::evaluate's forces, one grid row at a time in node order, each row handed to a
// consumer as soon as it is complete. The force on row iy needs only rows iy − 1, iy and iy + 1,
// and the links to row iy − 1 were computed on the previous row, so once row iy is delivered the
// sweep never reads it again: the consumer may rewrite its positions and velocities at once. An
// explicit step then streams the net through the cache once, instead of once for the links, once
// for their scatter, once to copy gravity and once for the update (at n = 101 those passes no
// longer fit in L2).
//
// Same arithmetic in the same order as ForceModel::evaluate, so the same forces, with one
// exception: a component whose constant force is zero at every node (gravity has no x or y) is
// not added, which can only turn a −0 into +0.
//
// The contact search needs bounds on how far every node has drifted (drift_bounds.hpp), a pass
// over the net of its own. The sweep folds each delivered row into the bounds for the next
// sweep, while the row is still in cache; they are used while they describe the state
// (forget_drift_bounds when anything else moves a node), and rebuilt by a pass otherwise. While
// the ball is more than a diameter from a net's slab only its normal range is folded.
#pragma once

#include "model/contact_term.hpp"
#include "model/drift_bounds.hpp"
#include "model/forces.hpp"

#include <vector>

namespace tramp {

class RowForceConsumer {
public:
    virtual ~RowForceConsumer() = default;
    // Forces (N) on nodes [first_node, first_node + count) of `state`, one array per axis. The
    // consumer may change those nodes, no others. On a large net two threads deliver rows at
    // once (never the same row), so a consumer keeps no state of its own per row.
    virtual void consume_row(State& state, int first_node, int count, const double* fx, const double* fy,
                             const double* fz) const = 0;
};

class RowSweep {
public:
    // Every node row of `state`, in order within each thread's slice, to `consumer`; the ball is
    // left to the caller. Nets of kThreadedNodes or more use model.threads(). Throws
    // std::logic_error, before touching the state, when the model holds a term the sweep does
    // not rebuild (ForceModel::row_sweep_covers_every_term).
    void run(const ForceModel& model, State& state, const RowForceConsumer& consumer);
    // Of the last run, at the state it started from.
    const Vec3& ball_force() const { return ball_force_; }  // N
    const ContactTally& contacts() const { return pushes_.tally; }
    // A node moved other than through this sweep's consumer (or may have).
    void forget_drift_bounds() { bounds_state_ = nullptr; }

private:
    // One thread's scratch rows, per axis: links ix → ix+1 of the row, padded with a zero in
    // front and ending in a zero (ix = n − 1 has no such link); two rows of vertical links
    // (iy − 1 → iy, kept from the previous row, and iy → iy + 1); the row's force.
    struct RowBuffers {
        std::vector<double> horizontal[3], vertical_a[3], vertical_b[3], force[3];
        void size_for(int n);
    };
    // The pushes of this state and which nets fold in-plane bounds for the next sweep.
    void find_contacts(const ForceModel& model, const State& state);
    // Every row of trampoline t, on one thread or split in slices between threads.
    void sweep_trampoline(const ForceModel& model, int t, State& state, const RowForceConsumer& consumer);
    // Rows [iy_begin, iy_end) of one trampoline; the vertical links across the slice's ends come
    // from `below_first` and `above_last` (computed before any row moved).
    void sweep_rows(const ForceModel& model, int trampoline, State& state, const RowForceConsumer& consumer,
                    int iy_begin, int iy_end, const double* const below_first[3], const double* const above_last[3],
                    RowBuffers& buffers, DriftBounds& bounds) const;

    std::vector<RowBuffers> buffers_;  // per thread
    std::vector<std::vector<double>> slice_links_;  // per slice boundary and axis
    std::vector<double> zeros_;  // links below the bottom row, above the top
    ContactPushes pushes_;
    Vec3 ball_force_ = Vec3::Zero();
    std::vector<DriftBounds> bounds_, next_bounds_;  // per trampoline
    std::vector<char> fold_in_plane_;  // per trampoline, for next_bounds_
    std::vector<DriftBounds> slice_bounds_;  // per thread, for one trampoline
    const State* bounds_state_ = nullptr;  // the state bounds_ describe
    const ForceModel* bounds_model_ = nullptr;
};

}  // namespace tramp
