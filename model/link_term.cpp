#include "model/link_term.hpp"

#include "model/link_kernel.hpp"

#include <algorithm>
#include <cmath>

namespace tramp {

namespace {

// One force component in one pass: node i gets +link i and −link i−1 horizontally, +link i and
// −link i−n vertically. Both buffers are padded with zeros (horizontal[−1], the row ends,
// vertical[−n..−1] and past the last vertical link), so every node takes the same expression.
void scatter(int nodes, int n, const double* __restrict horizontal, const double* __restrict vertical,
             double* __restrict force) {
    for (int i = 0; i < nodes; ++i) force[i] += (horizontal[i] - horizontal[i - 1]) + (vertical[i] - vertical[i - n]);
}

}  // namespace

LinkTerm::LinkTerm(const TrampolineSpec& t, int trampoline_index, int node_offset, int threads)
    : trampoline_(trampoline_index),
      offset_(node_offset),
      n_(t.n),
      threads_(threads),
      stiffness_(t.stiffness),
      damping_(t.damping),
      rest_length_(t.rest_length) {}

namespace {

// The pads are zeroed once, when the scratch is sized; the loops below never write them.
LinkScratch& sized_scratch(Forces& forces, int trampoline, int n) {
    if (static_cast<int>(forces.link_scratch.size()) <= trampoline) forces.link_scratch.resize(trampoline + 1);
    LinkScratch& scratch = forces.link_scratch[trampoline];
    if (scratch.horizontal.size() != n * n + 1) {
        scratch.horizontal.resize(n * n + 1);
        scratch.horizontal.set_zero();
        scratch.vertical.resize(n * n + n);
        scratch.vertical.set_zero();
    }
    return scratch;
}

}  // namespace

void LinkTerm::accumulate(const State& state, Forces& forces) const {
    const int nodes = n_ * n_;
    const int n = n_;
    LinkScratch& scratch = sized_scratch(forces, trampoline_, n);
    double* hx = scratch.horizontal.x.data() + 1;  // hx[i]: link i → i+1
    double* hy = scratch.horizontal.y.data() + 1;
    double* hz = scratch.horizontal.z.data() + 1;
    double* vx = scratch.vertical.x.data() + n;  // vx[i]: link i → i+n, zero for i < 0 and i ≥ nodes − n
    double* vy = scratch.vertical.y.data() + n;
    double* vz = scratch.vertical.z.data() + n;
    // Threads take contiguous slices of the links, then (after the implicit barrier) of the nodes.
    const int threads = threads_for_net(threads_, nodes);
    const int slices = threads;
    auto slice = [&](int count, int k) { return std::pair<int, int>{count * k / slices, count * (k + 1) / slices}; };
    // Entering the OpenMP runtime costs microseconds even with if(false), longer than a whole step
    // of a small net: one thread runs the same slices without it.
    auto link_slice = [&](int k) {
        // One loop over i → i+1 for every i; the wrap-around pairs (ix = n−1 → next row) are
        // not links and are zeroed below, which is cheaper than breaking the loop at row ends.
        const auto [h_begin, h_end] = slice(nodes - 1, k);
        link_forces(state, offset_ + h_begin, 1, h_end - h_begin, stiffness_, damping_, rest_length_, hx + h_begin,
                    hy + h_begin, hz + h_begin);
        for (int i = h_begin + (n - 1 - h_begin % n); i < h_end; i += n) hx[i] = hy[i] = hz[i] = 0.0;
        const auto [v_begin, v_end] = slice(nodes - n, k);
        link_forces(state, offset_ + v_begin, n, v_end - v_begin, stiffness_, damping_, rest_length_, vx + v_begin,
                    vy + v_begin, vz + v_begin);
    };
    auto scatter_slice = [&](int k) {
        const auto [begin, end] = slice(nodes, k);
        scatter(end - begin, n, hx + begin, vx + begin, forces.node.x.data() + offset_ + begin);
        scatter(end - begin, n, hy + begin, vy + begin, forces.node.y.data() + offset_ + begin);
        scatter(end - begin, n, hz + begin, vz + begin, forces.node.z.data() + offset_ + begin);
    };
    if (threads == 1) {
        link_slice(0);
        scatter_slice(0);
        return;
    }
#pragma omp parallel num_threads(threads)
    {
#pragma omp for schedule(static)
        for (int k = 0; k < slices; ++k) link_slice(k);
#pragma omp for schedule(static)
        for (int k = 0; k < slices; ++k) scatter_slice(k);
    }
}

}  // namespace tramp
