#include "truth/truth.hpp"

#include "runs/engine_factory.hpp"
#include "runs/metrics.hpp"
#include "runs/parallel.hpp"
#include "tables/csv.hpp"
#include "tables/output_paths.hpp"
#include "tables/text_hash.hpp"
#include "truth/convergence.hpp"
#include "truth/truth_run.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>

namespace tramp {

namespace {

constexpr int kRuns = 4;  // h, h/2, h/4, nudged at h/4
const std::array<const char*, kRuns> kRunLabels = {"h", "h/2", "h/4", "the nudged run"};

// The phase (1-based) of a metric numbered by phase, 0 for another: after merging, phases alternate
// from the first contact on (docs/metrics.md#contact-phases; core/metric_families.hpp).
int phase_of(const std::string& metric) {
    const auto m = parse_metric(metric);
    return m ? m->phase_number() : 0;
}

double ladder_step(const Scene& scene) {
    // Resolution: 2√2/ω_max over kLadderDivisor, ω_max the Gershgorin frequency of the links and
    // the contact on a node, √((8·k·max(1, |1 − L0/a|) + 2·k_c)/m) (the stiffest undamped mode; the
    // ladder keeps this bound rather than rk4's damped estimate so that its steps, and with them
    // every truth and its cache, stay fixed). Stability: never above half of rk4's limit on
    // the scene's damped modes (model/integrators/rk4.hpp), which a heavily damped net could otherwise exceed.
    double omega2 = 0;
    const double contact = scene.ball ? scene.ball->contact_stiffness : 0.0;
    for (const auto& t : scene.trampolines)
        omega2 = std::max(
            omega2,
            (8 * t.stiffness * std::max(1.0, std::abs(1 - t.rest_length / t.spacing)) + 2 * contact) / t.node_mass);
    if (scene.ball) omega2 = std::max(omega2, 2 * contact / scene.ball->mass);
    const double resolution = omega2 > 0 ? 2 * std::sqrt(2.0) / std::sqrt(omega2) : 1e300;
    const double limit = std::min(resolution, 0.5 * kLadderDivisor * stable_dt(EngineId::model, scene, "rk4"));
    return std::exp2(std::floor(std::log2(limit / kLadderDivisor)));
}

std::string number(double v) { return csv::format_number(v); }
std::string number(const std::optional<double>& v) { return v ? csv::format_number(*v) : std::string(); }

// One run as the analysis needs it.
struct RunSummary {
    Metrics metrics;
    std::vector<int> touches;  // touch_1, touch_2, …
    std::vector<double> phase_begins;  // start time of phase 1, 2, … (s)
    std::optional<double> first_passage;  // first sample behind a net touching nothing (s)
};

RunSummary summarise(const CaseSpec& c, const Trajectory& trajectory) {
    RunSummary r;
    r.metrics = dynamic_metrics(trajectory, kMinFlight, c.run.duration);
    if (c.scene.ball) r.metrics.push_back(passage_metric(trajectory));
    for (const Phase& p : contact_phases(trajectory)) {
        r.phase_begins.push_back(trajectory[p.begin].time);
        if (p.contact) r.touches.push_back(trajectory[p.begin].first_trampoline);
    }
    for (const Sample& s : trajectory)
        if (s.behind_net && s.contacts == 0) {
            r.first_passage = s.time;
            break;
        }
    return r;
}

std::string sequence_text(const std::vector<int>& touches, std::size_t count) {
    std::string s;
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about " " + std::string.
    for (std::size_t i = 0; i < std::min(count, touches.size()); ++i) {
        if (i) s += ' ';
        s += std::to_string(touches[i]);
    }
    return s.empty() ? "none" : s;
}

// Richardson over the ladder, also for changes that alternate in sign (Celik et al. 2008: the
// order is the rate the changes shrink at, whatever their signs; then no extrapolation, and the
// whole last change is the error).
struct Convergence {
    double value = 0, estimate = 0;
    std::optional<double> order;
    bool extrapolated = false;  // monotone: Richardson's value and GCI
};

Convergence converge(double coarse, double medium, double fine) {
    Convergence c;
    const double d1 = medium - coarse, d2 = fine - medium;
    c.value = fine;
    if (d2 == 0) {
        if (d1 != 0) c.order = std::numeric_limits<double>::infinity();
        return c;
    }
    c.order = std::log2(std::abs(d1) / std::abs(d2));
    if (d1 * d2 > 0 && *c.order > 0) {
        const Extrapolation e = richardson(coarse, medium, fine);
        c.value = e.value;
        c.estimate = e.error_estimate;
        c.extrapolated = true;
    } else {
        c.estimate = std::abs(d2);
    }
    return c;
}

std::string short_number(double v) {
    std::ostringstream s;
    s.precision(3);
    s << v;
    return s.str();
}

// max_energy_gain is not extrapolated: a bound, its error the largest difference over the runs.
void judge_energy_gain(TruthMetric& m) {
    for (int i = 0; i < kRuns; ++i) m.error_estimate = std::max(m.error_estimate, std::abs(*m.runs[i] - m.value));
    m.predictable = m.error_estimate <= kEnergyGainSpread;
    m.reason = m.predictable
        ? "not extrapolated: the value at h/4, its error the largest difference over the other runs"
        : "spread " + short_number(m.error_estimate) + " over the runs, above " + short_number(kEnergyGainSpread);
}

// passed_through is a fact when every run says the same.
void judge_passage(TruthMetric& m) {
    for (int i = 0; i < kRuns; ++i)
        if (*m.runs[i] != m.value) {
            m.reason = std::string("passed_through differs at ") + kRunLabels[i];
            return;
        }
    m.predictable = true;  // until the horizon says otherwise (analyse)
    m.reason = "the same on every run";
}

// A phase metric: the touches up to it must be the same on every run. Why not, or nothing.
std::optional<std::string> touches_differ(const std::array<const RunSummary*, kRuns>& runs, int k) {
    const std::size_t contacts = static_cast<std::size_t>(k);
    for (int i = 0; i < kRuns; ++i) {
        const auto& a = runs[2]->touches;
        const auto& b = runs[i]->touches;
        if (a.size() < contacts || b.size() < contacts || !std::equal(a.begin(), a.begin() + k, b.begin()))
            return std::string("touch sequence differs at ") + kRunLabels[i] + ": " + sequence_text(a, contacts) +
                " against " + sequence_text(b, contacts);
    }
    return std::nullopt;
}

// A metric of the ladder h, h/2, h/4 and the nudged run: Richardson where the changes shrink at
// the order, the value at h/4 where they are below the resolution; predictable when its error
// estimate and the nudge are small enough.
void judge_ladder(TruthMetric& m) {
    Convergence c = converge(*m.runs[0], *m.runs[1], *m.runs[2]);
    const double largest_change = std::max(std::abs(*m.runs[1] - *m.runs[0]), std::abs(*m.runs[2] - *m.runs[1]));
    const bool ordered = c.order && *c.order >= kMinOrder;
    const bool resolved = largest_change <= kResolution * std::abs(*m.runs[2]);
    if (!ordered && resolved) {  // converged below the truth's resolution: the whole change is the error
        c.value = *m.runs[2];
        c.estimate = largest_change;
        c.extrapolated = false;
    }
    const double nudged = std::abs(*m.runs[3] - *m.runs[2]);
    m.value = c.value;
    m.observed_order = c.order;
    m.error_estimate = std::max(c.estimate, nudged);
    if (!ordered && !resolved) {
        m.reason = "changes over the ladder (" + short_number(*m.runs[1] - *m.runs[0]) + ", " +
            short_number(*m.runs[2] - *m.runs[1]) + ") shrink at order " + short_number(c.order.value_or(0)) +
            ", below " + short_number(kMinOrder);
        return;
    }
    if (!(m.error_estimate <= kMaxRelativeError * std::abs(m.value))) {
        m.reason = "error estimate " + short_number(m.error_estimate) + " above " + short_number(kMaxRelativeError) +
            " of the value";
        return;
    }
    if (!(nudged <= std::max(c.estimate, kNudgeRelative * std::abs(m.value)))) {
        m.reason = "the 1e-9 m nudge moves it by " + short_number(nudged) + ", more than the estimate " +
            short_number(c.estimate) + " and " + short_number(kNudgeRelative) + " of the value";
        return;
    }
    m.predictable = true;
    if (!ordered)
        m.reason = "every change below " + short_number(kResolution) +
            " of the value: the value at h/4, the largest change as its error";
    else if (c.extrapolated)
        m.reason = "extrapolated";
    else
        m.reason = "changes alternate in sign: the value at h/4, the last change as its error";
}

TruthMetric metric_of_ladder(const std::string& name, const std::array<const RunSummary*, kRuns>& runs) {
    TruthMetric m;
    m.name = name;
    for (int i = 0; i < kRuns; ++i) m.runs[i] = find_metric(runs[i]->metrics, name);
    const MetricName parsed = *parse_metric(name);  // only metrics the truth judges come here
    // The value shown: the finest run's, else the first run that has one.
    for (int i : {2, 3, 1, 0})
        if (m.runs[i]) {
            m.value = *m.runs[i];
            break;
        }
    if (const int phase = parsed.phase_number(); phase > 0)
        if (runs[2]->phase_begins.size() >= static_cast<std::size_t>(phase))
            m.phase_begin = runs[2]->phase_begins[phase - 1];
    for (int i = 0; i < kRuns; ++i)
        if (!m.runs[i]) {
            m.reason = std::string("no ") + name + " at " + kRunLabels[i];
            return m;
        }
    const TruthRule rule = parsed.family->truth;
    if (rule == TruthRule::run_maximum) {
        judge_energy_gain(m);
    } else if (rule == TruthRule::whole_run) {
        judge_passage(m);
    } else if (parsed.family->phase == PhaseKind::none) {
        judge_ladder(m);  // a free net's motion: no touches, no phase
    } else if (const auto differ = touches_differ(runs, parsed.index)) {
        m.reason = *differ;
    } else if (rule == TruthRule::touch_sequence) {
        m.predictable = true;
        m.reason = "the same touch sequence on every run";
    } else {
        judge_ladder(m);
    }
    return m;
}

// Metrics in the order the engines write them: by family, then k; the whole-run statement
// (passed_through) last.
bool metric_order(const std::string& a, const std::string& b) {
    auto key = [](const std::string& n) {
        const MetricName m = *parse_metric(n);
        return std::make_tuple(m.family->truth == TruthRule::whole_run, m.family->name, m.index);
    };
    return key(a) < key(b);
}

// Linear interpolation of z at t between samples (times increasing).
double height_at(const Trajectory& t, double time, std::size_t& cursor) {
    while (cursor + 1 < t.size() && t[cursor + 1].time <= time) ++cursor;
    if (cursor + 1 >= t.size()) return t.back().position.z();
    const Sample& a = t[cursor];
    const Sample& b = t[cursor + 1];
    const double w = b.time > a.time ? (time - a.time) / (b.time - a.time) : 0;
    return a.position.z() + w * (b.position.z() - a.position.z());
}

// The horizon: the first phase with an unpredictable metric; every phase metric from there on
// is beyond it, whatever its own tests said. Returns the metric that set it, or none.
const TruthMetric* set_horizon(CaseTruth& truth, const std::array<RunSummary, kRuns>& summaries, double duration) {
    int first = std::numeric_limits<int>::max();
    const TruthMetric* cause = nullptr;
    for (const auto& m : truth.metrics) {
        const int phase = phase_of(m.name);
        if (phase == 0 || m.predictable) continue;
        if (phase < first) first = phase, cause = &m;
    }
    truth.horizon = duration;
    if (!cause) return nullptr;
    for (int i : {2, 3, 1, 0})
        if (summaries[i].phase_begins.size() >= static_cast<std::size_t>(first)) {
            truth.horizon = summaries[i].phase_begins[first - 1];
            break;
        }
    const std::string because =
        "beyond the horizon at t = " + short_number(truth.horizon) + " s (" + cause->name + ": " + cause->reason + ")";
    for (auto& m : truth.metrics) {
        if (const int phase = phase_of(m.name); phase > 0 && m.predictable && phase >= first) {
            m.predictable = false;
            m.reason = because;
        }
    }
    return cause;
}

// passed_through is a statement about the whole run: a pass it found before the horizon is a
// fact, but "no pass" is one only if the whole run is inside the horizon.
void passage_against_horizon(CaseTruth& truth, const std::optional<double>& first_passage) {
    for (auto& m : truth.metrics)
        if (is_family(m.name, MetricFamilyId::passed_through) && m.predictable) {
            if (m.value == 1 && first_passage && *first_passage < truth.horizon) continue;
            m.predictable = false;
            m.reason = m.value == 1
                ? "the first pass comes after the horizon at t = " + short_number(truth.horizon) + " s"
                : "no pass on any run, but the run goes past the horizon at t = " + short_number(truth.horizon) +
                    " s, after which one cannot be ruled out";
        }
}

// Heights for the sweep's trajectory error: the fine run's z every kHeightStep, and the RMS
// distance of the medium run to it up to the third phase.
void record_heights(CaseTruth& truth, const CaseSpec& c, const std::array<RunSummary, kRuns>& summaries,
                    const std::array<Trajectory, kRuns>& runs) {
    const Trajectory& fine = runs[2];
    const Trajectory& medium = runs[1];
    truth.window_end = c.run.duration;
    if (summaries[2].phase_begins.size() >= 3) truth.window_end = summaries[2].phase_begins[2];
    const long heights = static_cast<long>(std::floor(c.run.duration / kHeightStep + 1e-9));
    std::size_t fine_cursor = 0, medium_cursor = 0;
    double sum = 0;
    long count = 0;
    for (long j = 0; j <= heights; ++j) {
        const double t = static_cast<double>(j) * kHeightStep;
        const double z = height_at(fine, t, fine_cursor);
        truth.z.push_back(z);
        if (t <= truth.window_end + 1e-12) {
            const double d = height_at(medium, t, medium_cursor) - z;
            sum += d * d;
            ++count;
        }
    }
    truth.z_error = count ? std::sqrt(sum / static_cast<double>(count)) : 0;
}

CaseTruth analyse(const CaseSpec& c, const std::string& fingerprint, double h,
                  const std::array<Trajectory, kRuns>& runs) {
    CaseTruth truth;
    truth.case_name = c.name;
    truth.fingerprint = fingerprint;
    truth.h = h;
    std::array<RunSummary, kRuns> summaries;
    for (int i = 0; i < kRuns; ++i) summaries[i] = summarise(c, runs[i]);
    std::vector<std::string> names;
    for (const auto& s : summaries)
        for (const auto& m : s.metrics)
            if (is_dynamic_metric(m.name) && std::find(names.begin(), names.end(), m.name) == names.end())
                names.push_back(m.name);
    std::sort(names.begin(), names.end(), metric_order);
    const std::array<const RunSummary*, kRuns> pointers = {&summaries[0], &summaries[1], &summaries[2], &summaries[3]};
    for (const auto& name : names) truth.metrics.push_back(metric_of_ladder(name, pointers));
    if (set_horizon(truth, summaries, c.run.duration)) passage_against_horizon(truth, summaries[2].first_passage);
    record_heights(truth, c, summaries, runs);
    return truth;
}

// Cache: OUT/converged/truth-<hash>.csv (field,value: the fingerprint and scalars, written last),
// truth-<hash>_metrics.csv and truth-<hash>_z.csv.
struct CacheFiles {
    std::filesystem::path fields, metrics, heights;
};

CacheFiles cache_files(const std::filesystem::path& cache_dir, const std::string& fingerprint) {
    const std::string stem = "truth-" + hash_text(fingerprint);
    return {output_path(cache_dir, {stem + ".csv"}), output_path(cache_dir, {stem + "_metrics.csv"}),
            output_path(cache_dir, {stem + "_z.csv"})};
}

const std::vector<std::string> kMetricColumns = {"metric",      "value",    "error_estimate", "observed_order",
                                                 "predictable", "reason",   "phase_begin",    "value_h",
                                                 "value_h2",    "value_h4", "value_nudged"};

std::vector<std::string> metric_cells(const TruthMetric& m) {
    return {m.name,
            number(m.value),
            number(m.error_estimate),
            number(m.observed_order),
            m.predictable ? "1" : "0",
            m.reason,
            number(m.phase_begin),
            number(m.runs[0]),
            number(m.runs[1]),
            number(m.runs[2]),
            number(m.runs[3])};
}

std::optional<double> optional_number(const std::string& text) {
    if (text.empty()) return std::nullopt;
    return std::stod(text);
}

std::optional<CaseTruth> read_cached(const std::filesystem::path& cache_dir, const std::string& fingerprint) {
    const CacheFiles files = cache_files(cache_dir, fingerprint);
    if (!std::filesystem::exists(files.fields) || !std::filesystem::exists(files.metrics) ||
        !std::filesystem::exists(files.heights))
        return std::nullopt;
    try {
        std::map<std::string, std::string> fields;
        for (const auto& row : csv::read_file(files.fields).rows) fields[row.cells.at(0).text] = row.cells.at(1).text;
        if (fields["fingerprint"] != fingerprint) return std::nullopt;
        CaseTruth t;
        t.fingerprint = fingerprint;
        t.h = std::stod(fields.at("h"));
        t.horizon = std::stod(fields.at("horizon"));
        t.window_end = std::stod(fields.at("window_end"));
        t.z_error = std::stod(fields.at("z_error"));
        const csv::Table table = csv::read_file(files.metrics);
        for (std::size_t i = 0; i < kMetricColumns.size(); ++i)
            if (table.column(kMetricColumns[i]) != static_cast<int>(i)) return std::nullopt;
        for (const auto& row : table.rows) {
            auto cell = [&](int i) { return row.cells.at(static_cast<std::size_t>(i)).text; };
            TruthMetric m;
            m.name = cell(0);
            m.value = std::stod(cell(1));
            m.error_estimate = std::stod(cell(2));
            m.observed_order = optional_number(cell(3));
            m.predictable = cell(4) == "1";
            m.reason = cell(5);
            m.phase_begin = optional_number(cell(6));
            for (int r = 0; r < kRuns; ++r) m.runs[r] = optional_number(cell(7 + r));
            t.metrics.push_back(std::move(m));
        }
        for (const auto& row : csv::read_file(files.heights).rows) t.z.push_back(std::stod(row.cells.at(0).text));
        return t;
    } catch (const std::exception&) {
        return std::nullopt;  // a damaged cache is recomputed, never trusted
    }
}

void write_cached(const std::filesystem::path& cache_dir, const CaseTruth& t) {
    std::filesystem::create_directories(cache_dir);
    const CacheFiles files = cache_files(cache_dir, t.fingerprint);
    std::vector<std::vector<std::string>> rows;
    for (const auto& m : t.metrics) rows.push_back(metric_cells(m));
    csv::write_file_atomic(files.metrics, kMetricColumns, rows);
    std::vector<std::vector<std::string>> z;
    for (double v : t.z) z.push_back({number(v)});
    csv::write_file_atomic(files.heights, {"z"}, z);
    csv::write_file_atomic(files.fields, {"field", "value"},
                           {{"fingerprint", t.fingerprint},
                            {"h", number(t.h)},
                            {"horizon", number(t.horizon)},
                            {"window_end", number(t.window_end)},
                            {"z_error", number(t.z_error)}});
}

}  // namespace

const TruthMetric* CaseTruth::find(const std::string& metric) const {
    for (const auto& m : metrics)
        if (m.name == metric) return &m;
    return nullptr;
}

double CaseTruth::z_at(double t) const {
    if (z.empty()) return 0;
    const double x = t / kHeightStep;
    if (!(x > 0)) return z.front();
    const auto j = static_cast<std::size_t>(std::floor(x));
    if (j + 1 >= z.size()) return z.back();
    const double w = x - static_cast<double>(j);
    return z[j] + w * (z[j + 1] - z[j]);
}

std::string truth_fingerprint(const CaseSpec& c) {
    std::ostringstream f;
    auto n = [&](double v) { f << csv::format_number(v) << ';'; };
    f << "truth " << kTruthVersion << ";rk4 events;";
    for (const auto& t : c.scene.trampolines) {
        f << "net " << t.n << ';';
        for (double v : {t.spacing, t.node_mass, t.stiffness, t.damping, t.rest_length, t.theta_x}) n(v);
        for (int i = 0; i < 3; ++i) n(t.translation[i]);
    }
    if (c.scene.ball) {
        const BallSpec& b = *c.scene.ball;
        f << "ball;";
        for (double v : {b.mass, b.radius, b.release_time, b.contact_stiffness}) n(v);
        for (int i = 0; i < 3; ++i) n(b.position[i]), n(b.velocity[i]);
    }
    f << "gravity;";
    n(c.scene.gravity);
    f << "duration;";
    n(c.run.duration);
    f << "ladder;";
    n(ladder_step(c.scene));
    n(kLadderDivisor);
    f << "nudge;";
    n(kNudge);
    return f.str();
}

std::vector<CaseTruth> case_truths(const std::vector<const CaseSpec*>& cases, const std::filesystem::path& cache_dir,
                                   int threads, Progress* progress) {
    // One truth per fingerprint: the first case that has it stands for the others.
    std::vector<std::string> keys;
    std::map<std::string, const CaseSpec*> representative;
    std::map<std::string, CaseTruth> known;
    for (const CaseSpec* c : cases) {
        const std::string key = truth_fingerprint(*c);
        keys.push_back(key);
        if (representative.count(key)) continue;
        representative[key] = c;
        if (auto cached = read_cached(cache_dir, key)) known[key] = std::move(*cached);
    }
    struct Pending {
        std::string key;
        const CaseSpec* spec;
        double h;
        std::array<Trajectory, kRuns> runs;
        std::atomic<int> done{0};
    };
    std::vector<std::unique_ptr<Pending>> pending;
    for (const auto& [key, spec] : representative)
        if (!known.count(key)) {
            auto p = std::make_unique<Pending>();
            p->key = key;
            p->spec = spec;
            p->h = ladder_step(spec->scene);
            pending.push_back(std::move(p));
        }
    // Every run is a job, the finest (and costliest) first so that the threads finish together.
    struct Job {
        Pending* truth;
        int run;
    };
    std::vector<Job> jobs;
    for (int run : {2, 3, 1, 0})
        for (auto& p : pending) jobs.push_back({p.get(), run});
    std::mutex lock;
    expect_jobs(progress, static_cast<int>(jobs.size()));
    parallel_for(static_cast<int>(jobs.size()), threads, [&](int i) {
        Pending& p = *jobs[static_cast<std::size_t>(i)].truth;
        const int run = jobs[static_cast<std::size_t>(i)].run;
        const ProgressJob shown(progress, p.spec->name + " truth " + kRunLabels[static_cast<std::size_t>(run)]);
        TruthRunSettings settings;
        settings.h = run == 0 ? p.h : run == 1 ? p.h / 2 : p.h / 4;
        if (run == 3) settings.ball_offset = Vec3(kNudge, kNudge, kNudge);
        p.runs[static_cast<std::size_t>(run)] = truth_run(*p.spec, settings);
        if (++p.done == kRuns) {  // the last of its runs: judge it, cache it, free the runs
            CaseTruth t = analyse(*p.spec, p.key, p.h, p.runs);
            write_cached(cache_dir, t);
            for (auto& r : p.runs) Trajectory().swap(r);
            std::lock_guard guard(lock);
            known[p.key] = std::move(t);
        }
    });
    std::vector<CaseTruth> result;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        CaseTruth t = known.at(keys[i]);
        t.case_name = cases[i]->name;
        result.push_back(std::move(t));
    }
    return result;
}

EngineResult converged_result(const CaseTruth& truth) {
    EngineResult r;
    r.case_name = truth.case_name;
    r.engine = "converged";
    for (const auto& m : truth.metrics)
        if (m.predictable) r.metrics.push_back({m.name, m.value});
    return r;
}

std::vector<TruthRow> truth_rows(const std::vector<CaseTruth>& truths) {
    std::vector<TruthRow> rows;
    for (const auto& t : truths)
        for (const auto& m : t.metrics)
            rows.push_back({t.case_name, m.name, m.value, m.error_estimate, m.observed_order, m.predictable, m.reason,
                            m.phase_begin, t.horizon, m.runs});
    return rows;
}

}  // namespace tramp
