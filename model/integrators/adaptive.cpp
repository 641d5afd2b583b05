#include "model/integrators/adaptive.hpp"

#include "model/contact_term.hpp"
#include "model/integrators/crossing_bracket.hpp"
#include "model/integrators/shape_stable_dt.hpp"
#include "model/integrators/stability.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <iterator>
#include <stdexcept>

namespace tramp {

namespace {

// Gustafsson's PI controller for a pair whose error estimate is of order 4 (k = 5): exponents
// 0.7/k and 0.4/k, safety 0.9, a step at most 5× and at least 0.2× the last (Hairer, Nørsett &
// Wanner II, §IV.2; the choice of DOPRI5-like codes).
constexpr double kSafety = 0.9, kAlpha = 0.7 / 5, kBeta = 0.4 / 5, kLeast = 0.2, kMost = 5;
// Below this a step is taken whatever its error: only a state already non-finite gets here, and
// the engine's guard reports it.
constexpr double kShortestStep = 1e-13;  // s

// The same bits: the state handed back is the sample given out, untouched (memcmp, as a
// comparison of doubles element by element costs a sample as much as its dense output).
bool same(const Eigen::ArrayXd& a, const Eigen::ArrayXd& b) {
    return a.size() == b.size() &&
        (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0);
}

bool same(const NodeArrays& a, const NodeArrays& b) { return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z); }

// |X − C| − R of node i (m): negative inside the ball.
double gap(const Vec3& node, const Vec3& ball, double radius) { return (node - ball).norm() - radius; }

// The share of the tolerance a step out of the ball's reach is held to. A flight step's error on a
// damped net decays with the dashpots before the ball meets the net (and the ball's own flight, a
// parabola, the pair integrates exactly), so it gets the whole tolerance. On a net without
// dashpots nothing dissipates it: the vibration's phase error of every flight step adds up until
// the touch and enters the rebound like a step within reach (untuned_drop's apex_1 at 49× the
// tolerance with the whole tolerance, at most 0.51× with kInReach of it, docs/integrators.md), so
// it gets kInReach. Without a ball that can reach a net, the net's own error is what is read: the
// whole tolerance. The reach is the scene's (ball_can_reach_a_net), so a scene mixing damped and
// undamped nets errs towards kInReach.
double flight_share(const Scene& scene, const ModeBounds& whole) {
    const bool undamped_net = std::any_of(scene.trampolines.begin(), scene.trampolines.end(),
                                          [](const TrampolineSpec& t) { return t.damping == 0; });
    return whole.contact_reachable && undamped_net ? Adaptive::kInReach : 1.0;
}

}  // namespace

Adaptive::Adaptive(double tolerance) : tolerance_(tolerance) {
    if (!(tolerance > 0 && tolerance <= kLoosestTolerance))
        throw std::invalid_argument("tolerance must be > 0 and <= " + std::to_string(kLoosestTolerance));
}

Eigen::Matrix2d Adaptive::amplification(const DampedMode& mode, double dt) const {
    return dp5_.amplification(mode, dt);
}

double Adaptive::stable_dt(const ModeBounds& bounds) const { return dp5_.stable_dt(bounds); }

bool Adaptive::continues_from(const ForceModel& model, double ball_inverse_mass, const State& state) const {
    return continuing_ && &model == model_ && ball_inverse_mass == ball_inverse_mass_ &&
        same(state.position, sample_.position) && same(state.velocity, sample_.velocity) &&
        state.ball_position == sample_.ball_position && state.ball_velocity == sample_.ball_velocity;
}

void Adaptive::restart(const ForceModel& model, double ball_inverse_mass, const State& state) {
    if (&model != model_) {
        ModeBounds whole = mode_bounds(model.scene()), links = whole;
        links.omega2_contact = 0;  // no step that starts out of contact reaches into it
        cap_contact_ = shape_stable_dt(dp5_, whole), cap_flight_ = shape_stable_dt(dp5_, links);
        flight_share_ = flight_share(model.scene(), whole);
        model_ = &model;
        h_ = 0;
    }
    ball_inverse_mass_ = ball_inverse_mass;
    from_ = now_ = state;
    if (model.contact()) model.contact()->nodes_within(now_, 0.0, in_now_);
    changes_.clear();
    dp54_.restart();
    if (!(h_ > 0)) h_ = step_cap(!in_now_.empty());  // not dt: the steps do not depend on the sampling
    continuing_ = true;
}

double Adaptive::first_crossing(const ForceModel& model) const {
    const double radius = model.scene().ball->radius;
    auto gap_at = [&](int node, double theta) {
        const DormandPrince54::DenseWeights d = dp54_.dense_weights(theta);
        return gap(dp54_.dense_node(now_, trial_, d, node), dp54_.dense_ball(now_, trial_, d), radius);
    };
    // The probes' weights and the ball's position there, once for every candidate.
    std::array<DormandPrince54::DenseWeights, kGrazeProbes> probe_weights;
    std::array<Vec3, kGrazeProbes> probe_ball;
    for (int k = 0; k < kGrazeProbes && !candidates_.empty(); ++k) {
        probe_weights[k] = dp54_.dense_weights(static_cast<double>(k + 1) / kGrazeProbes);
        probe_ball[k] = dp54_.dense_ball(now_, trial_, probe_weights[k]);
    }
    double first = 1;
    for (int node : candidates_) {
        // The first of kGrazeProbes equal parts over which the node's contact bit changes: a graze
        // that enters and leaves inside the step shows there, not at its end.
        const bool in_at_start = std::binary_search(in_now_.begin(), in_now_.end(), node);
        double lo = 0, hi = NAN, gap_lo = gap(now_.position.at(node), now_.ball_position, radius), gap_hi = 0;
        for (int k = 1; k <= kGrazeProbes && std::isnan(hi); ++k) {
            const double at = static_cast<double>(k) / kGrazeProbes,
                         g = gap(dp54_.dense_node(now_, trial_, probe_weights[k - 1], node), probe_ball[k - 1], radius);
            if ((g <= 0) != in_at_start)
                hi = at, gap_hi = g;
            else
                lo = at, gap_lo = g;
        }
        if (std::isnan(hi) || hi > first || gap_lo == gap_hi) continue;  // no change, or on the surface to round-off
        // Regula falsi on the dense output's gap, to 1e-12 of the step.
        CrossingBracket b{lo, hi, gap_lo, gap_hi};
        for (int k = 0; k < 60 && b.hi - b.lo > 1e-12; ++k) {
            const double at = b.probe(), g = gap_at(node, at);
            b.narrow(at, g, (g <= 0) != in_at_start);
        }
        first = std::min(first, b.hi);
    }
    return first;
}

void Adaptive::take_step(const ForceModel& model, double ball_inverse_mass) {
    double h = std::min(h_, step_cap(!in_now_.empty()));
    int narrowings = 0;
    bool rejected = false;
    // Within the ball's reach of a node (its travel over the step and a twentieth of its radius)
    // a step's error goes into the bounce the metrics read: there the tolerance is kInReach of it;
    // out of reach, flight_share_ of it.
    const bool in_reach = model.contact() &&
        model.contact()->within_reach(now_, 2 * h * now_.ball_velocity.norm() + 0.05 * model.scene().ball->radius);
    const double tolerance = (in_reach ? kInReach : flight_share_) * tolerance_;
    for (;;) {
        const double error = dp54_.trial(model, ball_inverse_mass, now_, h, tolerance, trial_);
        // The nodes whose contact may change within the step: those within the ball's travel over
        // it (and a twentieth of its radius) at its start or end. The nodes in contact at its end
        // are among those at its end (reach ≥ 0), so with none there is no second search.
        const double reach = 2 * h * std::max(now_.ball_velocity.norm(), trial_.ball_velocity.norm()) +
            0.05 * (model.contact() ? model.scene().ball->radius : 0);
        in_trial_.clear();
        if (model.contact()) {
            model.contact()->nodes_within(trial_, reach, probe_);
            if (!probe_.empty()) model.contact()->nodes_within(trial_, 0.0, in_trial_);
        }
        double theta = 1;  // the first crossing's fraction of the step; the step's end when not located
        if (model.contact() && narrowings < kNarrowings) {
            model.contact()->nodes_within(now_, reach, candidates_);
            candidates_.insert(candidates_.end(), probe_.begin(), probe_.end());
            std::sort(candidates_.begin(), candidates_.end());
            candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
            theta = first_crossing(model);
            if (theta < 1 - kSliver) {
                h *= theta + 0.5 * kSliver;
                ++narrowings;
                continue;
            }
        }
        if (!(error <= 1) && h > kShortestStep) {
            h *= std::isfinite(error) ? std::clamp(kSafety * std::pow(error, -0.2), kLeast, 1.0) : kLeast;
            narrowings = 0;
            rejected = true;
            continue;
        }
        return accept(h, error, theta, narrowings > 0, rejected);
    }
}

void Adaptive::accept(double h, double error, double crossing, bool narrowed, bool rejected) {
    std::swap(from_, now_);
    std::swap(now_, trial_);
    dp54_.accept();
    ++steps_;
    longest_step_ = std::max(longest_step_, h);
    const bool was_in_contact = !in_now_.empty();
    std::swap(in_now_, in_trial_);
    if (was_in_contact != !in_now_.empty()) changes_.push_back({from_.time + crossing * h, !in_now_.empty()});
    // A narrowed step's length is the crossing's, not the error's: the proposal stands.
    if (narrowed) return;
    const double grown = kSafety * std::pow(error, -kAlpha) * std::pow(error_before_, kBeta);
    h_ = h * std::clamp(std::isfinite(grown) ? grown : kMost, kLeast, rejected ? 1.0 : kMost);
    error_before_ = std::max(error, 1e-4);
}

void Adaptive::consume_contact_changes(double sample, double dt) {
    // A sample in contact began its contact phase at the first touch since the last sample, one
    // in flight its flight at the last parting (contact_events' rule, docs/metrics.md).
    double first_touch = NAN, last_parting = NAN;
    bool in_contact = false;
    auto e = changes_.begin();
    for (; e != changes_.end() && e->time <= sample + 1e-12 * dt; ++e) {
        in_contact = e->ball_in_contact;
        if (in_contact && std::isnan(first_touch)) first_touch = e->time;
        if (!in_contact) last_parting = e->time;
    }
    contact_change_time_ = e == changes_.begin() ? NAN : in_contact ? first_touch : last_parting;
    changes_.erase(changes_.begin(), e);
}

void Adaptive::step(const ForceModel& model, double ball_inverse_mass, State& state, double dt) {
    const double sample = state.time + dt;
    if (!continues_from(model, ball_inverse_mass, state)) restart(model, ball_inverse_mass, state);
    while (now_.time < sample - 1e-12 * dt) take_step(model, ball_inverse_mass);
    if (now_.time - sample <= 1e-12 * dt)
        state = now_;
    else
        dp54_.dense(from_, now_, (sample - from_.time) / (now_.time - from_.time), state);
    state.time = sample;
    sample_ = state;
    consume_contact_changes(sample, dt);
}

}  // namespace tramp
