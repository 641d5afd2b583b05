// The independent engine's integration: Boost.Odeint's error-controlled Dormand–Prince 5(4) with
// its dense output. The penalty force has a kink wherever a node enters or leaves the ball, and a
// step across a kink loses the scheme's order, so every such instant is located on the dense output
// to kEventPrecision by bisection of the gaps |X − C| − R; a step that straddles one is rejected and
// the integration goes to the instant and restarts there. The release of a held ball, a free
// net's probe instants k·duration/8 and the end of the run are stopped on exactly. Apexes (the
// ball's vz crossing 0 downwards in flight) are located on the dense output the same way; they are
// no kink, so no step stops there.
#pragma once

#include "core/scene.hpp"
#include "independent/observation.hpp"

namespace tramp::independent {

// Width (s) of the bracket a contact change or an apex is located to.
inline constexpr double kEventPrecision = 1e-12;

// Odeint's error control: a step is accepted when its error estimate is within
// absolute + relative·|y| on every component (m, m/s).
struct Tolerances {
    double absolute, relative;
};

struct IntegrationCount {
    long steps = 0;  // accepted Dormand–Prince steps
    long events = 0;  // contact changes stopped on
    StateVector final_state;  // at the run's end
};

// Integrates `scene` for `duration` s, telling `observer` what it sees; throws SimulationError when
// the state stops being finite.
IntegrationCount integrate_with_events(const Scene& scene, double duration, Tolerances tolerances, Observer& observer);

}  // namespace tramp::independent
