// The measurements behind BulletSettings' and BulletNativeSettings' defaults and the tables of
// reference/README.md. A tool, not a test: it prints tables, asserts nothing and takes a few
// minutes. Run all, or the tables named:
//   build/release/tests/reference/bullet_measure [BounceStudy]...
// Cost is process CPU time (std::clock), less sensitive to other load than wall time.
#include "core/observables.hpp"
#include "reference/bullet_engine.hpp"
#include "runs/engine_factory.hpp"
#include "runs/metrics.hpp"
#include "tables/case_table.hpp"
#include "tests/support/measurements.hpp"
#include "tests/support/test_scenes.hpp"
#include "truth/convergence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

namespace tramp {
namespace {

using test::seed_scene;  // the seed net and ball (tests/support/test_scenes.hpp)

// The drop "a new user would try": nothing in it was tuned to any engine.
Scene other_drop() {
    Scene scene;
    TrampolineSpec t;
    t.n = 9;
    t.spacing = 0.75;
    t.node_mass = 0.08;
    t.stiffness = 400;
    t.damping = 6;
    scene.trampolines = {t};
    BallSpec b;
    b.mass = 0.7;
    b.radius = 1.2;
    b.position = Vec3(0, 0, 4);
    b.contact_stiffness = 7e4;
    scene.ball = b;
    return scene;
}

const CaseSpec& project_case(const std::string& name) {
    static const CaseLibrary library = load_cases(std::filesystem::path(TRAMP_SOURCE_DIR) / "cases");
    return library.find(name);
}

using EngineMaker = std::function<std::unique_ptr<Engine>(const Scene&, const RunSettings&)>;

struct NamedEngine {
    const char* label;
    EngineMaker make;
};

std::vector<NamedEngine> all_engines() {
    BulletSettings implicit;
    implicit.link_damping = BulletLinkDamping::bullet_implicit;
    return {
        {"model", [](const Scene& s, const RunSettings& r) { return make_engine("model", s, r); }},
        {"bullet", [](const Scene& s, const RunSettings& r) { return make_bullet_engine(s, r); }},
        {"bullet (Bullet's implicit damping)",
         [implicit](const Scene& s, const RunSettings& r) { return make_bullet_engine(s, r, implicit); }},
        {"bullet_native", [](const Scene& s, const RunSettings& r) { return make_bullet_native_engine(s, r); }},
    };
}

// apex_1 and contact_duration_1 by the suite's own definitions (docs/metrics.md).
struct Bounce {
    double apex_1 = NAN, contact_duration_1 = NAN, cpu_seconds = 0;
};

Bounce bounce(const EngineMaker& make, const Scene& scene, double dt, double duration) {
    RunSettings run;
    run.dt = dt;
    const std::clock_t start = std::clock();
    auto engine = make(scene, run);
    Trajectory trajectory;
    auto record = [&] {
        const State& s = engine->state();
        const ContactCount c = engine->contacts();
        trajectory.push_back(
            {s.time, s.ball_position, s.ball_velocity, c.nodes, c.first_trampoline, energy(scene, s).total(), false});
    };
    record();
    const long steps = std::lround(duration / dt);
    for (long k = 0; k < steps; ++k) {
        engine->step();
        record();
    }
    Bounce b;
    b.cpu_seconds = double(std::clock() - start) / CLOCKS_PER_SEC;
    const Metrics m = dynamic_metrics(trajectory);
    if (auto v = find_metric(m, "apex_1")) b.apex_1 = *v;
    if (auto v = find_metric(m, "contact_duration_1")) b.contact_duration_1 = *v;
    return b;
}

// apex_1 and contact_duration_1 of every engine over a range of dt (the last three halving),
// each engine's Richardson extrapolation from its three finest steps (truth/convergence.hpp), and
// apex_1's relative error against `converged`, the independent implementation's dt → 0 value
// (docs/engines.md).
void bounce_table(const char* title, const Scene& scene, double duration, const std::vector<double>& dts,
                  double converged) {
    std::printf(
        "\n%s\n| engine | dt (s) | apex_1 (m) | apex_1 vs %.5f | contact_duration_1 (s) | CPU (s) |\n"
        "| --- | --- | --- | --- | --- | --- |\n",
        title, converged);
    for (const NamedEngine& e : all_engines()) {
        std::vector<Bounce> rows;
        for (double dt : dts) {
            rows.push_back(bounce(e.make, scene, dt, duration));
            std::printf("| %s | %g | %.5f | %+.3f%% | %.4f | %.2f |\n", e.label, dt, rows.back().apex_1,
                        100 * (rows.back().apex_1 / converged - 1), rows.back().contact_duration_1,
                        rows.back().cpu_seconds);
            std::fflush(stdout);
        }
        const std::size_t n = rows.size();
        const Extrapolation apex = richardson(rows[n - 3].apex_1, rows[n - 2].apex_1, rows[n - 1].apex_1);
        const Extrapolation duration_1 =
            richardson(rows[n - 3].contact_duration_1, rows[n - 2].contact_duration_1, rows[n - 1].contact_duration_1);
        char order[64] = "not monotone: the finest";
        if (apex.observed_order) std::snprintf(order, sizeof order, "observed order %.2g", *apex.observed_order);
        std::printf("| %s | → 0 (Richardson, %s) | %.5f ± %.1g | %+.3f%% | %.4f ± %.1g | |\n", e.label, order,
                    apex.value, apex.error_estimate, 100 * (apex.value / converged - 1), duration_1.value,
                    duration_1.error_estimate);
    }
}

void BounceStudy() {
    bounce_table("seed_drop (seed net, ball 1 kg r 2 m from z = 7 m)", seed_scene(true), 2.0,
                 {1e-3, 2e-4, 1e-4, 5e-5, 2.5e-5}, 5.08743);
    bounce_table("9×9 drop (spacing 0.75, node 0.08 kg, k 400, c 6; ball 0.7 kg r 1.2 m from z = 4 m, k_c 7e4)",
                 other_drop(), 2.0, {1e-3, 2.5e-4, 1e-4, 5e-5, 2.5e-5}, 1.87603);
}

// Scenes nobody tuned: n, spacing, masses, stiffness, damping, rest length, tilt and
// ball drawn at random (fixed seed), the ball dropped a little off the plate's centre along its
// normal. apex_1 and contact_duration_1 of the model and `bullet` at the same dt = 1e-4 s.
void UntunedScenes() {
    std::mt19937 random(11);
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(random); };
    std::printf(
        "| n | spacing | node_mass | k | c | rest | theta_x | ball m, r, k_c | model apex_1 | bullet apex_1 | rel. "
        "diff | model cd_1 | bullet cd_1 |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for (int i = 0; i < 8; ++i) {
        TrampolineSpec t;
        t.n = 5 + static_cast<int>(uniform(0, 8));
        t.spacing = uniform(0.4, 1.2);
        t.node_mass = uniform(0.03, 0.2);
        t.stiffness = uniform(200, 1000);
        t.damping = uniform(1, 15);
        t.rest_length = uniform(0, 0.8) * t.spacing;
        t.theta_x = uniform(-0.4, 0.4);
        Scene scene;
        scene.trampolines = {t};
        BallSpec b;
        b.mass = uniform(0.3, 2);
        b.radius = uniform(0.8, 2) * t.spacing;
        b.contact_stiffness = uniform(2e4, 1e5);
        b.position =
            t.to_world(uniform(-0.3, 0.3) * t.spacing, uniform(-0.3, 0.3) * t.spacing, b.radius + uniform(1, 4));
        scene.ball = b;
        const Bounce model = bounce(all_engines()[0].make, scene, 1e-4, 2.0);
        const Bounce penalty = bounce(all_engines()[1].make, scene, 1e-4, 2.0);
        std::printf(
            "| %d | %.3f | %.3f | %.0f | %.1f | %.3f | %.3f | %.2f, %.2f, %.0f | %.6f | %.6f | %.1e | %.4f | %.4f |\n",
            t.n, t.spacing, t.node_mass, t.stiffness, t.damping, t.rest_length, t.theta_x, b.mass, b.radius,
            b.contact_stiffness, model.apex_1, penalty.apex_1, std::abs(penalty.apex_1 / model.apex_1 - 1),
            model.contact_duration_1, penalty.contact_duration_1);
        std::fflush(stdout);
    }
}

// How deep fixed nodes get into the ball (fraction of its radius), and when; for bullet_native
// also the deepest free node. bullet_native runs with its pass-through guard at 99.9%, so the
// run goes on past the pass-through.
void FixedNodeDepth() {
    BulletNativeSettings lax;
    lax.fixed_node_depth = 0.999;
    const std::vector<std::pair<const char*, EngineMaker>> engines = {
        {"bullet", [](const Scene& s, const RunSettings& r) { return make_bullet_engine(s, r); }},
        {"bullet_native", [lax](const Scene& s, const RunSettings& r) { return make_bullet_native_engine(s, r, lax); }},
    };
    std::printf(
        "| case | engine | deepest fixed node (fraction of radius) | at t (s) | deepest free node | at t (s) |\n"
        "| --- | --- | --- | --- | --- | --- |\n");
    for (const char* name : {"seed_drop", "seed_drop_fine", "seed_offcentre", "seed_four", "hard_boundary",
                             "hard_grazing", "hard_fast", "hard_heavy_10"}) {
        const CaseSpec& c = project_case(name);
        for (const auto& [label, make] : engines) {
            auto engine = make(c.scene, c.run);
            const double r = c.scene.ball->radius;
            double fixed_depth = -INFINITY, fixed_t = 0, free_depth = -INFINITY, free_t = 0;
            const long steps = std::lround(c.run.duration / c.run.dt);
            for (long k = 0; k < steps; ++k) {
                engine->step();
                const State& s = engine->state();
                for (int t = 0; t < static_cast<int>(c.scene.trampolines.size()); ++t) {
                    const TrampolineSpec& spec = c.scene.trampolines[t];
                    for (int iy = 0; iy < spec.n; ++iy)
                        for (int ix = 0; ix < spec.n; ++ix) {
                            const int i = c.scene.node_offset(t) + ix + spec.n * iy;
                            const double depth = 1 - (s.position.at(i) - s.ball_position).norm() / r;
                            if (spec.is_boundary(ix, iy) && depth > fixed_depth) fixed_depth = depth, fixed_t = s.time;
                            if (!spec.is_boundary(ix, iy) && depth > free_depth) free_depth = depth, free_t = s.time;
                        }
                }
            }
            std::printf("| %s | %s | %.4g | %.3f | %.4g | %.3f |\n", name, label, fixed_depth, fixed_t, free_depth,
                        free_t);
            std::fflush(stdout);
        }
    }
}

struct DropResult {
    double lateral_kick = 0;  // horizontal ball speed when the first contact phase ends (m/s)
    double apex_1 = -std::numeric_limits<double>::infinity();  // highest z in the first flight (m)
    double lowest = std::numeric_limits<double>::infinity();  // lowest ball z (m)
    double drift = 0;  // horizontal distance from the centre at t = 3 s (m)
    double cpu_seconds = 0;
};

// The seed drop (ball from z = 7 m onto the seed net, 3 s at dt = 1e-3 s) in bullet_native.
DropResult seed_drop(const BulletNativeSettings& settings) {
    const Scene scene = seed_scene(true);
    const std::clock_t start = std::clock();
    auto engine = make_bullet_native_engine(scene, RunSettings{}, settings);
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

void SdfVoxelSize() {
    std::printf(
        "bullet_native seed drop: voxel (m), lateral kick (m/s), apex_1 (m), lowest z (m), drift at 3 s (m), CPU "
        "(s)\n");
    for (double voxel : {0.25, 0.05, 0.01, 0.005, 0.002, 0.001, 0.0005}) {
        BulletNativeSettings settings;
        settings.sdf_voxel_size = voxel;
        const DropResult r = seed_drop(settings);
        std::printf("%g, %.4g, %.5f, %.5f, %.4g, %.3f\n", voxel, r.lateral_kick, r.apex_1, r.lowest, r.drift,
                    r.cpu_seconds);
    }
    // A dense net (41×41 at 0.1 m) under the ball: ~1600 nodes inside the sphere's bounding box
    // query the field every step, so here the voxel size costs.
    Scene dense = seed_scene(true);
    dense.trampolines[0].n = 41;
    dense.trampolines[0].spacing = 0.1;
    dense.ball->position = Vec3(0, 0, 2.3);
    std::printf("dense net n=41 spacing 0.1, ball from z=2.3: voxel (m), CPU s per simulated s\n");
    for (double voxel : {0.005, 0.002, 0.001, 0.0005}) {
        BulletNativeSettings settings;
        settings.sdf_voxel_size = voxel;
        const std::clock_t start = std::clock();
        auto engine = make_bullet_native_engine(dense, RunSettings{}, settings);
        for (int k = 0; k < 1000; ++k) engine->step();
        std::printf("%g, %.3f\n", voxel, double(std::clock() - start) / CLOCKS_PER_SEC);
    }
}

void CollisionMargin() {
    std::printf("bullet_native seed drop: margin (m), apex_1 (m), lowest z (m)\n");
    for (double margin : {1e-2, 3e-3, 1e-3, 1e-4, 1e-5}) {
        BulletNativeSettings settings;
        settings.collision_margin = margin;
        const DropResult r = seed_drop(settings);
        std::printf("%g, %.5f, %.5f\n", margin, r.apex_1, r.lowest);
    }
}

// CPU seconds per simulated second at dt = 1e-3 s, seed parameters and spacing 1 m.
void CostPerSimulatedSecond() {
    std::printf("| engine | n | ball | CPU s per simulated s |\n| --- | --- | --- | --- |\n");
    for (const NamedEngine& e : all_engines()) {
        if (std::string(e.label) == "model") continue;
        for (int n : {7, 101}) {
            for (bool in_contact : {false, true}) {
                Scene scene = seed_scene(in_contact);
                scene.trampolines[0].n = n;
                if (in_contact) scene.ball->position = Vec3(0, 0, 2.3);  // in contact after ~0.1 s
                const double duration = n > 50 ? 1.0 : 3.0;
                const std::clock_t start = std::clock();
                auto engine = e.make(scene, RunSettings{});
                for (long k = 0; k < std::lround(duration / 1e-3); ++k) engine->step();
                std::printf("| %s | %d | %s | %.4f |\n", e.label, n, in_contact ? "in contact" : "none",
                            double(std::clock() - start) / CLOCKS_PER_SEC / duration);
                std::fflush(stdout);
            }
        }
    }
}

}  // namespace
}  // namespace tramp

int main(int argc, char** argv) {
    return tramp::measure::run_measurements(argc, argv,
                                            {
                                                {"BounceStudy", tramp::BounceStudy},
                                                {"UntunedScenes", tramp::UntunedScenes},
                                                {"FixedNodeDepth", tramp::FixedNodeDepth},
                                                {"SdfVoxelSize", tramp::SdfVoxelSize},
                                                {"CollisionMargin", tramp::CollisionMargin},
                                                {"CostPerSimulatedSecond", tramp::CostPerSimulatedSecond},
                                            });
}
