// The measurements behind mujoco/README.md. A tool, not a test: it prints tables and asserts
// nothing about speed (the heavy runs, n = 71 loads 1.7 GB, take minutes). Run:
//   build/release/tests/mujoco/mujoco_measure [Cost]...
// Cost is process CPU time (std::clock), less sensitive to other load than wall time.
#include "core/observables.hpp"
#include "exact/equilibrium.hpp"
#include "mujoco/mujoco_engine.hpp"
#include "runs/metrics.hpp"
#include "runs/relaxation.hpp"
#include "runs/static_problem.hpp"
#include "studies/bench.hpp"
#include "tests/support/measurements.hpp"
#include "tests/support/test_scenes.hpp"

#include <cstdio>
#include <ctime>

namespace tramp {
namespace {

using test::seed_scene;  // the seed net and ball (tests/support/test_scenes.hpp)

double cpu_now() { return double(std::clock()) / CLOCKS_PER_SEC; }

struct Drop {
    double apex_1 = 0, contact_duration_1 = 0, cpu = 0;
    int chatter = 0;  // contact → no contact transitions inside the first (merged) contact phase
};

Drop seed_drop(const std::string& integrator, double dt, const MujocoSettings& settings = {}) {
    const Scene scene = seed_scene(true);
    RunSettings run;
    run.dt = dt;
    run.integrator = integrator;
    const double start = cpu_now();
    auto engine = make_mujoco_engine(scene, run, settings);
    Trajectory trajectory;
    const long steps = std::lround(2.2 / dt);  // past the first apex (~1.9 s)
    auto sample = [&] {
        const State& s = engine->state();
        const ContactCount c = engine->contacts();
        trajectory.push_back({s.time, s.ball_position, s.ball_velocity, c.nodes, c.first_trampoline, 0.0, false});
    };
    sample();
    for (long k = 0; k < steps; ++k) {
        engine->step();
        sample();
    }
    Drop d;
    d.cpu = cpu_now() - start;
    const Metrics m = dynamic_metrics(trajectory);
    d.apex_1 = find_metric(m, "apex_1").value_or(NAN);
    d.contact_duration_1 = find_metric(m, "contact_duration_1").value_or(NAN);
    const auto phases = contact_phases(trajectory);
    if (!phases.empty())
        for (std::size_t i = phases[0].begin + 1; i < phases[0].end; ++i)
            d.chatter += trajectory[i - 1].contacts > 0 && trajectory[i].contacts == 0;
    return d;
}

void StaticMetricsAgainstExact() {
    RunSettings run;  // dt 1e-3, symplectic Euler
    auto relaxed = [&](const Scene& problem) {
        auto engine = make_mujoco_engine(problem, run);
        const RelaxationResult r = relax(*engine, 1'000'000);
        std::printf("  relaxation: converged %d after %ld steps\n", r.converged, r.steps);
        return measure_static(problem, engine->state());
    };
    for (double rest_length : {0.0, 0.5}) {
        Scene scene = seed_scene(true);
        scene.trampolines[0].rest_length = rest_length;
        const Scene rest = rest_problem(scene);
        const Scene loaded = *loaded_problem(scene);
        const StaticMeasures exact_rest = measure_static(rest, solve_equilibrium(rest).state);
        const StaticMeasures exact_loaded = measure_static(loaded, solve_equilibrium(loaded).state);
        const StaticMeasures m_rest = relaxed(rest);
        const StaticMeasures m_loaded = relaxed(loaded);
        std::printf("rest_length %g\n", rest_length);
        std::printf("  rest_sag    exact %.14g  mujoco %.14g  rel %.2e\n", exact_rest.sag, m_rest.sag,
                    std::abs(m_rest.sag / exact_rest.sag - 1));
        std::printf("  loaded_sag  exact %.14g  mujoco %.14g  rel %.2e\n", exact_loaded.sag, m_loaded.sag,
                    std::abs(m_loaded.sag / exact_loaded.sag - 1));
        std::printf("  ball_rest_z exact %.14g  mujoco %.14g  rel %.2e\n", exact_loaded.ball_height,
                    m_loaded.ball_height, std::abs(m_loaded.ball_height / exact_loaded.ball_height - 1));
    }
}

void SeedDropApex() {
    std::printf(
        "seed drop: integrator, dt (s), apex_1 (m), rel. to 5.08743, contact_duration_1 (s), chatter, CPU (s)\n");
    auto row = [](const char* integrator, double dt, const MujocoSettings& settings = {}, const char* note = "") {
        const Drop d = seed_drop(integrator, dt, settings);
        std::printf("%s %s, %g, %.9f, %+.2e, %.5f, %d, %.2f\n", integrator, note, dt, d.apex_1, d.apex_1 / 5.08743 - 1,
                    d.contact_duration_1, d.chatter, d.cpu);
        return d.apex_1;
    };
    for (double dt : {1e-3, 1e-4, 1e-5}) row("symplectic_euler", dt);
    for (double dt : {2e-4, 1e-4, 5e-5, 2.5e-5, 1e-5}) row("rk4", dt);
    MujocoSettings cg;
    cg.solver = MujocoSolver::cg;
    const double newton_euler = row("symplectic_euler", 1e-3), cg_euler = row("symplectic_euler", 1e-3, cg, "(CG)");
    const double newton_rk4 = row("rk4", 1e-4), cg_rk4 = row("rk4", 1e-4, cg, "(CG)");
    std::printf("CG - Newton: Euler dt 1e-3 %.2e m, RK4 dt 1e-4 %.2e m\n", cg_euler - newton_euler,
                cg_rk4 - newton_rk4);
}

// node-steps per CPU second on tramp bench's scenes (the seed's 6 m square, spacing 6/(n − 1)):
// no ball, and the ball held pressed 5 cm into the centre.
void Cost() {
    std::printf(
        "n, spacing, integrator, ball, solver, load (s), mjData buffer (MB), stack (MB), node-steps/s, max stack used "
        "(MB)\n");
    for (int n : {7, 31, 71}) {
        for (BenchBall ball : {BenchBall::none, BenchBall::in_contact}) {
            for (const char* integrator : {"symplectic_euler", "rk4"}) {
                if (n == 71 && std::string(integrator) == "rk4") continue;
                Scene scene = bench_scene(n, ball);
                // The bench's 6 m square at n = 71 (spacing 0.086 m) needs 1861 contact rows
                // for a 2 m ball: above the 2 GB limit. Then the seed spacing, 1 m.
                if (!mujoco_refusal(scene).empty()) scene.trampolines[0].spacing = 1.0;
                RunSettings run;
                run.dt = 1e-4;
                run.integrator = integrator;
                double start = cpu_now();
                auto engine = make_mujoco_engine(scene, run);
                const double load = cpu_now() - start;
                const long steps = std::max<long>(20, static_cast<long>(3e6 / (n * n)));
                start = cpu_now();
                for (long k = 0; k < steps; ++k) engine->step();
                const double seconds = cpu_now() - start;
                const MujocoIntrospection info = introspect_mujoco_engine(*engine);
                std::printf("%d, %.3g, %s, %s, %s, %.2f, %.0f, %.0f, %.3g, %.1f\n", n, scene.trampolines[0].spacing,
                            integrator, ball == BenchBall::none ? "none" : "in contact", info.solver.c_str(), load,
                            info.nbuffer / 1048576.0, info.nstack * 8 / 1048576.0, double(n) * n * steps / seconds,
                            info.maxuse_stack * 8 / 1048576.0);
                std::fflush(stdout);
            }
        }
    }
}

void SizeLimit() {
    std::printf("n, spacing (m), DOFs, tendons, contact capacity, mjData buffer (GB), stack (GB), refused\n");
    for (int n : {7, 31, 41, 51, 61, 71, 73, 74, 75, 80}) {
        for (bool seed_spacing : {true, false}) {
            Scene scene = bench_scene(n, BenchBall::in_contact);  // a 2 m ball
            if (seed_spacing) scene.trampolines[0].spacing = 1.0;
            const MujocoSizes s = mujoco_sizes(scene);
            std::printf("%d, %.4g, %d, %d, %d, %.3f, %.3f, %s\n", n, scene.trampolines[0].spacing, s.nv, s.ntendon,
                        s.contact_capacity, s.data_buffer_bytes / double(1 << 30), s.nstack * 8 / double(1 << 30),
                        mujoco_refusal(scene).empty() ? "no" : "yes");
        }
    }
}

}  // namespace
}  // namespace tramp

int main(int argc, char** argv) {
    return tramp::measure::run_measurements(argc, argv,
                                            {
                                                {"StaticMetricsAgainstExact", tramp::StaticMetricsAgainstExact},
                                                {"SeedDropApex", tramp::SeedDropApex},
                                                {"Cost", tramp::Cost},
                                                {"SizeLimit", tramp::SizeLimit},
                                            });
}
