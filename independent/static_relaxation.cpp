#include "independent/static_relaxation.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

namespace tramp::independent {

namespace {

namespace odeint = boost::numeric::odeint;

// Odeint's error control in the relaxation (m, m/s): the path to the equilibrium need not be
// accurate, only stable, and the controller keeps it so near the stability limit; the answer's
// precision is the residual test's.
constexpr double kPathTolerance = 1e-8;

// e-folds of the residual the budget allows at the slowest decay rate the damping guarantees
// (γ/2): 1e-12 of the force scale from a start at about the scale is 28; four times that covers
// the ball's fall into its cell and a slowest mode off its estimate by up to 2× (see plan).
constexpr double kBudgetEfolds = 110;

// The longest step, times 1/ω_fast: well inside Dormand–Prince's stability region. The error
// control alone does not keep the steps stable near the equilibrium: there the motion, and so the
// error estimate, is far below any tolerance, and a slowly growing unstable oscillation is accepted
// until it is not (the seed net's rest then stalls at a residual of 5.5e-8 N, 1e-10 of its force
// scale). At 2/ω_fast the 61² net of big_drop still stalled at 1e-10 of its scale (its fastest
// modes barely damped); at 1/ω_fast it settles to 1e-12 by t = 3.0 s, as its γ predicts.
constexpr double kLongestStep = 1.0;

std::optional<Ball> ball_of(const Scene& problem) {
    if (!problem.ball) return std::nullopt;
    return Ball{problem.ball->mass, problem.ball->radius, problem.ball->contact_stiffness};
}

// The transverse stiffness of a link of the flat net (N/m): its tension over its length,
// k·(1 − L0/a). A slack net (L0 ≥ a) has none flat and gets its tension from its sag, unknown
// beforehand: the slack seed net (L0 = 1.2 m, a = 1 m) hangs 1.7 m with its links near L0 and a
// tension of about 11 N (its weight's over the sag), k_t ≈ 9 N/m = 0.018·k, so a hundredth of k
// is taken (a tenth left its ball unsettled after 23 s of a relaxation that needs 40).
double transverse_stiffness(const TrampolineSpec& net) {
    return net.stiffness * std::max(1 - net.rest_length / net.spacing, 0.01);
}

// The lowest ω² of a ball of mass M on a spring k_b standing on the net's centre, of modal mass
// m_n on a spring k_n to the fixed boundary: the 2×2 problem det(K − ω²·M) = 0, its smaller root.
double ball_on_net_squared(double ball_mass, double k_b, double net_mass, double k_n) {
    const double a = ball_mass * net_mass, b = k_b * net_mass + (k_b + k_n) * ball_mass, c = k_b * k_n;
    return 2 * c / (b + std::sqrt(b * b - 4 * a * c));
}

// The slowest mode: the net's lowest membrane mode, ω² = k_t·λ/m with λ = 4(1 − cos(π/(n − 1)))
// the lowest eigenvalue of the free nodes' grid Laplacian; with a ball, the lower of the ball
// bouncing on its four contacts (4·k_c) on the net (its point stiffness k_t/G, G = ln((n − 1)/2)/(2π)
// + 0.26 the lattice's Green function at its centre, its modal mass a quarter of the free nodes')
// and the ball rolling in its cell on the contacts' lateral stiffness 4·k_c·(a²/2)/R² over a
// net taken as rigid.
double slowest_rate(const Scene& problem) {
    const TrampolineSpec& net = problem.trampolines.front();
    const double k_t = transverse_stiffness(net);
    const double lambda = 4 * (1 - std::cos(std::numbers::pi / (net.n - 1)));
    const double rate = std::sqrt(k_t * lambda / net.node_mass);
    if (!problem.ball) return rate;
    const BallSpec& ball = *problem.ball;
    const double green = std::log((net.n - 1) / 2.0) / (2 * std::numbers::pi) + 0.26;
    const double net_mass = 0.25 * net.node_mass * (net.n - 2) * (net.n - 2);
    const double bounce = ball_on_net_squared(ball.mass, 4 * ball.contact_stiffness, net_mass, k_t / green);
    const double sine_squared = net.spacing * net.spacing / (2 * ball.radius * ball.radius);
    const double roll = 4 * ball.contact_stiffness * sine_squared / ball.mass;
    return std::min({rate, std::sqrt(bounce), std::sqrt(roll)});
}

// The fastest: a node on four links and a contact (Gershgorin: (8k + 2k_c)/m), the ball on four
// contacts, and the dashpots' and the added damping's decay rates.
double fastest_rate(const Scene& problem, double damping_rate) {
    const TrampolineSpec& net = problem.trampolines.front();
    const double k_c = problem.ball ? problem.ball->contact_stiffness : 0;
    double rate = std::sqrt((8 * net.stiffness + 2 * k_c) / net.node_mass);
    if (problem.ball) rate = std::max(rate, std::sqrt(8 * k_c / problem.ball->mass));
    return std::max(rate, 8 * net.damping / net.node_mass + damping_rate);
}

double force_scale(const Scene& problem) {
    const TrampolineSpec& net = problem.trampolines.front();
    double scale = std::max(net.node_mass * problem.gravity, net.stiffness * std::abs(net.spacing - net.rest_length));
    if (problem.ball) scale = std::max(scale, problem.ball->mass * problem.gravity);
    return scale;
}

// The round-off floor of the residual test (N). A force is computed from positions rounded to
// ε·|X|, so each carries about k·ε·|X| of noise for its stiffest spring k (link or contact), |X| up to
// the half width plus the ball's radius (the problem is centred at the origin). The momentum term
// m·|v|·ω_fast adds that noise as a random walk of steps of 1/ω_fast which the damping forgets over
// 1/γ: √(ω_fast/γ) times it. Four times that, measured against the floors the relaxation stalls at:
// 8.9e-9 N for the seed's ball on a 1e6 N/m penalty (this gives 5.6e-8 N), 2.5e-9 N for a 100 kg
// ball (8.8e-9 N).
double residual_floor(const Scene& problem, double fastest, double damping) {
    const TrampolineSpec& net = problem.trampolines.front();
    const double k_c = problem.ball ? problem.ball->contact_stiffness : 0;
    const double reach = net.spacing * (net.n - 1) / 2 + (problem.ball ? problem.ball->radius : 0);
    return 4 * std::numeric_limits<double>::epsilon() * reach * std::max(net.stiffness, k_c) *
        std::sqrt(fastest / damping);
}

}  // namespace

// γ = ω_slow: a mode at ω ≥ γ/2 decays at γ/2, one below at γ/2 − √(γ²/4 − ω²), so every mode down
// to ω_slow/2 decays at least at ω_slow/2 — the estimate may be 2× too high and still settle
// within the budget.
RelaxationPlan plan_relaxation(const Scene& problem) {
    RelaxationPlan plan{};
    plan.force_scale = force_scale(problem);
    plan.slowest_rate = slowest_rate(problem);
    plan.damping_rate = plan.slowest_rate;
    plan.fastest_rate = fastest_rate(problem, plan.damping_rate);
    plan.residual_floor = residual_floor(problem, plan.fastest_rate, plan.damping_rate);
    plan.simulated_seconds = kBudgetEfolds / (plan.damping_rate / 2);
    plan.step_budget = static_cast<long>(std::ceil(plan.simulated_seconds * plan.fastest_rate / kLongestStep)) + 1000;
    plan.nodes = problem.trampolines.front().n * problem.trampolines.front().n;
    return plan;
}

namespace {

// The scene's equations of motion with −γ·v added on every free node and a free ball, and the
// residual force they leave at rest.
class DampedSystem {
public:
    DampedSystem(const Scene& problem, double damping_rate)
        : layout_(lay_out(problem)),
          ball_(ball_of(problem)),
          derivative_(layout_, ball_, problem.gravity),
          damping_(damping_rate),
          ball_start_(problem.ball ? problem.ball->position : Vec3::Zero()) {
        derivative_.set_ball_free(true);
    }
    void operator()(const StateVector& y, StateVector& dydt, double t) {
        derivative_(y, dydt, t);
        const StateLayout at{layout_.nodes};
        for (int i = 0; i < layout_.nodes; ++i)
            if (layout_.inverse_mass[i] != 0) damp(y, dydt, at.velocity_offset() + 3 * i);
        if (ball_) damp(y, dydt, at.ball_velocity_offset());
    }
    double largest_static_force(const StateVector& y);
    // The residual test: the larger of the static force and m·|v|·ω_fast on every free node and the
    // ball. A mode passing its equilibrium has no static force but the speed ω·A, so the momentum
    // term (ω_fast ≥ any ω) keeps a swing through the equilibrium from passing the test; at rest
    // the two are one.
    double largest_residual(const StateVector& y, double fastest_rate) {
        return std::max(largest_static_force(y), largest_momentum(y) * fastest_rate);
    }
    StateVector start_state() const;

private:
    // The largest |m·v_k| over every node's and the ball's velocity components in `y`'s velocity
    // slots; of a derivative's (which hold accelerations), the largest |m·a_k|, a force.
    double largest_momentum(const StateVector& y) const {
        const StateLayout at{layout_.nodes};
        double largest = 0;
        for (int i = 0; i < layout_.nodes; ++i)
            for (int k = 0; k < 3; ++k)
                largest = std::max(largest, layout_.mass[i] * std::abs(y[at.velocity_offset() + 3 * i + k]));
        if (ball_)
            for (int k = 0; k < 3; ++k)
                largest = std::max(largest, ball_->mass * std::abs(y[at.ball_velocity_offset() + k]));
        return largest;
    }
    void damp(const StateVector& y, StateVector& dydt, int velocity) const {
        for (int k = 0; k < 3; ++k) dydt[velocity + k] -= damping_ * y[velocity + k];
    }
    NetLayout layout_;
    std::optional<Ball> ball_;
    Derivative derivative_;
    double damping_;  // 1/s
    Vec3 ball_start_;  // m
    StateVector at_rest_, acceleration_;
};

// The force on each free node and the ball with every velocity 0: mass times acceleration.
double DampedSystem::largest_static_force(const StateVector& y) {
    const StateLayout at{layout_.nodes};
    at_rest_ = y;
    std::fill(at_rest_.begin() + at.velocity_offset(), at_rest_.begin() + at.ball_offset(), 0.0);
    std::fill(at_rest_.begin() + at.ball_velocity_offset(), at_rest_.end(), 0.0);
    acceleration_.resize(y.size());
    derivative_(at_rest_, acceleration_, 0.0);
    return largest_momentum(acceleration_);
}

StateVector DampedSystem::start_state() const {
    const StateLayout at{layout_.nodes};
    StateVector y(at.size(), 0.0);
    Eigen::Map<Eigen::Matrix3Xd>(y.data(), 3, layout_.nodes) = layout_.flat;
    for (int k = 0; k < 3; ++k) y[at.ball_offset() + k] = ball_start_[k];
    return y;
}

bool finite(const StateVector& y) {
    return std::all_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

double largest_residual(const Scene& problem, const StateVector& y) {
    return DampedSystem(problem, 0).largest_static_force(y);
}

Relaxed relax(const Scene& problem, const std::vector<double>& residual_fractions) {
    const RelaxationPlan plan = plan_relaxation(problem);
    DampedSystem system(problem, plan.damping_rate);
    StateVector y = system.start_state();
    const double longest_step = kLongestStep / plan.fastest_rate;
    auto stepper = odeint::make_controlled(kPathTolerance, kPathTolerance, longest_step,
                                           odeint::runge_kutta_dopri5<StateVector>());
    Relaxed relaxed;
    double t = 0, h = longest_step;
    std::size_t next = 0;
    while (next < residual_fractions.size()) {
        const double residual = system.largest_residual(y, plan.fastest_rate);
        while (next < residual_fractions.size() && residual <= residual_fractions[next] * plan.force_scale) {
            relaxed.states.push_back(y);
            ++next;
        }
        if (next == residual_fractions.size()) break;
        if (relaxed.steps >= plan.step_budget || !finite(y)) {
            std::ostringstream why;
            why << "relaxation " << (finite(y) ? "ran out of its budget of " : "went non-finite within ")
                << plan.step_budget << " steps (t = " << t << " s) above a residual of " << residual_fractions[next]
                << " of its force scale " << plan.force_scale << " N (residual " << residual << " N)";
            relaxed.failure = why.str();
            break;
        }
        // A rejected step shrinks h and leaves y as it was: it counts against the budget too.
        while (stepper.try_step(std::ref(system), y, t, h) == odeint::fail && ++relaxed.steps < plan.step_budget) {
        }
        ++relaxed.steps;
    }
    relaxed.simulated_seconds = t;
    return relaxed;
}

}  // namespace tramp::independent
