// Each integrator's observed order against the exact solution of a linear net: zero rest length,
// no dashpot, no ball. Then the vertical motion decouples, M·z̈ = −K·z − M·g·1 with K the link
// Laplacian on the free nodes, and from rest at the flat state z(t) = z_eq − Σ φᵢ·(φᵢᵀ·z_eq)·cos(ωᵢ·t)
// over the eigenpairs of K/m (one node mass).
#include "model/integrators/integrator.hpp"
#include "model/model_engine.hpp"
#include "tests/support/fixed_step_schemes.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>

namespace tramp {
namespace {

struct LinearNet {
    Scene scene;
    std::vector<int> free_nodes;
    Eigen::VectorXd equilibrium;
    Eigen::VectorXd frequencies;  // rad/s
    Eigen::MatrixXd modes;  // orthonormal columns

    Eigen::VectorXd exact(double t) const {
        const Eigen::VectorXd amplitude = modes.transpose() * equilibrium;
        return equilibrium - modes * (amplitude.array() * (frequencies.array() * t).cos()).matrix();
    }
};

LinearNet linear_net() {
    LinearNet net;
    TrampolineSpec t;
    t.n = 5;
    t.damping = 0;
    net.scene.trampolines = {t};
    std::vector<int> index(t.node_count(), -1);
    for (int iy = 1; iy < t.n - 1; ++iy)
        for (int ix = 1; ix < t.n - 1; ++ix) {
            index[ix + t.n * iy] = static_cast<int>(net.free_nodes.size());
            net.free_nodes.push_back(ix + t.n * iy);
        }
    const int free = static_cast<int>(net.free_nodes.size());
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(free, free);
    for (int a = 0; a < free; ++a) {
        const int id = net.free_nodes[a];
        for (int neighbour : {id - 1, id + 1, id - t.n, id + t.n}) {
            k(a, a) += t.stiffness;  // every free node has four links
            if (index[neighbour] >= 0) k(a, index[neighbour]) -= t.stiffness;
        }
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(k / t.node_mass);
    net.frequencies = eigen.eigenvalues().cwiseSqrt();
    net.modes = eigen.eigenvectors();
    net.equilibrium = k.ldlt().solve(Eigen::VectorXd::Constant(free, -t.node_mass * net.scene.gravity));
    return net;
}

double error_at(const LinearNet& net, const std::string& integrator, double dt, double duration) {
    RunSettings run;
    run.dt = dt;
    run.integrator = integrator;
    ModelEngine engine(net.scene, run);
    const long steps = std::lround(duration / dt);
    for (long k = 0; k < steps; ++k) engine.step();
    const Eigen::VectorXd expected = net.exact(steps * dt);
    double worst = 0;
    for (std::size_t a = 0; a < net.free_nodes.size(); ++a)
        worst = std::max(worst, std::abs(engine.state().position.z[net.free_nodes[a]] - expected[a]));
    return worst;
}

class Order : public ::testing::TestWithParam<std::string> {};

TEST_P(Order, ObservedOrderMatchesTheStatedOne) {
    const LinearNet net = linear_net();
    const auto integrator = make_integrator(GetParam());
    // ω_max·dt from 0.05 down to 0.0125 over 0.1 s: inside every scheme's asymptotic range, and
    // the finest error still far above round-off (rk4's is ~1e-12 m against a 1e-3 m motion). The
    // fifth-order scheme (contact_events in flight) is at 2e-14 m already at 0.05, and over 0.1 s
    // the amplitude (h⁵) and phase (h⁶) terms of its error are still mixed (observed 5.6, then
    // 4.7): from 0.2 over 0.5 s the amplitude term leads (measured 5.19, 5.11; errors 1e-10 …
    // 8e-14 m).
    const bool fifth = integrator->order() >= 5;
    const double dt = (fifth ? 0.2 : 0.05) / net.frequencies.maxCoeff(), duration = fifth ? 0.5 : 0.1;
    const double coarse = error_at(net, GetParam(), dt, duration), medium = error_at(net, GetParam(), dt / 2, duration),
                 fine = error_at(net, GetParam(), dt / 4, duration);
    const double order_coarse = std::log2(coarse / medium), order_fine = std::log2(medium / fine);
    // ±0.25: the pre-asymptotic drift of an observed order at these ω·dt (measured within 0.05).
    EXPECT_NEAR(order_coarse, integrator->order(), 0.25) << "errors " << coarse << " " << medium << " " << fine;
    EXPECT_NEAR(order_fine, integrator->order(), 0.25) << "errors " << coarse << " " << medium << " " << fine;
}

INSTANTIATE_TEST_SUITE_P(Integrators, Order, ::testing::ValuesIn(test::fixed_step_schemes()));

// The traits table (core/engine_names.hpp) gives a derived tolerance its order before any engine is
// built: it must state the order each scheme states of itself, the one the test above observes.
TEST(OrderTraits, TheModelsTraitsStateTheOrderOfEachScheme) {
    const EngineTraits& model = engine_traits(EngineId::model);
    EXPECT_EQ(&ModelEngine(linear_net().scene, RunSettings{}).traits(), &model);
    ASSERT_EQ(model.integrators.size(), integrator_names().size());
    for (const std::string& name : integrator_names()) {
        const IntegratorTraits* traits = model.integrator(name);
        ASSERT_NE(traits, nullptr) << name;
        EXPECT_EQ(traits->order, make_integrator(name)->order()) << name;
    }
}

}  // namespace
}  // namespace tramp
