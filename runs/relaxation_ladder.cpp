#include "runs/relaxation_ladder.hpp"

namespace tramp {

LadderRelaxation relax_halving_dt(const std::function<std::unique_ptr<Engine>(double)>& build, double dt, long budget,
                                  std::unique_ptr<Engine>& engine, StageHeartbeat* heartbeat) {
    LadderRelaxation ladder;
    for (int halving = 0; halving <= kMaxRelaxationHalvings; ++halving, dt /= 2) {
        std::unique_ptr<Engine> next = build(dt);
        engine = std::move(next);
        ladder.dt = dt;
        ladder.result = relax(*engine, budget - ladder.steps, kSettledSpeed, heartbeat);
        ladder.steps += ladder.result.steps;
        if (!ladder.result.stalled) break;
        if (ladder.steps >= budget) break;
    }
    const RelaxationResult& r = ladder.result;
    ladder.budget_spent = !r.converged && !r.diverged && !r.ball_left_the_net && ladder.steps >= budget;
    return ladder;
}

}  // namespace tramp
