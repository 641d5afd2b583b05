// One run of `independent` per physics (validation/shared_runs.hpp): two cases that differ only in
// dt and integrator share it; another engine, other physics or other stages do not.
#include "validation/shared_runs.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

CaseSpec drop(const std::string& name, double dt, const std::string& integrator, double z = 7) {
    CaseSpec c;
    c.name = name;
    c.scene.trampolines = {TrampolineSpec{}};
    c.scene.ball = BallSpec{};
    c.scene.ball->position = Vec3(0, 0, z);
    c.run.dt = dt;
    c.run.integrator = integrator;
    c.run.duration = 3;
    c.engines = {"model", "independent"};
    return c;
}

TEST(SharedRuns, IndependentRunsOncePerPhysics) {
    const CaseSpec fixed = drop("fixed", 1e-3, "symplectic_euler"), adaptive = drop("adaptive", 2e-3, "adaptive"),
                   higher = drop("higher", 1e-3, "symplectic_euler", 8);
    Stages dynamic_only;
    dynamic_only.rest = dynamic_only.loaded = false;
    const std::vector<RunJob> jobs = {{&fixed, "independent", dynamic_only},
                                      {&fixed, "model", {}},
                                      {&adaptive, "model", {}},
                                      {&adaptive, "independent", dynamic_only},
                                      {&higher, "independent", dynamic_only},
                                      {&adaptive, "independent", {}}};
    const std::vector<std::size_t> stands_for = standing_jobs(jobs);
    EXPECT_EQ(stands_for, (std::vector<std::size_t>{0, 1, 2, 0, 4, 5}));
}

}  // namespace
}  // namespace tramp
