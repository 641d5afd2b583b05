// The measurements behind BulletSettings' defaults and reference/README.md's cost figures.
// Disabled (they print tables and take about a minute; nothing here asserts a timing). Run:
//   build/release/tests/reference/bullet_measure
// Cost is process CPU time (std::clock), less sensitive to other load than wall time.
#include "reference/bullet_engine.hpp"

#include "core/observables.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <limits>

namespace tramp {
namespace {

Scene seed_scene(bool with_ball) {
    Scene scene;
    scene.trampolines.push_back(TrampolineSpec{});
    if (with_ball) scene.ball = BallSpec{};
    return scene;
}

struct DropResult {
    double lateral_kick = 0;  // horizontal ball speed when the first contact phase ends (m/s)
    double apex_1 = -std::numeric_limits<double>::infinity();  // highest z in the first flight (m)
    double lowest = std::numeric_limits<double>::infinity();   // lowest ball z (m)
    double drift = 0;         // horizontal distance from the centre at t = 3 s (m)
    double cpu_seconds = 0;
};

// The seed drop (ball from z = 7 m onto the seed net, 3 s at dt = 1e-3 s).
DropResult seed_drop(const BulletSettings& settings) {
    const Scene scene = seed_scene(true);
    const std::clock_t start = std::clock();
    auto engine = make_bullet_engine(scene, RunSettings{}, settings);
    DropResult r;
    int phase = 0;  // 0 falling, 1 first contact, 2 first flight, 3 later
    for (int k = 0; k < 3000; ++k) {
        engine->step();
        const State& s = engine->state();
        const bool contact = count_contacts(scene, s).nodes > 0;
        r.lowest = std::min(r.lowest, s.ball_position.z());
        if (phase == 0 && contact) phase = 1;
        if (phase == 1 && !contact) {
            phase = 2;
            r.lateral_kick = s.ball_velocity.head<2>().norm();
        }
        if (phase == 2 && contact) phase = 3;
        if (phase == 2) r.apex_1 = std::max(r.apex_1, s.ball_position.z());
    }
    r.drift = engine->state().ball_position.head<2>().norm();
    r.cpu_seconds = double(std::clock() - start) / CLOCKS_PER_SEC;
    return r;
}

// CPU seconds per simulated second for a run of `duration` s.
double cost_per_simulated_second(const Scene& scene, const BulletSettings& settings, double duration) {
    RunSettings run;
    const int steps = static_cast<int>(duration / run.dt + 0.5);
    const std::clock_t start = std::clock();
    auto engine = make_bullet_engine(scene, run, settings);
    for (int k = 0; k < steps; ++k) engine->step();
    return double(std::clock() - start) / CLOCKS_PER_SEC / duration;
}

TEST(BulletMeasure, SdfVoxelSize) {
    std::printf("seed drop: voxel (m), lateral kick (m/s), apex_1 (m), lowest z (m), drift at 3 s (m), CPU (s)\n");
    for (double voxel : {0.25, 0.05, 0.01, 0.005, 0.002, 0.001, 0.0005}) {
        BulletSettings settings;
        settings.sdf_voxel_size = voxel;
        const DropResult r = seed_drop(settings);
        std::printf("%g, %.4g, %.5f, %.5f, %.4g, %.3f\n", voxel, r.lateral_kick, r.apex_1, r.lowest,
                    r.drift, r.cpu_seconds);
    }
    // A dense net (41×41 at 0.1 m) under the ball: ~1600 nodes inside the sphere's bounding box
    // query the field every step, so here the voxel size costs.
    Scene dense = seed_scene(true);
    dense.trampolines[0].n = 41;
    dense.trampolines[0].spacing = 0.1;
    dense.ball->position = Vec3(0, 0, 2.3);
    std::printf("dense net n=41 spacing 0.1, ball from z=2.3: voxel (m), CPU s per simulated s\n");
    for (double voxel : {0.005, 0.002, 0.001, 0.0005}) {
        BulletSettings settings;
        settings.sdf_voxel_size = voxel;
        std::printf("%g, %.3f\n", voxel, cost_per_simulated_second(dense, settings, 1.0));
    }
}

TEST(BulletMeasure, CollisionMargin) {
    std::printf("seed drop: margin (m), apex_1 (m), lowest z (m)\n");
    for (double margin : {1e-2, 3e-3, 1e-3, 1e-4, 1e-5}) {
        BulletSettings settings;
        settings.collision_margin = margin;
        const DropResult r = seed_drop(settings);
        std::printf("%g, %.5f, %.5f\n", margin, r.apex_1, r.lowest);
    }
}

TEST(BulletMeasure, CostPerSimulatedSecond) {
    std::printf("n, spacing (m), ball, CPU s per simulated s\n");
    for (int n : {7, 101}) {
        Scene net_only = seed_scene(false);
        net_only.trampolines[0].n = n;
        Scene with_ball = seed_scene(true);
        with_ball.trampolines[0].n = n;
        with_ball.ball->position = Vec3(0, 0, 2.3);  // in contact after ~0.1 s
        const double duration = n > 50 ? 1.0 : 3.0;
        std::printf("%d, 1, none, %.4f\n", n, cost_per_simulated_second(net_only, {}, duration));
        std::printf("%d, 1, in contact, %.4f\n", n, cost_per_simulated_second(with_ball, {}, duration));
    }
}

}  // namespace
}  // namespace tramp
