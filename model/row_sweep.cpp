#include "model/row_sweep.hpp"

#include "model/link_kernel.hpp"
#include "model/link_term.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>

namespace tramp {

namespace {

// One axis of one row: the grouping of ForceModel::evaluate, base (when not zero throughout) plus
// the scatter's (h[i] − h[i−1]) + (up[i] − down[i]). Parameters, so that __restrict holds.
void row_force(int n, const double* __restrict base, const double* __restrict h, const double* __restrict up,
               const double* __restrict down, double* __restrict f) {
    if (base)
        for (int i = 0; i < n; ++i) f[i] = base[i] + ((h[i] - h[i - 1]) + (up[i] - down[i]));
    else
        for (int i = 0; i < n; ++i) f[i] = (h[i] - h[i - 1]) + (up[i] - down[i]);
}

}  // namespace

void RowSweep::RowBuffers::size_for(int n) {
    if (static_cast<int>(force[0].size()) == n) return;  // the zero pads are never written
    for (int axis = 0; axis < 3; ++axis) {
        horizontal[axis].assign(n + 1, 0.0);  // [0] is the zero in front, [n] the zero at the end
        vertical_a[axis].resize(n);
        vertical_b[axis].resize(n);
        force[axis].resize(n);
    }
}

void RowSweep::run(const ForceModel& model, State& state, const RowForceConsumer& consumer) {
    if (!model.row_sweep_covers_every_term())
        throw std::logic_error("row sweep: force term '" + model.terms_unknown_to_row_sweep().front() +
                               "' is not one it evaluates (links, contact, constant); use whole-net passes");
    const bool contact = model.contact() != nullptr;
    if (contact)
        find_contacts(model, state);
    else
        pushes_.clear();
    // Summed in the search's order, as ContactTerm::accumulate does.
    ball_force_ = model.base_force().ball;
    for (const ContactPush& p : pushes_.pushes) ball_force_ -= p.push;
    for (int t = 0; t < static_cast<int>(model.scene().trampolines.size()); ++t)
        sweep_trampoline(model, t, state, consumer);
    if (contact) {
        std::swap(bounds_, next_bounds_);
        bounds_state_ = &state;
        bounds_model_ = &model;
    }
}

void RowSweep::find_contacts(const ForceModel& model, const State& state) {
    const Scene& scene = model.scene();
    const int trampolines = static_cast<int>(scene.trampolines.size());
    const ContactTerm* contact = model.contact();
    if (bounds_state_ != &state || bounds_model_ != &model) {
        bounds_.clear();
        for (int t = 0; t < trampolines; ++t) bounds_.push_back(contact->drift_bounds_of(state, t));
    }
#ifndef NDEBUG
    // The folds of the last sweep must give what a fresh pass gives (asserts are on in the
    // sanitizer build, which runs every unit test through this check).
    for (int t = 0; t < trampolines; ++t) {
        DriftBounds fresh = contact->drift_bounds_of(state, t);
        if (!bounds_[t].has_in_plane) fresh.in_plane_u = fresh.in_plane_v = 0, fresh.has_in_plane = false;
        assert(bounds_[t] == fresh);
    }
#endif
    contact->pushes(state, bounds_.data(), pushes_);
    // The in-plane part is folded for the next sweep only where the ball is within a diameter of
    // the slab now. A ball that gets closer within one step costs the search a pass of its own
    // (ContactTerm::window), never a missed contact.
    const double lookahead = 2.0 * scene.ball->radius;
    fold_in_plane_.assign(trampolines, true);
    for (int t = 0; t < trampolines; ++t) fold_in_plane_[t] = contact->reaches_slab(state, t, bounds_[t], lookahead);
    next_bounds_.assign(trampolines, DriftBounds{});
}

void RowSweep::sweep_trampoline(const ForceModel& model, int t, State& state, const RowForceConsumer& consumer) {
    const Scene& scene = model.scene();
    const bool contact = model.contact() != nullptr;
    const int n = scene.trampolines[t].n;
    if (static_cast<int>(zeros_.size()) < n) zeros_.assign(n, 0.0);  // read only
    const double* const none[3] = {zeros_.data(), zeros_.data(), zeros_.data()};
    const int threads = std::min(model.threads_for(n * n), n);
    if (static_cast<int>(buffers_.size()) < threads) buffers_.resize(threads);
    for (int k = 0; k < threads; ++k) buffers_[k].size_for(n);
    if (threads == 1) {
        DriftBounds bounds;
        sweep_rows(model, t, state, consumer, 0, n, none, none, buffers_[0], bounds);
        if (contact) next_bounds_[t] = bounds;
        return;
    }
    // Slice k takes rows [first_row(k), first_row(k + 1)). The vertical links across each slice
    // boundary are computed before any row moves (the barrier), because the rows on both sides
    // are updated by different threads.
    auto first_row = [&](int k) { return n * k / threads; };
    slice_links_.resize(3 * threads);
    slice_bounds_.assign(threads, DriftBounds{});
    const LinkTerm* links = model.links_of(t);
    const int offset = scene.node_offset(t);
#pragma omp parallel num_threads(threads)
    {
#pragma omp for schedule(static)
        for (int k = 1; k < threads; ++k) {
            for (int axis = 0; axis < 3; ++axis) slice_links_[3 * k + axis].assign(n, 0.0);
            if (!links) continue;
            const int row_below = offset + (first_row(k) - 1) * n;
            link_forces(state, row_below, n, n, links->stiffness(), links->damping(), links->rest_length(),
                        slice_links_[3 * k].data(), slice_links_[3 * k + 1].data(), slice_links_[3 * k + 2].data());
        }
#pragma omp for schedule(static)
        for (int k = 0; k < threads; ++k) {
            auto boundary = [&](int slice, const double* const* fallback, const double** out) {
                for (int axis = 0; axis < 3; ++axis)
                    out[axis] = slice > 0 && slice < threads ? slice_links_[3 * slice + axis].data() : fallback[axis];
            };
            const double *below_first[3], *above_last[3];
            boundary(k, none, below_first);
            boundary(k + 1, none, above_last);
            sweep_rows(model, t, state, consumer, first_row(k), first_row(k + 1), below_first, above_last, buffers_[k],
                       slice_bounds_[k]);
        }
    }
    if (contact) {
        // max and min are exact, so the merged bounds equal one pass over the whole net.
        DriftBounds& merged = next_bounds_[t];
        merged = slice_bounds_[0];
        for (int k = 1; k < threads; ++k) {
            const DriftBounds& b = slice_bounds_[k];
            merged.in_plane_u = std::max(merged.in_plane_u, b.in_plane_u);
            merged.in_plane_v = std::max(merged.in_plane_v, b.in_plane_v);
            merged.normal_min = std::min(merged.normal_min, b.normal_min);
            merged.normal_max = std::max(merged.normal_max, b.normal_max);
        }
    }
}

void RowSweep::sweep_rows(const ForceModel& model, int trampoline, State& state, const RowForceConsumer& consumer,
                          int iy_begin, int iy_end, const double* const below_first[3],
                          const double* const above_last[3], RowBuffers& buffers, DriftBounds& bounds) const {
    const TrampolineSpec& spec = model.scene().trampolines[trampoline];
    const int n = spec.n;
    const int offset = model.scene().node_offset(trampoline);
    const LinkTerm* links = model.links_of(trampoline);
    const ContactTerm* contact = model.contact();  // without a ball nothing needs the bounds

    const NodeArrays& base_force = model.base_force().node;
    const double* const base_of[3] = {base_force.x.data(), base_force.y.data(), base_force.z.data()};
    const double* base[3];  // this trampoline's base force, nullptr where it is zero throughout
    double *horizontal[3], *force[3];
    const double* below[3];
    double* above[3];
    for (int axis = 0; axis < 3; ++axis) {
        base[axis] = model.base_is_zero(axis) ? nullptr : base_of[axis] + offset;
        horizontal[axis] = buffers.horizontal[axis].data() + 1;  // horizontal[−1] = 0 = horizontal[n − 1]
        force[axis] = buffers.force[axis].data();
        below[axis] = below_first[axis];
        above[axis] = buffers.vertical_a[axis].data();
    }
    // Pushes are in node order; this slice's start with the first at or after its first row.
    const auto& pushes = pushes_.pushes;
    std::size_t next_push =
        static_cast<std::size_t>(std::lower_bound(pushes.begin(), pushes.end(), offset + iy_begin * n,
                                                  [](const ContactPush& p, int node) { return p.node < node; }) -
                                 pushes.begin());

    for (int iy = iy_begin; iy < iy_end; ++iy) {
        const int row = offset + iy * n;
        const double* up[3] = {above[0], above[1], above[2]};
        if (links) {
            link_forces(state, row, 1, n - 1, links->stiffness(), links->damping(), links->rest_length(), horizontal[0],
                        horizontal[1], horizontal[2]);
            if (iy + 1 == iy_end) {
                for (int axis = 0; axis < 3; ++axis) up[axis] = above_last[axis];  // computed before the sweep
            } else {
                link_forces(state, row, n, n, links->stiffness(), links->damping(), links->rest_length(), above[0],
                            above[1], above[2]);
            }
        }
        for (int axis = 0; axis < 3; ++axis) {
            const double* row_base = base[axis] ? base[axis] + iy * n : nullptr;
            if (links)
                row_force(n, row_base, horizontal[axis], up[axis], below[axis], force[axis]);
            else if (row_base)
                std::copy(row_base, row_base + n, force[axis]);
            else
                std::fill(force[axis], force[axis] + n, 0.0);
        }
        // then contact, as ForceModel::evaluate adds it last.
        for (; next_push < pushes.size() && pushes[next_push].node < row + n; ++next_push) {
            const int i = pushes[next_push].node - row;
            force[0][i] += pushes[next_push].push.x();
            force[1][i] += pushes[next_push].push.y();
            force[2][i] += pushes[next_push].push.z();
        }
        consumer.consume_row(state, row, n, force[0], force[1], force[2]);
        if (contact)
            fold_row_drift(contact->plate_frame(trampoline), iy, state, row, bounds, fold_in_plane_[trampoline]);
        // This row's links up are the next row's links down; the other buffer takes the next.
        for (int axis = 0; axis < 3; ++axis) {
            below[axis] = above[axis];
            above[axis] = above[axis] == buffers.vertical_a[axis].data() ? buffers.vertical_b[axis].data()
                                                                         : buffers.vertical_a[axis].data();
        }
    }
}

}  // namespace tramp
