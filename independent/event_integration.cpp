#include "independent/event_integration.hpp"

#include "core/engine_errors.hpp"
#include "independent/derivative.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

namespace tramp::independent {

namespace {

namespace odeint = boost::numeric::odeint;
using Dense = odeint::result_of::make_dense_output<odeint::runge_kutta_dopri5<StateVector>>::type;

// A step may run past a located change by this much (s) and stand: the kink's effect on it is of
// the order of the force's derivative jump times this span cubed, far below any tolerance here
// (1e7 m/s³ · 1e-27 s³ = 1e-20 m on the seed drop).
constexpr double kStraddleAllowed = 1e-9;

// Checks inside an accepted step for a node that enters and leaves within it.
constexpr int kCheckpoints = 4;

bool contacts_differ(const Touching& a, const Touching& b) { return a.in_contact != b.in_contact; }

class Run {
public:
    Run(const Scene& scene, Tolerances tolerances, Observer& observer)
        : layout_(lay_out(scene)),
          ball_(scene.ball
                    ? std::optional<Ball>(Ball{scene.ball->mass, scene.ball->radius, scene.ball->contact_stiffness})
                    : std::nullopt),
          spec_(scene.ball),
          derivative_(layout_, ball_, scene.gravity),
          dense_(odeint::make_dense_output(tolerances.absolute, tolerances.relative,
                                           odeint::runge_kutta_dopri5<StateVector>())),
          observer_(observer) {}
    IntegrationCount run(double duration);

private:
    Touching touching_at(const StateVector& y) const { return ball_ ? touching(layout_, *ball_, y) : Touching{}; }
    StateVector interpolated(double t) const {
        StateVector y(y_.size());
        dense_.calc_state(t, y);
        return y;
    }
    std::optional<double> earliest_change(double t0, double t1) const;
    std::optional<double> bisect(double lo, double hi, auto&& changed) const;
    void locate_apex(double t0, double t1);
    void step_once(double limit);
    void restart(double t, double h) { dense_.initialize(y_, t, h); }
    void require_finite(double t) const;
    void release();
    StateVector start_state() const;
    // Whether the last step ended on `instant`: at it or past it, or short of it by the ulps that
    // t₀ + (instant − t₀) may lose (the state moves by 1e-16 s × its speed there, far below any
    // error stated here).
    bool stands_on(double instant) const {
        return t_ >= instant - 4 * std::numeric_limits<double>::epsilon() * instant;
    }

    const NetLayout layout_;
    const std::optional<Ball> ball_;
    const std::optional<BallSpec> spec_;
    Derivative derivative_;
    Dense dense_;
    Observer& observer_;
    StateVector y_;  // the state at t_, the last instant stood on
    double t_ = 0;  // s
    Touching now_;
    bool ball_free_ = false;
    IntegrationCount count_;
};

StateVector Run::start_state() const {
    const StateLayout at{layout_.nodes};
    StateVector y(at.size(), 0.0);
    Eigen::Map<Eigen::Matrix3Xd>(y.data(), 3, layout_.nodes) = layout_.flat;
    if (spec_)
        for (int k = 0; k < 3; ++k) y[at.ball_offset() + k] = spec_->position[k];
    return y;
}

// The smallest t in (lo, hi] (to kEventPrecision) at which `changed(t)` holds, given that it holds
// at hi and not at lo; nothing when it does not hold at hi.
std::optional<double> Run::bisect(double lo, double hi, auto&& changed) const {
    if (!changed(hi)) return std::nullopt;
    while (hi - lo > kEventPrecision) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (changed(mid) ? hi : lo) = mid;
    }
    return hi;
}

// The first instant in (t0, t1] at which some node's contact differs from now_, on the dense output:
// checked at kCheckpoints points of the step, so a node that enters and leaves within a quarter of it
// is the only one missed.
std::optional<double> Run::earliest_change(double t0, double t1) const {
    if (!ball_) return std::nullopt;
    auto changed = [&](double t) { return contacts_differ(touching_at(interpolated(t)), now_); };
    double lo = t0;
    for (int c = 1; c <= kCheckpoints; ++c) {
        const double hi = c == kCheckpoints ? t1 : t0 + (t1 - t0) * c / kCheckpoints;
        if (const auto found = bisect(lo, hi, changed)) return found;
        lo = hi;
    }
    return std::nullopt;
}

void Run::locate_apex(double t0, double t1) {
    const int vz = StateLayout{layout_.nodes}.ball_velocity_offset() + 2;
    if (!ball_free_ || now_.count > 0 || !(y_[vz] > 0)) return;
    auto descending = [&](double t) { return !(interpolated(t)[vz] > 0); };
    if (const auto top = bisect(t0, t1, descending)) observer_.apex(*top, interpolated(*top)[vz - 3]);
}

void Run::require_finite(double t) const {
    for (double v : dense_.current_state())
        if (!std::isfinite(v)) {
            std::ostringstream message;
            message << "at t = " << t << " s the independent engine's state is not finite";
            throw SimulationError(message.str(), t);
        }
}

void Run::release() {
    ball_free_ = true;
    derivative_.set_ball_free(true);
    const int v = StateLayout{layout_.nodes}.ball_velocity_offset();
    for (int k = 0; k < 3; ++k) y_[v + k] = spec_->velocity[k];
}

// One accepted step, no farther than `limit`, or the stop at a contact change inside it.
void Run::step_once(double limit) {
    if (t_ + dense_.current_time_step() > limit) restart(t_, limit - t_);
    const auto [t0, t1] =
        dense_.do_step([this](const StateVector& y, StateVector& dydt, double t) { derivative_(y, dydt, t); });
    require_finite(t1);
    ++count_.steps;
    if (const auto change = earliest_change(t0, t1)) {
        if (t1 - *change > kStraddleAllowed && *change - t0 > 2 * kEventPrecision) {
            restart(t0, *change - t0);  // rejected: go back and land on the instant
            return;
        }
        y_ = interpolated(*change);
        t_ = *change;
        now_ = touching_at(y_);
        ++count_.events;
        observer_.contact_changed(t_, y_, now_);
        restart(t_, dense_.current_time_step());
        return;
    }
    locate_apex(t0, t1);
    y_ = dense_.current_state();
    t_ = t1;
    observer_.at(y_, now_);
}

IntegrationCount Run::run(double duration) {
    y_ = start_state();
    now_ = touching_at(y_);
    observer_.start(y_, now_);
    const double release_time = spec_ ? spec_->release_time : INFINITY;
    if (spec_ && release_time <= 0) release();
    const std::vector<double> probe_times =
        observer_.watches_probe() ? probe_instants(duration) : std::vector<double>{};
    std::size_t next_probe = 0;
    // First step: a thousandth of the shortest period a node's links give, which the control adapts.
    restart(0.0, 1e-5);
    while (t_ < duration) {
        const bool held = spec_ && !ball_free_;
        double limit = held && release_time < duration ? release_time : duration;
        if (next_probe < probe_times.size()) limit = std::min(limit, probe_times[next_probe]);
        step_once(limit);
        if (next_probe < probe_times.size() && stands_on(probe_times[next_probe])) {
            observer_.probe_instant(y_);
            ++next_probe;
        }
        if (held && t_ >= limit && limit == release_time) {
            release();
            restart(t_, dense_.current_time_step());
        }
    }
    count_.final_state = y_;
    return count_;
}

}  // namespace

IntegrationCount integrate_with_events(const Scene& scene, double duration, Tolerances tolerances, Observer& observer) {
    return Run(scene, tolerances, observer).run(duration);
}

}  // namespace tramp::independent
