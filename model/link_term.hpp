// Spring–dashpot links of one trampoline: T = k·(L − L0) + c·dL/dt along each link, on both ends
// (docs/physics.md). The grid's links are id–id+1 (horizontal) and id–id+n (vertical), so both families
// are contiguous loops over the node arrays: link tensions go to a scratch array first and are
// scattered in a second loop, which keeps every loop free of cross-iteration writes (vectorises).
#pragma once

#include "model/forces.hpp"

namespace tramp {

class LinkTerm final : public ForceTerm {
public:
    LinkTerm(const TrampolineSpec& trampoline, int trampoline_index, int node_offset, int threads = 1);
    std::string name() const override { return "links"; }
    void accumulate(const State& state, Forces& forces) const override;

    double stiffness() const { return stiffness_; }
    double damping() const { return damping_; }
    double rest_length() const { return rest_length_; }

private:
    int trampoline_;  // index into Forces::link_scratch
    int offset_;
    int n_;
    int threads_;
    double stiffness_;  // N/m
    double damping_;  // N·s/m
    double rest_length_;  // m
};

}  // namespace tramp
