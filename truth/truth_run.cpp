#include "truth/truth_run.hpp"

#include "core/observables.hpp"
#include "model/forces.hpp"
#include "model/model_engine.hpp"
#include "model/rk4.hpp"

#include <cmath>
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

Sample sample_of(const Scene& scene, const State& s) {
    const ContactCount contacts = count_contacts(scene, s);
    return {s.time,
            s.ball_position,
            s.ball_velocity,
            contacts.nodes,
            contacts.first_trampoline,
            energy(scene, s).total(),
            ball_behind_net(scene, s)};
}

void require_finite(const Scene& scene, const State& s) {
    if (!s.ball_position.allFinite() || !s.ball_velocity.allFinite() || !s.position.all_finite() ||
        !s.velocity.all_finite()) {
        (void)scene;
        throw SimulationError("truth run: the state went non-finite at t = " + std::to_string(s.time) + " s", s.time);
    }
}

}  // namespace

Trajectory truth_run(const CaseSpec& c, const TruthRunSettings& settings) {
    Scene scene = c.scene;
    if (scene.ball) scene.ball->position += settings.ball_offset;
    const ForceModel model(scene, 1);
    Rk4 rk4;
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
    std::vector<char> now, trial_signature;

    Trajectory trajectory;
    trajectory.reserve(static_cast<std::size_t>(grid_steps) + 1024);
    trajectory.push_back(sample_of(scene, s));  // t = 0, before the release, as every engine records it
    if (scene.ball && release_time <= 0) release();
    signature.of(s, ball_free, now);

    State trial, probe;
    for (long k = 1; k <= grid_steps; ++k) {
        const double grid_end = k == grid_steps ? duration : static_cast<double>(k) * h;
        while (s.time < grid_end) {
            double span = grid_end - s.time;
            bool releases = false;
            if (scene.ball && !ball_free && release_time < grid_end) {
                span = release_time - s.time;
                releases = true;
            }
            const double inverse_mass = ball_free ? model.ball_inverse_mass() : 0.0;
            trial = s;
            rk4.step(model, inverse_mass, trial, span);
            signature.of(trial, ball_free, trial_signature);
            if (trial_signature != now) {
                // The first instant at which anything changed, from the left within 2^-30 of the
                // span; the step ends just past it, on the changed side.
                double lo = 0, hi = span;
                for (int i = 0; i < kBisections; ++i) {
                    const double mid = 0.5 * (lo + hi);
                    probe = s;
                    rk4.step(model, inverse_mass, probe, mid);
                    signature.of(probe, ball_free, trial_signature);
                    if (trial_signature != now) {
                        hi = mid;
                        std::swap(trial, probe);
                    } else {
                        lo = mid;
                    }
                }
                if (hi != span) releases = false;
                trial.time = s.time + hi;
            } else {
                trial.time = releases ? release_time : grid_end;
            }
            std::swap(s, trial);
            require_finite(scene, s);
            trajectory.push_back(sample_of(scene, s));
            if (releases) release();
            signature.of(s, ball_free, now);
        }
    }
    return trajectory;
}

}  // namespace tramp
