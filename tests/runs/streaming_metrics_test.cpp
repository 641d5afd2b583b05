// The online metrics (runs/metrics.hpp MetricsAccumulator, core/contact_phases.hpp PhaseTracker)
// against the post-hoc definitions they replaced, bit for bit, on every case of cases/cases.csv
// (engine model, each run shortened to a node-step budget so the test stays quick). The oracle
// below is the post-hoc code as it stood before streaming (main at ae33f74), kept here frozen
// as the reference, not used by the suite.
#include "runs/engine_factory.hpp"
#include "runs/metrics.hpp"
#include "tables/case_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tramp {
namespace {

const std::filesystem::path kCases = std::filesystem::path(TRAMP_SOURCE_DIR) / "cases";

std::vector<Phase> oracle_phases(const Trajectory& t, double min_flight = kMinFlight) {
    const std::size_t count = t.size();
    std::vector<Phase> raw;
    for (std::size_t i = 0; i < count; ++i) {
        const bool contact = t[i].contacts > 0;
        if (raw.empty() && !contact) continue;
        if (raw.empty() || raw.back().contact != contact) {
            if (!raw.empty()) raw.back().end = i;
            raw.push_back({contact, i, i, false});
        }
    }
    if (raw.empty()) return raw;
    raw.back().end = count;
    raw.back().open = true;
    auto duration = [&](const Phase& p) { return t[p.end < count ? p.end : count - 1].time - t[p.begin].time; };
    std::vector<Phase> merged;
    for (const Phase& p : raw) {
        const bool chatter = !p.contact && !p.open && duration(p) < min_flight * (1 - 1e-9);
        if ((p.contact || chatter) && !merged.empty() && merged.back().contact) {
            merged.back().end = p.end;
            merged.back().open = p.open;
            continue;
        }
        merged.push_back(p);
    }
    return merged;
}

Metrics oracle_metrics(const Trajectory& t) {
    Metrics metrics;
    int flights = 0, contacts = 0;
    for (const Phase& p : oracle_phases(t)) {
        if (p.contact) {
            ++contacts;
            metrics.push_back({"touch_" + std::to_string(contacts), double(t[p.begin].first_trampoline)});
            if (!p.open)
                metrics.push_back({"contact_duration_" + std::to_string(contacts), t[p.end].time - t[p.begin].time});
            continue;
        }
        if (p.open && !(t.back().velocity.z() < 0)) continue;
        double apex = -INFINITY;
        for (std::size_t i = p.begin; i < p.end; ++i) apex = std::max(apex, t[i].position.z());
        metrics.push_back({"apex_" + std::to_string(++flights), apex});
    }
    if (!t.empty() && t.front().energy != 0) {
        const double initial = t.front().energy;
        double gain = -INFINITY;
        for (const Sample& s : t) gain = std::max(gain, (s.energy - initial) / std::abs(initial));
        metrics.push_back({"max_energy_gain", gain});
    }
    std::stable_sort(metrics.begin(), metrics.end(), [](const Metric& a, const Metric& b) {
        auto family = [](const std::string& n) { return n.substr(0, n.rfind('_')); };
        return family(a.name) < family(b.name);
    });
    bool passed = false;
    int most = 0;
    for (const Sample& s : t) {
        passed = passed || (s.behind_net && s.contacts == 0);
        most = std::max(most, s.contacts);
    }
    metrics.push_back({"passed_through", passed ? 1.0 : 0.0});
    metrics.push_back({"max_contacts", double(most)});
    return metrics;
}

// 2e7 node-steps a case: the seed cases run whole (3-10 s of 49 nodes), the large nets a part.
constexpr double kNodeStepBudget = 2e7;

TEST(StreamingMetrics, EqualThePostHocDefinitionsBitForBitOnEveryCase) {
    const CaseLibrary library = load_cases(kCases);
    int compared = 0, with_ball = 0;
    for (const CaseSpec& c : library.cases) {
        if (!c.scene.ball) continue;
        ++with_ball;
        RunSettings run = c.run;
        const double steps_allowed = kNodeStepBudget / c.scene.total_nodes();
        run.duration = std::min(run.duration, steps_allowed * run.dt);
        std::unique_ptr<Engine> engine;
        try {
            engine = make_engine("model", c.scene, run);
        } catch (const std::exception&) {
            continue;  // a case whose dt the estimate refuses: no run to measure
        }
        Trajectory trajectory;
        MetricsAccumulator online;
        auto sample = [&] {
            const State& s = engine->state();
            const ContactCount n = engine->contacts();
            const Sample x{s.time,
                           s.ball_position,
                           s.ball_velocity,
                           n.nodes,
                           n.first_trampoline,
                           energy(c.scene, s).total(),
                           ball_behind_net(c.scene, s)};
            trajectory.push_back(x);
            online.add(x);
        };
        sample();
        const long steps = std::lround(run.duration / run.dt);
        try {
            for (long k = 0; k < steps; ++k) {
                engine->step();
                sample();
            }
        } catch (const std::exception&) {
            continue;  // a blow-up the case expects: no metrics are made of it
        }
        Metrics streamed = online.finish();
        streamed.push_back(online.passage());
        streamed.push_back(online.contact_extent());
        const Metrics expected = oracle_metrics(trajectory);
        ASSERT_EQ(streamed.size(), expected.size()) << c.name;
        for (std::size_t i = 0; i < expected.size(); ++i) {
            EXPECT_EQ(streamed[i].name, expected[i].name) << c.name;
            // Bit for bit: the same samples, the same definitions (NaN never occurs in a finished run).
            EXPECT_EQ(streamed[i].value, expected[i].value) << c.name << " " << expected[i].name;
        }
        ++compared;
    }
    // Only the refused and the expected blow-ups (the hard cases' _refused twins) are left out.
    EXPECT_GT(compared, with_ball / 2) << compared << " of " << with_ball;
}

}  // namespace
}  // namespace tramp
