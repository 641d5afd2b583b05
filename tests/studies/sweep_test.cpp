// tramp sweep on the seed drop, two integrators, two dts: the points it reports are consistent
// with the reference it extrapolated, the seed scheme converges, and the reference is cached.
#include "studies/sweep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace tramp {
namespace {

CaseSpec seed_drop() {
    CaseSpec c;
    c.name = "seed_drop";
    c.scene_name = "seed";
    c.scene.trampolines = {TrampolineSpec{}};
    c.scene.ball = BallSpec{};
    c.run.dt = 1e-3;
    c.run.duration = 3.0;  // past the first apex after the bounce (about 2.1 s)
    c.engines = {"model"};
    return c;
}

const WorkPrecisionRow* point(const std::vector<WorkPrecisionRow>& points, const std::string& integrator, double dt,
                              const std::string& metric) {
    for (const auto& p : points)
        if (p.integrator == integrator && std::abs(p.dt - dt) < 1e-12 && p.metric == metric) return &p;
    return nullptr;
}

TEST(Sweep, SeedDropPointsConvergeAgainstACachedReference) {
    const auto cache = std::filesystem::temp_directory_path() / "tramp_sweep_test_cache";
    std::filesystem::remove_all(cache);
    SweepOptions options;
    options.integrators = {"symplectic_euler", "contact_substep"};
    options.dt_factors = {1, 0.5};
    options.with_judges = false;
    options.repeats = 1;
    options.min_repeat_seconds = 0;
    const auto points = sweep_case(seed_drop(), cache, options);

    for (const char* integrator : {"symplectic_euler", "contact_substep"})
        for (double dt : {1e-3, 5e-4})
            for (const char* metric : {"apex_1", "contact_duration_1", "trajectory_rms"}) {
                const WorkPrecisionRow* p = point(points, integrator, dt, metric);
                ASSERT_NE(p, nullptr) << integrator << " " << dt << " " << metric;
                EXPECT_GT(p->cpu_seconds, 0.0);
                // No discretised run lands exactly on the extrapolated reference: an error of 0
                // would mean a run was compared with itself.
                EXPECT_GT(p->error, 0.0);
                if (std::string(metric) != "trajectory_rms") {  // error is relative to the reference
                    EXPECT_NEAR(p->error, std::abs(p->value - p->reference) / std::abs(p->reference), 1e-12);
                } else {  // the RMS difference over one height scale of the reference, the same for all
                    const WorkPrecisionRow* first = point(points, "symplectic_euler", 1e-3, "trajectory_rms");
                    EXPECT_NEAR(p->value / p->error, first->value / first->error, 1e-12 * first->value / first->error);
                }
            }
    const WorkPrecisionRow* coarse = point(points, "symplectic_euler", 1e-3, "apex_1");
    const WorkPrecisionRow* fine = point(points, "symplectic_euler", 5e-4, "apex_1");
    // First order: halving dt roughly halves the error; at least it shrinks.
    EXPECT_LT(fine->error, coarse->error);
    // The reference is converged far below the errors it judges (rk4 to dt/64 with a GCI).
    EXPECT_LT(coarse->reference_error, 0.01 * coarse->error * std::abs(coarse->reference));
    // The subcycled scheme is the accurate one at the same dt (within 0.5%, the accuracy target).
    EXPECT_LT(point(points, "contact_substep", 1e-3, "apex_1")->error, 0.005);

    auto cached_files = [&] {
        std::vector<std::pair<std::string, std::filesystem::file_time_type>> files;
        for (const auto& entry : std::filesystem::directory_iterator(cache))
            files.emplace_back(entry.path().filename().string(), entry.last_write_time());
        std::sort(files.begin(), files.end());
        return files;
    };
    const auto before = cached_files();
    ASSERT_FALSE(before.empty());
    // A second sweep reuses the cached reference: the same value, and no file rewritten.
    const auto again = sweep_case(seed_drop(), cache, options);
    EXPECT_DOUBLE_EQ(point(again, "symplectic_euler", 1e-3, "apex_1")->reference, coarse->reference);
    EXPECT_EQ(cached_files(), before);
    std::filesystem::remove_all(cache);
}

}  // namespace
}  // namespace tramp
