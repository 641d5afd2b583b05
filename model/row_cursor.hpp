// One sweep's walk up consecutive rows of one net (row_sweep.hpp): the forces on each row from
// the links of its row and those to the rows below and above, the constant force and the
// contact pushes, handed to the consumer. It reads rows iy and iy + 1 and writes row iy only, and
// keeps the links iy → iy + 1 for the next row, so two cursors can walk the same net one row
// apart, the second a step later in time (the two-step pass).
#pragma once

#include "model/contact_term.hpp"
#include "model/forces.hpp"

#include <vector>

namespace tramp {

class RowForceConsumer;
class LinkTerm;

// What every row of one net needs, worked out once per sweep.
struct NetRows {
    int n = 0;
    int offset = 0;  // its first node in the state
    const LinkTerm* links = nullptr;  // nullptr: no link force
    const double* base[3] = {};  // its constant force per axis, nullptr where zero throughout
    NetRows(const ForceModel& model, int trampoline);
};

// One cursor's scratch rows, per axis: links ix → ix+1 of the row, padded with a zero in front
// and ending in a zero (ix = n − 1 has no such link); two rows of vertical links (iy − 1 → iy,
// kept from the previous row, and iy → iy + 1); the row's force.
struct RowBuffers {
    std::vector<double> horizontal[3], vertical_a[3], vertical_b[3], force[3];
    void size_for(int n);
};

class RowCursor {
public:
    // Starts at row iy with the links iy − 1 → iy in `below` (n doubles per axis, kept alive by
    // the caller; zeros below the bottom row) and pushes[next_push] the first push at or after it.
    RowCursor(const NetRows& net, RowBuffers& buffers, const double* const below[3],
              const std::vector<ContactPush>& pushes, int iy);
    // Row iy (the cursor's next) to the consumer. `up` gives the links iy → iy + 1 when they
    // cannot be computed now (row iy + 1 belongs to another thread, or lies above the net);
    // nullptr computes them from rows iy and iy + 1 of `state`.
    void advance(State& state, const RowForceConsumer& consumer, const double* const up[3] = nullptr);
    int next_row() const { return iy_; }
    // The links below the next row (those of the last row to the next).
    const double* const* below() const { return below_; }

private:
    const NetRows& net_;
    RowBuffers& buffers_;
    const std::vector<ContactPush>& pushes_;  // may grow while the cursor walks: kept by index
    std::size_t next_push_;
    int iy_;
    const double* below_[3];
    double* spare_[3];  // the vertical buffer not holding `below`
};

// The links from row iy to row iy + 1 of `net` at `state` into out[axis] (n doubles each).
void vertical_links(const NetRows& net, const State& state, int iy, double* const out[3]);

}  // namespace tramp
