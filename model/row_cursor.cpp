#include "model/row_cursor.hpp"

#include "model/link_kernel.hpp"
#include "model/link_term.hpp"
#include "model/row_sweep.hpp"

#include <algorithm>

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

NetRows::NetRows(const ForceModel& model, int trampoline)
    : n(model.scene().trampolines[trampoline].n),
      offset(model.scene().node_offset(trampoline)),
      links(model.links_of(trampoline)) {
    const NodeArrays& b = model.base_force().node;
    const double* const of[3] = {b.x.data(), b.y.data(), b.z.data()};
    for (int axis = 0; axis < 3; ++axis) base[axis] = model.base_is_zero(axis) ? nullptr : of[axis] + offset;
}

void RowBuffers::size_for(int n) {
    if (static_cast<int>(force[0].size()) == n) return;  // the zero pads are never written
    for (int axis = 0; axis < 3; ++axis) {
        horizontal[axis].assign(n + 1, 0.0);  // [0] is the zero in front, [n] the zero at the end
        vertical_a[axis].resize(n);
        vertical_b[axis].resize(n);
        force[axis].resize(n);
    }
}

RowCursor::RowCursor(const NetRows& net, RowBuffers& buffers, const double* const below[3],
                     const std::vector<ContactPush>& pushes, int iy)
    : net_(net), buffers_(buffers), pushes_(pushes), iy_(iy) {
    const int first = net.offset + iy * net.n;
    next_push_ =
        static_cast<std::size_t>(std::lower_bound(pushes.begin(), pushes.end(), first,
                                                  [](const ContactPush& p, int node) { return p.node < node; }) -
                                 pushes.begin());
    for (int axis = 0; axis < 3; ++axis) {
        below_[axis] = below[axis];
        spare_[axis] = buffers.vertical_a[axis].data();
    }
}

void vertical_links(const NetRows& net, const State& state, int iy, double* const out[3]) {
    const LinkTerm& l = *net.links;
    link_forces(state, net.offset + iy * net.n, net.n, net.n, l.stiffness(), l.damping(), l.rest_length(), out[0],
                out[1], out[2]);
}

void RowCursor::advance(State& state, const RowForceConsumer& consumer, const double* const up_given[3]) {
    const int n = net_.n, row = net_.offset + iy_ * n;
    double* horizontal[3];
    double* force[3];
    const double* up[3];
    for (int axis = 0; axis < 3; ++axis) {
        horizontal[axis] = buffers_.horizontal[axis].data() + 1;  // horizontal[−1] = 0 = horizontal[n − 1]
        force[axis] = buffers_.force[axis].data();
        up[axis] = up_given ? up_given[axis] : spare_[axis];
    }
    if (const LinkTerm* l = net_.links) {
        link_forces(state, row, 1, n - 1, l->stiffness(), l->damping(), l->rest_length(), horizontal[0], horizontal[1],
                    horizontal[2]);
        if (!up_given) vertical_links(net_, state, iy_, spare_);
    }
    for (int axis = 0; axis < 3; ++axis) {
        const double* row_base = net_.base[axis] ? net_.base[axis] + iy_ * n : nullptr;
        if (net_.links)
            row_force(n, row_base, horizontal[axis], up[axis], below_[axis], force[axis]);
        else if (row_base)
            std::copy(row_base, row_base + n, force[axis]);
        else
            std::fill(force[axis], force[axis] + n, 0.0);
    }
    // then contact, as ForceModel::evaluate adds it last.
    for (; next_push_ < pushes_.size() && pushes_[next_push_].node < row + n; ++next_push_) {
        const ContactPush& p = pushes_[next_push_];
        const int i = p.node - row;
        force[0][i] += p.push.x();
        force[1][i] += p.push.y();
        force[2][i] += p.push.z();
    }
    consumer.consume_row(state, row, n, force[0], force[1], force[2]);
    // This row's links up are the next row's links down; the other vertical buffer takes the next.
    for (int axis = 0; axis < 3; ++axis) {
        if (up_given) {
            below_[axis] = up_given[axis];
            spare_[axis] = buffers_.vertical_a[axis].data();  // whichever: neither holds `below`
            continue;
        }
        below_[axis] = spare_[axis];
        spare_[axis] = spare_[axis] == buffers_.vertical_a[axis].data() ? buffers_.vertical_b[axis].data()
                                                                        : buffers_.vertical_a[axis].data();
    }
    ++iy_;
}

}  // namespace tramp
