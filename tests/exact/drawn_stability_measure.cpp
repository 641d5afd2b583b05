// The measurement behind docs/metrics.md's statement that no drawn scene is an unstable
// equilibrium. A tool, not a test (a thousand relaxations): for draws [FROM, TO) of
// tests/support/drawn_scenes.hpp it relaxes the loaded problem in `model` and takes the smallest
// eigenvalue of the tangent stiffness there (exact's Potential, a dense symmetric eigensolve): a
// negative one is an unstable equilibrium the model keeps only by symmetry. Run:
//   build/release/tests/exact/drawn_stability_measure [FROM TO]   (default 0 1000)
#include "exact/equilibrium.hpp"
#include "exact/potential.hpp"
#include "runs/engine_factory.hpp"
#include "runs/parallel.hpp"
#include "runs/relaxation_ladder.hpp"
#include "runs/static_problem.hpp"
#include "tests/support/drawn_scenes.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace tramp {
namespace {

// The smallest eigenvalue of K at state s (N/m).
double smallest_stiffness(const Scene& problem, const State& s) {
    const Potential potential(problem, s);
    Eigen::SparseMatrix<double> k;
    potential.evaluate(Eigen::VectorXd::Zero(potential.unknowns()), &k);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(Eigen::MatrixXd(k), Eigen::EigenvaluesOnly);
    return eigen.eigenvalues()(0);
}

struct Draw {
    bool settled = false, solved = false;
    double stiffness = 0;  // smallest eigenvalue of K at the model's rest (N/m)
    double distance = 0;  // largest relative distance of exact's loaded_sag, ball_rest_z to the model's
};

Draw measure(int index) {
    const CaseSpec c = test::drawn_case(index);
    const Scene problem = *loaded_problem(c.scene);
    std::unique_ptr<Engine> engine = make_engine("model", problem, c.run);
    auto build = [&](double dt) {
        RunSettings run = c.run;
        run.dt = dt;
        return make_engine("model", problem, run);
    };
    Draw d;
    d.settled = relax_halving_dt(build, c.run.dt, 2'000'000, engine).result.converged;
    if (!d.settled) return d;
    d.stiffness = smallest_stiffness(problem, engine->state());
    const EquilibriumResult exact = solve_equilibrium(problem);
    d.solved = exact.converged;
    const StaticMeasures m = measure_static(problem, engine->state()), e = measure_static(problem, exact.state);
    d.distance = std::max(std::abs(e.sag - m.sag) / std::abs(m.sag),
                          std::abs(e.ball_height - m.ball_height) / std::abs(m.ball_height));
    return d;
}

}  // namespace
}  // namespace tramp

int main(int argc, char** argv) {
    const int from = argc > 2 ? std::atoi(argv[1]) : 0, to = argc > 2 ? std::atoi(argv[2]) : 1000;
    std::vector<tramp::Draw> draws(std::max(0, to - from));
    tramp::parallel_for(static_cast<int>(draws.size()), 2, [&](int k) { draws[k] = tramp::measure(from + k); });
    int settled = 0, solved = 0, unstable = 0;
    double smallest = 1e300, farthest = 0;
    for (std::size_t k = 0; k < draws.size(); ++k) {
        const tramp::Draw& d = draws[k];
        settled += d.settled;
        solved += d.settled && d.solved;
        if (!d.settled) continue;
        unstable += d.stiffness <= 0;
        if (d.stiffness <= 0) std::printf("draw %zu: unstable, smallest eigenvalue %g N/m\n", from + k, d.stiffness);
        if (!d.solved) std::printf("draw %zu: exact found no equilibrium\n", from + k);
        smallest = std::min(smallest, d.stiffness);
        if (d.solved) farthest = std::max(farthest, d.distance);
    }
    std::printf(
        "draws %d-%d: model settles %d, exact solves %d of them, %d unstable; smallest eigenvalue of the "
        "tangent at the model's rest %.4g N/m; largest distance of exact to model %.3g\n",
        from, to - 1, settled, solved, unstable, smallest, farthest);
}
