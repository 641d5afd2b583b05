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
// Two steps in one pass (run_two_steps, temporal blocking): a second sweep, a step later, trails
// the first by one row. Row iy − 1 of the second step needs rows iy − 2 … iy at the state between
// the steps, which the first sweep has just written and which are still in cache, so a big net
// streams through memory once per two steps. On two threads the net is cut into slices of rows
// that the threads take as they come free (thread_team.hpp); the second step of the two rows at a
// slice border needs the other slice's rows between the steps, so those rows wait for the
// barrier and are done last from the links both sides kept.
//
// The contact search needs bounds on how far every node has drifted (drift_bounds.hpp), a pass
// over the net of its own. The sweep folds each delivered row into the bounds for the next
// sweep, while the row is still in cache; they are used while they describe the state
// (forget_drift_bounds when anything else moves a node), and rebuilt by a pass otherwise. While
// the ball is more than a diameter from a net's slab only its normal range is folded. The second
// step of a two-step pass cannot wait for bounds of the whole net: its pushes are found row by
// row as the first sweep completes each row (row_contacts.hpp), the same pushes.
#pragma once

#include "model/contact_term.hpp"
#include "model/drift_bounds.hpp"
#include "model/forces.hpp"
#include "model/row_contacts.hpp"
#include "model/row_cursor.hpp"
#include "model/thread_team.hpp"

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

// A whole step's update: the rows, and the ball with its force (N) after them.
class StepConsumer : public RowForceConsumer {
public:
    virtual void consume_ball(State& state, const Vec3& ball_force) const = 0;
};

class RowSweep {
public:
    // Every node row of `state`, in order within each thread's slice, to `consumer`; the ball is
    // left to the caller. Nets of kThreadedNodes or more use model.threads(). Throws
    // std::logic_error, before touching the state, when the model holds a term the sweep does
    // not rebuild (ForceModel::row_sweep_covers_every_term).
    void run(const ForceModel& model, State& state, const RowForceConsumer& consumer);
    // Two whole steps, the ball's included, in one pass: the same bits as run and then
    // consume_ball, twice. Same refusal as run.
    void run_two_steps(const ForceModel& model, State& state, const StepConsumer& consumer);
    // Of the last step run, at the state it started from.
    const Vec3& ball_force() const { return ball_force_; }  // N
    const ContactTally& contacts() const { return pushes_.tally; }
    // A node moved other than through this sweep's consumer (or may have).
    void forget_drift_bounds() { bounds_state_ = nullptr; }

private:
    void refuse_unknown_terms(const ForceModel& model) const;
    // The pushes of this state, the ball's force from them, and which nets fold in-plane bounds
    // for the next sweep: those the ball, grown by `lookahead` (m), reaches now.
    void find_contacts(const ForceModel& model, const State& state, double lookahead);
    // Every row of trampoline t, on one thread or split in slices between threads.
    void sweep_trampoline(const ForceModel& model, int t, State& state, const RowForceConsumer& consumer);
    // Rows [iy_begin, iy_end) of one net; the links across the slice's ends come from `below_first`
    // and `above_last` (computed before any row moved).
    void sweep_rows(const ForceModel& model, const NetRows& net, int t, State& state, const RowForceConsumer& consumer,
                    int iy_begin, int iy_end, const double* const below_first[3], const double* const above_last[3],
                    RowBuffers& buffers, DriftBounds& bounds) const;
    // Both steps of trampoline t; the ball is at the second step's start in `state`.
    void two_steps_of_trampoline(const ForceModel& model, int t, State& state, const RowForceConsumer& consumer);
    struct Slice;
    void two_steps_of_slice(const ForceModel& model, const NetRows& net, int t, State& state,
                            const RowForceConsumer& consumer, Slice& slice) const;
    // The second step of the two rows at the border under slice k, after every slice's own rows.
    struct BorderScratch;
    void two_steps_of_border(const ForceModel& model, const NetRows& net, int t, State& state,
                             const RowForceConsumer& consumer, int k, BorderScratch& scratch);
    // A two-step pass on several threads cuts a net into up to this many slices per thread, of at
    // least kRowsPerSlice rows (but one per thread): each border costs two rows done after a
    // barrier, and at n = 301 eight slices ran 5–7% slower than two or four
    // (force_kernel_benchmark SymplecticEulerPasses/301/*/2/2).
    static constexpr int kSlicesPerThread = 4, kRowsPerSlice = 64;
    int slices_of_two_step_pass(const ForceModel& model, int n) const;
    // Slice k of `threads` over n rows starts at this row.
    static int first_row(int n, int k, int threads) { return n * k / threads; }
    int threads_of(const ForceModel& model, int n) const;
    void size_scratch(int threads, int n);
    void merge_bounds(int t, int threads);

    // Rows [begin, end) and what the slice leaves for its borders and the ball (one per thread;
    // in a two-step pass, kSlicesPerThread). Each on cache lines of its own.
    struct alignas(64) Slice {
        int begin = 0, end = 0;
        RowBuffers first, second;  // the two cursors' scratch
        const double* below_first[3] = {};  // links begin − 1 → begin before either step
        const double* above_last[3] = {};  // links end − 1 → end before either step
        std::vector<double> up_from_border[3];  // links begin → begin + 1 between the steps
        const double* below_last[3] = {};  // links end − 2 → end − 1 between the steps, in `second`
        std::vector<ContactPush> pushes;  // of the second step, this slice's rows, node order
        ContactTally tally;
        DriftBounds bounds;  // of its rows after both steps
    };
    std::vector<Slice> slices_;
    ThreadTeam team_;  // of the two-step pass (a single step uses OpenMP's)
    std::vector<std::vector<double>> slice_links_;  // per slice boundary and axis
    std::vector<double> zeros_;  // links below the bottom row, above the top
    // Per thread: a border's rows, and the links across it between the steps.
    struct alignas(64) BorderScratch {
        RowBuffers rows;
        std::vector<double> across[3];
        void size_for(int n);
    };
    std::vector<BorderScratch> border_scratch_;
    std::vector<RowContacts> row_contacts_;  // per trampoline, of the last two-step pass's model
    ContactPushes pushes_;
    Vec3 ball_force_ = Vec3::Zero();
    std::vector<DriftBounds> bounds_, next_bounds_;  // per trampoline
    std::vector<char> fold_in_plane_;  // per trampoline, for next_bounds_
    const State* bounds_state_ = nullptr;  // the state bounds_ describe
    const ForceModel* bounds_model_ = nullptr;
};

}  // namespace tramp
