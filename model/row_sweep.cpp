#include "model/row_sweep.hpp"

#include "model/link_term.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <optional>
#include <stdexcept>

namespace tramp {

namespace {

// In-plane bounds are folded for the next run where the ball is this close (in radii) to a
// net's slab: a ball cannot cover it within the run's one or two steps unless it is fast, and a
// faster one costs the next search a drift pass, never a missed contact.
constexpr double kLookaheadRadii = 2.0;

void merge_into(DriftBounds& merged, const DriftBounds& b) {
    // max and min are exact, so merged bounds equal one pass over all the rows.
    merged.in_plane_u = std::max(merged.in_plane_u, b.in_plane_u);
    merged.in_plane_v = std::max(merged.in_plane_v, b.in_plane_v);
    merged.normal_min = std::min(merged.normal_min, b.normal_min);
    merged.normal_max = std::max(merged.normal_max, b.normal_max);
}

void merge_into(ContactTally& merged, const ContactTally& t) {
    merged.contact_nodes += t.contact_nodes;
    if (merged.first_trampoline < 0) merged.first_trampoline = t.first_trampoline;
}

}  // namespace

void RowSweep::refuse_unknown_terms(const ForceModel& model) const {
    if (!model.row_sweep_covers_every_term())
        throw std::logic_error("row sweep: force term '" + model.terms_unknown_to_row_sweep().front() +
                               "' is not one it evaluates (links, contact, constant); use whole-net passes");
}

// Every slice has two rows or more: the two-step pass leaves a slice's border rows to the end.
int RowSweep::threads_of(const ForceModel& model, int n) const {
    return std::max(1, std::min(model.threads_for(n * n), n / 2));
}

void RowSweep::size_scratch(int threads, int n) {
    if (static_cast<int>(zeros_.size()) < n) zeros_.assign(n, 0.0);  // read only
    if (static_cast<int>(slices_.size()) < threads) slices_.resize(threads);
    // Sized before any pointer into them is taken; written in full before they are read.
    slice_links_.resize(3 * threads);
    for (auto& links : slice_links_)
        if (static_cast<int>(links.size()) != n) links.assign(n, 0.0);
    for (int k = 0; k < threads; ++k) {
        slices_[k].first.size_for(n);
        slices_[k].second.size_for(n);
        slices_[k].bounds = DriftBounds{};
    }
}

void RowSweep::merge_bounds(int t, int threads) {
    DriftBounds& merged = next_bounds_[t];
    merged = slices_[0].bounds;
    for (int k = 1; k < threads; ++k) merge_into(merged, slices_[k].bounds);
}

void RowSweep::run(const ForceModel& model, State& state, const RowForceConsumer& consumer) {
    refuse_unknown_terms(model);
    const bool contact = model.contact() != nullptr;
    find_contacts(model, state, kLookaheadRadii * (contact ? model.scene().ball->radius : 0));
    for (int t = 0; t < static_cast<int>(model.scene().trampolines.size()); ++t)
        sweep_trampoline(model, t, state, consumer);
    if (contact) {
        std::swap(bounds_, next_bounds_);
        bounds_state_ = &state;
        bounds_model_ = &model;
    }
}

void RowSweep::find_contacts(const ForceModel& model, const State& state, double lookahead) {
    const Scene& scene = model.scene();
    const ContactTerm* contact = model.contact();
    const int trampolines = static_cast<int>(scene.trampolines.size());
    if (!contact) {
        pushes_.clear();
    } else {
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
        // The in-plane part is folded for the next sweep only where the ball is within the
        // look-ahead of the slab now. A ball that gets closer within the run costs the search a
        // pass of its own (ContactTerm::window), never a missed contact.
        fold_in_plane_.assign(trampolines, true);
        for (int t = 0; t < trampolines; ++t)
            fold_in_plane_[t] = contact->reaches_slab(state, t, bounds_[t], lookahead);
        next_bounds_.assign(trampolines, DriftBounds{});
    }
    // Summed in the search's order, as ContactTerm::accumulate does.
    ball_force_ = model.base_force().ball;
    for (const ContactPush& p : pushes_.pushes) ball_force_ -= p.push;
}

void RowSweep::sweep_trampoline(const ForceModel& model, int t, State& state, const RowForceConsumer& consumer) {
    const NetRows net(model, t);
    const int n = net.n;
    const int threads = threads_of(model, n);
    size_scratch(threads, n);
    const double* const none[3] = {zeros_.data(), zeros_.data(), zeros_.data()};
    const bool contact = model.contact() != nullptr;
    if (threads == 1) {
        sweep_rows(model, net, t, state, consumer, 0, n, none, none, slices_[0].first, slices_[0].bounds);
        if (contact) next_bounds_[t] = slices_[0].bounds;
        return;
    }
    // The vertical links across each slice boundary are computed before any row moves (the
    // barrier), because the rows on both sides are updated by different threads.
#pragma omp parallel num_threads(threads)
    {
#pragma omp for schedule(static)
        for (int k = 1; k < threads; ++k) {
            double* const out[3] = {slice_links_[3 * k].data(), slice_links_[3 * k + 1].data(),
                                    slice_links_[3 * k + 2].data()};
            if (net.links) vertical_links(net, state, first_row(n, k, threads) - 1, out);
        }
#pragma omp for schedule(static)
        for (int k = 0; k < threads; ++k) {
            auto boundary = [&](int b, const double** out) {
                for (int axis = 0; axis < 3; ++axis)
                    out[axis] = b > 0 && b < threads ? slice_links_[3 * b + axis].data() : none[axis];
            };
            const double *below_first[3], *above_last[3];
            boundary(k, below_first);
            boundary(k + 1, above_last);
            sweep_rows(model, net, t, state, consumer, first_row(n, k, threads), first_row(n, k + 1, threads),
                       below_first, above_last, slices_[k].first, slices_[k].bounds);
        }
    }
    if (contact) merge_bounds(t, threads);
}

void RowSweep::sweep_rows(const ForceModel& model, const NetRows& net, int t, State& state,
                          const RowForceConsumer& consumer, int iy_begin, int iy_end,
                          const double* const below_first[3], const double* const above_last[3], RowBuffers& buffers,
                          DriftBounds& bounds) const {
    const ContactTerm* contact = model.contact();  // without a ball nothing needs the bounds
    RowCursor cursor(net, buffers, below_first, pushes_.pushes, iy_begin);
    DriftBounds folded = bounds;  // stored at the end, as in two_steps_of_slice
    for (int iy = iy_begin; iy < iy_end; ++iy) {
        cursor.advance(state, consumer, iy + 1 == iy_end ? above_last : nullptr);
        if (contact)
            fold_row_drift(contact->plate_frame(t), iy, state, net.offset + iy * net.n, folded, fold_in_plane_[t]);
    }
    bounds = folded;
}

void RowSweep::run_two_steps(const ForceModel& model, State& state, const StepConsumer& consumer) {
    refuse_unknown_terms(model);
    const Scene& scene = model.scene();
    const bool contact = model.contact() != nullptr;
    const int trampolines = static_cast<int>(scene.trampolines.size());
    // The second sweep folds the bounds the next run starts from, decided now.
    find_contacts(model, state, kLookaheadRadii * (contact ? scene.ball->radius : 0));
    consumer.consume_ball(state, ball_force_);  // the second step's pushes need its ball
    if (contact) {
        row_contacts_.clear();
        for (int t = 0; t < trampolines; ++t) row_contacts_.emplace_back(scene, t, state.ball_position);
    }
    ContactTally tally;
    Vec3 ball_force = model.base_force().ball;
    for (int t = 0; t < trampolines; ++t) {
        two_steps_of_trampoline(model, t, state, consumer);
        // Slices in order, pushes in node order within each: the search's order.
        const int slices = slices_of_two_step_pass(model, scene.trampolines[t].n);
        for (int k = 0; k < slices; ++k) {
            for (const ContactPush& p : slices_[k].pushes) ball_force -= p.push;
            merge_into(tally, slices_[k].tally);
        }
    }
    pushes_.pushes.clear();
    pushes_.tally = tally;
    ball_force_ = ball_force;
    consumer.consume_ball(state, ball_force_);
    if (contact) {
        std::swap(bounds_, next_bounds_);
        bounds_state_ = &state;
        bounds_model_ = &model;
    }
}

int RowSweep::slices_of_two_step_pass(const ForceModel& model, int n) const {
    const int threads = threads_of(model, n);
    return threads == 1 ? 1 : std::max(threads, std::min(threads * kSlicesPerThread, n / kRowsPerSlice));
}

void RowSweep::two_steps_of_trampoline(const ForceModel& model, int t, State& state, const RowForceConsumer& consumer) {
    const NetRows net(model, t);
    const int n = net.n;
    const int threads = threads_of(model, n), slices = slices_of_two_step_pass(model, n);
    size_scratch(slices, n);
    for (int k = 0; k < slices; ++k) {
        Slice& s = slices_[k];
        s.begin = first_row(n, k, slices);
        s.end = first_row(n, k + 1, slices);
        s.pushes.clear();
        s.tally = {};
        for (int axis = 0; axis < 3; ++axis) {
            s.below_first[axis] = k > 0 ? slice_links_[3 * k + axis].data() : zeros_.data();
            s.above_last[axis] = k + 1 < slices ? slice_links_[3 * (k + 1) + axis].data() : zeros_.data();
            s.up_from_border[axis].assign(n, 0.0);
        }
    }
    if (slices == 1) {
        two_steps_of_slice(model, net, t, state, consumer, slices_[0]);
    } else {
        if (static_cast<int>(border_scratch_.size()) < threads) border_scratch_.resize(threads);
        for (int k = 0; k < threads; ++k) border_scratch_[k].size_for(n);
        std::atomic<int> next_slice{0}, next_border{1};
        team_.run(threads, [&](int thread) {
            // As in a single step, the links across each slice boundary before any row moves.
            for (int k = 1 + thread; k < slices; k += threads) {
                double* const out[3] = {slice_links_[3 * k].data(), slice_links_[3 * k + 1].data(),
                                        slice_links_[3 * k + 2].data()};
                if (net.links) vertical_links(net, state, slices_[k].begin - 1, out);
            }
            team_.barrier();
            // More slices than threads, taken as threads come free: a thread slowed by the
            // shared machine (or by the ball's rows) holds up the pass by one slice at most.
            for (int k; (k = next_slice.fetch_add(1, std::memory_order_relaxed)) < slices;)
                two_steps_of_slice(model, net, t, state, consumer, slices_[k]);
            team_.barrier();
            for (int k; (k = next_border.fetch_add(1, std::memory_order_relaxed)) < slices;)
                two_steps_of_border(model, net, t, state, consumer, k, border_scratch_[thread]);
        });
    }
    if (model.contact()) merge_bounds(t, slices);
}

void RowSweep::two_steps_of_slice(const ForceModel& model, const NetRows& net, int t, State& state,
                                  const RowForceConsumer& consumer, Slice& s) const {
    const ContactTerm* contact = model.contact();
    const RowContacts* search = contact ? &row_contacts_[t] : nullptr;
    const bool lower_border = s.begin > 0, upper_border = s.end < net.n;
    // The second step's rows here; a border row's needs a row of the next slice between the steps.
    const int second_begin = s.begin + lower_border, second_end = s.end - upper_border;
    const double* const none[3] = {zeros_.data(), zeros_.data(), zeros_.data()};
    RowCursor first(net, s.first, s.below_first, pushes_.pushes, s.begin);
    // The second cursor starts once its first row and the row under it are between the steps.
    std::optional<RowCursor> second;
    // Folded here, stored at the end: the slices sit side by side, and a write per row to a cache
    // line another thread reads stalls both.
    DriftBounds bounds = s.bounds;
    auto advance_second = [&](const double* const up[3]) {
        const int iy = second->next_row();
        second->advance(state, consumer, up);
        if (contact)
            fold_row_drift(contact->plate_frame(t), iy, state, net.offset + iy * net.n, bounds, fold_in_plane_[t]);
    };
    for (int iy = s.begin; iy < s.end; ++iy) {
        const int row = net.offset + iy * net.n;
        first.advance(state, consumer, iy + 1 == s.end ? s.above_last : nullptr);
        if (search) {  // this row's pushes of the second step, while it is in cache
            DriftBounds row_bounds;
            fold_row_drift(search->frame(), iy, state, row, row_bounds, fold_in_plane_[t]);
            search->find(iy, state, row, row_bounds, s.pushes, s.tally);
        }
        if (!second && iy == second_begin) {
            const double* below[3] = {none[0], none[1], none[2]};
            if (lower_border) {
                double* const out[3] = {s.up_from_border[0].data(), s.up_from_border[1].data(),
                                        s.up_from_border[2].data()};
                if (net.links) vertical_links(net, state, s.begin, out);
                for (int axis = 0; axis < 3; ++axis) below[axis] = out[axis];
            }
            second.emplace(net, s.second, below, s.pushes, second_begin);
        }
        // Row iy − 1's second step needs rows iy − 2 … iy between the steps: it can go now.
        if (second && second->next_row() == iy - 1 && iy - 1 < second_end) advance_second(nullptr);
    }
    if (!upper_border) {
        advance_second(none);  // the top row: no links above
    } else {
        for (int axis = 0; axis < 3; ++axis) {
            // The links end − 2 → end − 1 between the steps stay in the second cursor's scratch
            // for the border; with no row of its own the cursor still holds those of the border.
            s.below_last[axis] = second->below()[axis];
        }
    }
    s.bounds = bounds;
}

void RowSweep::BorderScratch::size_for(int n) {
    rows.size_for(n);
    for (auto& links : across)
        if (static_cast<int>(links.size()) != n) links.assign(n, 0.0);
}

void RowSweep::two_steps_of_border(const ForceModel& model, const NetRows& net, int t, State& state,
                                   const RowForceConsumer& consumer, int k, BorderScratch& scratch) {
    const ContactTerm* contact = model.contact();
    const Slice &below = slices_[k - 1], &above = slices_[k];
    const int top_of_below = above.begin - 1;
    double* const across[3] = {scratch.across[0].data(), scratch.across[1].data(), scratch.across[2].data()};
    // Both border rows are still between the steps: the links across them, then each row.
    if (net.links) vertical_links(net, state, top_of_below, across);
    const double* const up_from_border[3] = {above.up_from_border[0].data(), above.up_from_border[1].data(),
                                             above.up_from_border[2].data()};
    RowCursor lower(net, scratch.rows, below.below_last, below.pushes, top_of_below);
    lower.advance(state, consumer, across);
    RowCursor upper(net, scratch.rows, across, above.pushes, above.begin);
    upper.advance(state, consumer, up_from_border);
    if (contact) {
        // Into the slice above's bounds: no other border writes them.
        DriftBounds& bounds = slices_[k].bounds;
        for (int iy : {top_of_below, above.begin})
            fold_row_drift(contact->plate_frame(t), iy, state, net.offset + iy * net.n, bounds, fold_in_plane_[t]);
    }
}

}  // namespace tramp
