// One run of the converged truth's ladder: the case's physics stepped by rk4 at a step
// h with every non-smooth instant located and stepped onto, so that the run converges at rk4's
// own order instead of the order the kinks would leave it.
//
// Why events. The penalty force k_c·(R − |X − C|) is continuous, but its derivative jumps when a
// node enters or leaves the ball; an rk4 step across that instant has a local error of O(h²) in
// the velocity, whose size depends erratically on where in the step the kink falls. Plain rk4 on
// the seed drop therefore converges only at second order with a scatter of ±5e-5 m in apex_1 at
// h ≈ 7e-6 s (measured), which no three-level Richardson extrapolation can see
// through. Stepping exactly onto each kink restores fourth order. The same holds for the release
// of a held ball (a jump in time) and, for the metric only, the apex (apex_k is the highest
// sample, so a sample is put on the instant the ball's vertical velocity changes sign).
#pragma once

#include "runs/trajectory.hpp"
#include "tables/case_table.hpp"

namespace tramp {

struct TruthRunSettings {
    double h = 0;  // grid step (s); substeps land on events
    Vec3 ball_offset = Vec3::Zero();  // added to the ball's start (the perturbation)
};

// The case's scene (the ball moved by `ball_offset`) from t = 0 to exactly c.run.duration: one
// Sample per grid step k·h and one at every event, recorded like a dynamic run's (contacts,
// first trampoline, energy, behind-net test at each sample). The case's dt and integrator are not
// used: the truth is a property of the physics alone. Throws SimulationError when a state goes
// non-finite.
Trajectory truth_run(const CaseSpec& c, const TruthRunSettings& settings);

}  // namespace tramp
