#include "truth/truth_run.hpp"

#include "core/engine_errors.hpp"
#include "core/observables.hpp"
#include "runs/engine_factory.hpp"
#include "runs/runner.hpp"

#include <cmath>
#include <optional>
#include <vector>

namespace tramp {

namespace {

// An event is located to 2^-30 of the step it falls in (below 1e-14 s at the steps the truth
// uses): the kink is then crossed within a sliver whose O(sliver²) error is far below round-off.
constexpr int kBisections = 30;

// What must not change inside an rk4 step: every node's contact bit (|X − C| ≤ R, the test of
// docs/metrics.md and of the penalty law) and, once the ball is free, whether it rises (its
// vertical velocity > 0: a ball released at rest does not make an event, an apex does).
class EventSignature {
public:
    EventSignature(const Scene& scene) : scene_(scene) {}

    void of(const State& s, bool ball_free, std::vector<char>& out) const {
        out.clear();
        if (!scene_.ball) return;
        const double r2 = scene_.ball->radius * scene_.ball->radius;
        const Vec3& c = s.ball_position;
        const int n = s.position.size();
        out.resize(static_cast<std::size_t>(n) + 1);
        for (int i = 0; i < n; ++i) {
            const double dx = s.position.x[i] - c.x(), dy = s.position.y[i] - c.y(), dz = s.position.z[i] - c.z();
            out[static_cast<std::size_t>(i)] = dx * dx + dy * dy + dz * dz <= r2;
        }
        out[static_cast<std::size_t>(n)] = ball_free && s.ball_velocity.z() > 0;  // an apex: + to ≤ 0
    }

private:
    const Scene& scene_;
};

void require_finite(const Scene& scene, const State& s) {
    if (!s.ball_position.allFinite() || !s.ball_velocity.allFinite() || !s.position.all_finite() ||
        !s.velocity.all_finite()) {
        (void)scene;
        throw SimulationError("truth run: the state went non-finite at t = " + std::to_string(s.time) + " s", s.time);
    }
}

// One rk4 step of `span` from `s` into `trial`; when any event signature changes inside it, the
// step ends instead just past the first instant anything changed, found from the left within
// 2^-30 of the span, on the changed side. Returns the length stepped when something changed.
struct EventStep {
    SpanStepper& rk4;
    const EventSignature& signature;
    State probe;
    std::vector<char> changed;

    std::optional<double> run(const State& s, double span, bool ball_free, const std::vector<char>& now, State& trial) {
        trial = s;
        rk4.step(trial, span, ball_free);
        signature.of(trial, ball_free, changed);
        if (changed == now) return std::nullopt;
        double lo = 0, hi = span;
        for (int i = 0; i < kBisections; ++i) {
            const double mid = 0.5 * (lo + hi);
            probe = s;
            rk4.step(probe, mid, ball_free);
            signature.of(probe, ball_free, changed);
            if (changed != now) {
                hi = mid;
                std::swap(trial, probe);
            } else {
                lo = mid;
            }
        }
        return hi;
    }
};

}  // namespace

Trajectory truth_run(const CaseSpec& c, const TruthRunSettings& settings) {
    Scene scene = c.scene;
    if (scene.ball) scene.ball->position += settings.ball_offset;
    // The model's force code and its rk4 (core/span_stepper.hpp): the truth is the model's physics.
    const auto rk4 = registration_of(EngineId::model)->span_stepper(scene, "rk4");
    const double h = settings.h;
    const double duration = c.run.duration;
    // The grid: k·h up to the last multiple below the duration, then the duration itself.
    const long grid_steps = std::max(1L, static_cast<long>(std::ceil(duration / h - 1e-9)));

    State s = initial_state(scene);
    bool ball_free = false;
    auto release = [&] {
        ball_free = true;
        s.ball_velocity = scene.ball->velocity;
    };
    const double release_time = scene.ball ? scene.ball->release_time : 0.0;
    const EventSignature signature(scene);
    std::vector<char> now;

    Trajectory trajectory;
    trajectory.reserve(static_cast<std::size_t>(grid_steps) + 1024);
    trajectory.push_back(
        sample_of(scene, s, count_contacts(scene, s), NAN));  // t = 0, before the release, as every engine records it
    if (scene.ball && release_time <= 0) release();
    signature.of(s, ball_free, now);

    State trial;
    EventStep event_step{*rk4, signature, {}, {}};
    for (long k = 1; k <= grid_steps; ++k) {
        const double grid_end = k == grid_steps ? duration : static_cast<double>(k) * h;
        while (s.time < grid_end) {
            double span = grid_end - s.time;
            bool releases = false;
            if (scene.ball && !ball_free && release_time < grid_end) {
                span = release_time - s.time;
                releases = true;
            }
            bool at_event = false;  // stopped on a located instant inside the span
            if (const auto stepped = event_step.run(s, span, ball_free, now, trial)) {
                at_event = *stepped != span;
                if (at_event) releases = false;
                trial.time = s.time + *stepped;
            } else {
                trial.time = releases ? release_time : grid_end;
            }
            std::swap(s, trial);
            require_finite(scene, s);
            // A sample on a located instant says so: it stands at the instant a contact began or
            // ended (or the ball stopped rising), so the flight it closes ends there (runs/metrics).
            trajectory.push_back(sample_of(scene, s, count_contacts(scene, s), at_event ? s.time : NAN));
            if (releases) release();
            signature.of(s, ball_free, now);
        }
    }
    return trajectory;
}

}  // namespace tramp
