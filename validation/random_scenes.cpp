#include "validation/random_scenes.hpp"

#include "core/metric_families.hpp"
#include "runs/engine_factory.hpp"
#include "runs/parallel.hpp"
#include "tables/case_table.hpp"
#include "tables/csv.hpp"
#include "tables/output_paths.hpp"
#include "truth/derived_tolerance.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

namespace tramp {

namespace {

// SplitMix64 (Steele, Lea, Flood 2014) and its own uniform mapping: std::uniform_real_distribution
// is not specified bit for bit, so it could draw other scenes on another standard library.
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, uniform()); }
    int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }  // [lo, hi]

private:
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    std::uint64_t state_;
};

// The largest of 1, 2 or 5 × 10^k at or below v.
double round_down_125(double v) {
    const double decade = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {5.0, 2.0, 1.0})
        if (m * decade <= v) return m * decade;
    return decade;
}

std::string n(double v) { return csv::format_number(v); }

// "apex_12" → "apex" (core/metric_families.hpp); a name no family has is its own family.
std::string family_of(const std::string& metric) {
    const auto m = parse_metric(metric);
    return m ? std::string(m->family->name) : metric;
}

std::string case_name(std::uint64_t seed, int i) { return "random_s" + std::to_string(seed) + "_" + std::to_string(i); }

// One scene and its case, drawn from the distribution of random_scenes.hpp.
struct Drawn {
    Scene scene;
    double dt = 0;
};

Drawn draw(Random& r) {
    Drawn d;
    const int nets = r.integer(1, 3);
    double y = 0, z = 0, previous_half = 0, a_max = 0;
    for (int i = 0; i < nets; ++i) {
        TrampolineSpec t;
        t.n = r.integer(5, 11);
        t.spacing = r.uniform(0.6, 1.4);
        t.node_mass = r.uniform(0.05, 0.2);
        t.stiffness = r.log_uniform(200, 1000);
        t.damping = r.uniform(2, 15);
        t.rest_length = r.uniform(0, 0.8) * t.spacing;
        t.theta_x = r.uniform(-0.4, 0.4);
        if (i > 0) {
            y += previous_half + r.uniform(0.5, 2.0) + t.half_width();
            z -= r.uniform(1, 5);
        }
        t.translation = Vec3(0, y, z);
        previous_half = t.half_width();
        a_max = std::max(a_max, t.spacing);
        d.scene.trampolines.push_back(t);
    }
    const TrampolineSpec& first = d.scene.trampolines.front();
    BallSpec b;
    b.mass = r.log_uniform(0.2, 2);
    b.radius = std::max(0.9 * a_max, std::min(a_max * r.uniform(0.9, 2.0), 0.8 * first.half_width()));
    b.contact_stiffness = r.log_uniform(3e4, 3e5);
    const double top = first.half_width() * std::abs(std::sin(first.theta_x));
    b.position = Vec3(r.uniform(-0.5, 0.5) * first.half_width(), r.uniform(-0.5, 0.5) * first.half_width(),
                      top + b.radius + r.uniform(0.5, 3.0));
    b.velocity = Vec3(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-2, 0));
    d.scene.ball = b;
    d.dt = round_down_125(0.5 * stable_dt(EngineId::model, d.scene, "symplectic_euler"));
    return d;
}

}  // namespace

RandomTables draw_random_tables(int count, std::uint64_t seed) {
    Random r(seed);
    std::ostringstream scenes, cases;
    scenes << "# Drawn by tramp validate --random " << count << " --seed " << seed
           << " (validation/random_scenes.hpp): one scene per case.\n"
           << csv::format_row({"scene", "n", "spacing", "node_mass", "stiffness", "damping", "rest_length", "theta_x",
                               "x", "y", "z"});
    cases << csv::format_row({"case", "scene", "ball_mass", "ball_radius", "ball_x", "ball_y", "ball_z", "ball_vx",
                              "ball_vy", "ball_vz", "contact_stiffness", "dt", "duration", "integrator", "engines",
                              "tags", "description"});
    std::string engines = "model";
    if (bullet_available()) engines += ";bullet";
    if (mujoco_available()) engines += ";mujoco";
    for (int i = 1; i <= count; ++i) {
        const Drawn d = draw(r);
        const std::string name = case_name(seed, i);
        for (const auto& t : d.scene.trampolines)
            scenes << csv::format_row({name, std::to_string(t.n), n(t.spacing), n(t.node_mass), n(t.stiffness),
                                       n(t.damping), n(t.rest_length), n(t.theta_x), n(t.translation.x()),
                                       n(t.translation.y()), n(t.translation.z())});
        const BallSpec& b = *d.scene.ball;
        cases << csv::format_row(
            {name, name, n(b.mass), n(b.radius), n(b.position.x()), n(b.position.y()), n(b.position.z()),
             n(b.velocity.x()), n(b.velocity.y()), n(b.velocity.z()), n(b.contact_stiffness), n(d.dt), "2",
             "symplectic_euler", engines, "random",
             std::to_string(d.scene.trampolines.size()) + " nets, drawn with seed " + std::to_string(seed)});
    }
    return {scenes.str(), cases.str()};
}

namespace {

// One engine's tolerances on one drawn case.
struct ToleranceJob {
    const CaseSpec* spec;
    std::string engine;
    EngineTolerances result;
};

// OUT/random/checks.csv: a check against the truth for every tolerance derived, a comment for
// every metric or engine that has none, saying why.
std::string random_checks_table(const std::vector<ToleranceJob>& jobs, std::uint64_t seed) {
    std::ostringstream checks;
    checks << "# Every engine against the converged truth inside the horizon, tolerances derived from each\n"
              "# engine's own error at its dt (truth/derived_tolerance.hpp); drawn with seed "
           << seed << ".\n"
           << csv::format_row({"case", "metric", "reference", "candidate", "tolerance", "kind"});
    for (const auto& job : jobs) {
        const std::string& name = job.spec->name;
        if (!job.result.refused.empty()) {
            checks << "# " << name << " " << job.engine << ": not judged: " << job.result.refused << "\n";
            continue;
        }
        for (const DerivedTolerance& d : job.result.rows) {
            if (!d.tolerance) {
                checks << "# " << name << " " << job.engine << " " << d.metric << ": no check: " << d.why << "\n";
                continue;
            }
            checks << csv::format_row(
                {name, d.metric, "converged", job.engine, n(*d.tolerance), std::string(kind_name(d.kind))});
        }
    }
    return checks.str();
}

// Where each engine converges to, against the truth (OUT/random/limits.csv).
std::vector<EngineLimit> write_limits(const std::filesystem::path& folder, const std::vector<ToleranceJob>& jobs) {
    std::vector<EngineLimit> limits;
    std::vector<std::vector<std::string>> rows;
    for (const auto& job : jobs)
        for (const DerivedTolerance& d : job.result.rows) {
            if (!d.limit) continue;
            limits.push_back(
                {job.spec->name, job.engine, d.metric, d.kind, d.truth, d.truth_error, *d.limit, *d.limit_distance});
            const EngineLimit& l = limits.back();
            rows.push_back({l.case_name, l.engine, l.metric, std::string(kind_name(l.kind)), n(l.truth),
                            n(l.truth_error), n(l.limit), n(l.distance)});
        }
    csv::write_file_atomic(output_path(folder, {"limits.csv"}),
                           {"case", "engine", "metric", "kind", "truth", "truth_error", "limit", "distance"}, rows);
    return limits;
}

}  // namespace

RandomValidation write_random_tables(const std::filesystem::path& out, const RandomOptions& options) {
    const std::filesystem::path folder = output_path(out, {"random"});
    std::filesystem::create_directories(folder);
    const RandomTables tables = draw_random_tables(options.count, options.seed);
    csv::write_text_atomic(output_path(folder, {"scenes.csv"}), tables.scenes);
    csv::write_text_atomic(output_path(folder, {"cases.csv"}), tables.cases);
    // Read back, so that the truth and the tolerances are those of the tables as written.
    const CaseLibrary library = load_cases(folder);
    std::vector<const CaseSpec*> cases;
    for (const auto& c : library.cases) cases.push_back(&c);
    const std::vector<CaseTruth> truths =
        case_truths(cases, output_path(out, {"converged"}), options.threads, options.progress);

    std::vector<ToleranceJob> jobs;
    std::vector<std::size_t> truth_of;  // the index of each job's case in `cases` and `truths`
    for (std::size_t i = 0; i < cases.size(); ++i)
        for (const auto& e : cases[i]->engines) jobs.push_back({cases[i], e, {}}), truth_of.push_back(i);
    expect_jobs(options.progress, static_cast<int>(jobs.size()));
    parallel_for(static_cast<int>(jobs.size()), options.threads, [&](int j) {
        ToleranceJob& job = jobs[static_cast<std::size_t>(j)];
        const ProgressJob shown(options.progress, job.spec->name + " " + job.engine + " tolerances");
        job.result = derive_tolerances(*job.spec, job.engine, truths[truth_of[static_cast<std::size_t>(j)]]);
    });
    csv::write_text_atomic(output_path(folder, {"checks.csv"}), random_checks_table(jobs, options.seed));
    return {folder, write_limits(folder, jobs)};
}

const EngineLimit* law_reference(const std::vector<EngineLimit>& limits, const EngineLimit& l) {
    for (const auto& m : limits)
        if (engine_id(m.engine) == EngineId::model && m.case_name == l.case_name && m.metric == l.metric) return &m;
    return nullptr;
}

std::string random_summary(const std::vector<CheckResult>& results, const std::vector<CaseTruth>& truths,
                           std::uint64_t seed, const std::vector<EngineLimit>& limits) {
    std::ostringstream s;
    int metrics = 0, unpredictable = 0;
    for (const auto& t : truths)
        for (const auto& m : t.metrics) {
            ++metrics;
            unpredictable += !m.predictable;
        }
    s << "random seed " << seed << ": " << truths.size() << " scenes, " << unpredictable << " of " << metrics
      << " dynamic metrics unpredictable\n";
    // The largest distance to the truth per engine and metric family, and how much of its tolerance.
    struct Worst {
        double difference = -1, tolerance = 0;
        std::string check;
        CheckKind kind = CheckKind::abs;
    };
    std::map<std::pair<std::string, std::string>, Worst> worst;
    for (const auto& r : results) {
        if (r.spec.reference_source() != SourceId::converged ||
            (r.status != CheckStatus::pass && r.status != CheckStatus::fail))
            continue;
        const std::string family = family_of(r.spec.metric);
        Worst& w = worst[{r.spec.candidate, family}];
        if (r.difference > w.difference) w = {r.difference, r.spec.tolerance, r.spec.id(), r.spec.kind};
    }
    for (const auto& [key, w] : worst)
        s << "largest " << key.first << " " << key.second << ": " << csv::format_number(w.difference) << " ("
          << kind_name(w.kind) << "), " << csv::format_number(w.tolerance > 0 ? w.difference / w.tolerance : 0)
          << " of its tolerance, " << w.check << "\n";
    // Where each engine converges, per family, against the truth and against where the model
    // converges on the same ladder: the second is the law difference, whatever the dt.
    for (const bool against_model : {false, true}) {
        std::map<std::pair<std::string, std::string>, std::vector<std::pair<double, const EngineLimit*>>> by_family;
        for (const auto& l : limits) {
            double distance = l.distance;
            if (against_model) {
                const EngineLimit* model = law_reference(limits, l);
                if (engine_id(l.engine) == EngineId::model || !model) continue;
                distance = std::abs(l.limit - model->limit) / (l.kind == CheckKind::rel ? std::abs(l.truth) : 1.0);
            }
            by_family[{l.engine, family_of(l.metric)}].push_back({distance, &l});
        }
        for (auto& [key, family] : by_family) {
            std::sort(family.begin(), family.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
            const auto& [largest, where] = family.back();
            s << "converged " << key.first << " " << key.second
              << (against_model ? " against converged model: " : " against the truth: ") << "largest "
              << csv::format_number(largest) << " (" << kind_name(where->kind) << "), median "
              << csv::format_number(family[family.size() / 2].first) << " of " << family.size() << ", "
              << where->case_name << "/" << where->metric << "\n";
        }
    }
    return s.str();
}

}  // namespace tramp
