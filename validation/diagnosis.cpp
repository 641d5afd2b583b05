#include "validation/diagnosis.hpp"

#include "core/engine_names.hpp"
#include "core/metric_families.hpp"
#include "runs/parallel.hpp"
#include "tables/check_tally.hpp"
#include "tables/csv.hpp"
#include "tables/physical_parameters.hpp"
#include "validation/attribution.hpp"
#include "validation/consensus.hpp"
#include "validation/horizon.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <tuple>

namespace tramp {

namespace {

// A change of one parameter to try on a case along its chord, with the run and the fit it gave.
struct Candidate {
    int parameter;
    double change;
    bool pooled;  // from the statics of every case the engine runs
    std::optional<Metrics> run;
    std::optional<Fit> fit;
};

// One case's attribution: the engine that stands for the suspect, what failed, what to vary.
struct Plan {
    DiagnosisRow* row = nullptr;
    std::string engine;  // whose runs stand for the suspect (core/engine_names.hpp's probe)
    std::string group;  // the suspect's code: a defect in it acts on every case it runs
    bool twin = false;  // `engine` is the suspect's twin (Lineage::twin): it moves from the consensus
    // The suspect's value over the table's for a change along this plan's chords: its own engine
    // moves from the suspect's value back by 1 + η; a twin from the table's toward the suspect.
    double factor(double change) const { return twin ? 1 + change : factor_of(change); }
    std::vector<Discrepancy> rows;  // the failed checks
    std::vector<Discrepancy> held;  // the passed ones, which an explanation must keep
    std::vector<Discrepancy> rough;  // failed rows no chord found smooth: what no factor backs
    std::vector<std::string> jumped;  // the failed rows across a change of phase structure, one line each
    std::vector<Discrepancy> jumped_rows;  // those rows
    std::vector<std::string> parameters;
    Stages stages;
    std::optional<Metrics> base;  // the engine's metrics as the suspect ran (from the jobs, else a run)
    std::optional<Metrics> nudged;  // the first parameter changed by kChaosNudge: which rows are steady
    std::vector<std::optional<Metrics>> stepped;  // one per parameter, changed by kProbeStep
    std::vector<std::optional<Fit>> first;  // one per parameter: the estimate from the smooth rows
    std::vector<Candidate> candidates;
    double node_steps = 0;  // what one probe run costs: the nodes times the steps its stages take
    // When it is probed: round 0; round 1 for a dear case (defer_dear_cases), probed only when the
    // common explanation of round 0 leaves it unexplained; round 2 for a dear case it explained.
    int round = 0;
};

// The round of a plan whose every failed row was set apart before any probe: never probed.
constexpr int kNotProbed = 3;

std::vector<const CheckResult*> checks_of(const std::vector<CheckResult>& outcomes, const std::string& name) {
    std::vector<const CheckResult*> checks;
    for (const auto& c : outcomes)
        if (c.spec.case_name == name) checks.push_back(&c);
    return checks;
}

// The suspects of the first one's code: the sources one engine's finite differences stand for.
std::vector<std::string> of_one_code(const std::vector<std::string>& suspect, const std::string& first) {
    std::vector<std::string> group;
    for (const auto& s : suspect)
        if (lineage_of(s)->code == lineage_of(first)->code) group.push_back(s);
    return group;
}

// The failed rows and the held ones: what an explanation is judged on.
std::vector<Discrepancy> judged_rows(const Plan& p) {
    std::vector<Discrepancy> rows = p.rows;
    rows.insert(rows.end(), p.held.begin(), p.held.end());
    return rows;
}

// Every failed row, those set apart included, and the held ones: what a run of a change must take
// back to back a case whose rows were set apart.
std::vector<Discrepancy> whole_rows(const Plan& p) {
    std::vector<Discrepancy> rows = judged_rows(p);
    rows.insert(rows.end(), p.rough.begin(), p.rough.end());
    rows.insert(rows.end(), p.jumped_rows.begin(), p.jumped_rows.end());
    return rows;
}

std::optional<Metrics> metrics_of_job(const std::vector<EngineResult>& results, const Plan& p) {
    for (const auto& r : results)
        if (r.case_name == p.row->case_name && r.engine == p.engine) {
            for (const auto& d : whole_rows(p))
                if (!find_metric(r.metrics, d.metric)) return std::nullopt;
            return r.metrics;
        }
    return std::nullopt;
}

// The rows inside the case's predictable horizon (validation/horizon.hpp): past it a path depends
// on the parameters chaotically, and a tiny change of any of them fits it.
std::vector<Discrepancy> predictable(const DiagnosisInput& in, const CaseSpec& c, std::vector<Discrepancy> rows) {
    if (!in.truths) return rows;
    std::erase_if(rows,
                  [&](const Discrepancy& d) { return unpredictable_reason(*in.truths, c.name, d.metric).has_value(); });
    return rows;
}

// The contact phases in a run's metrics (its touch_k), at most `limit`.
int phases_of(const Metrics& metrics, const std::optional<int>& limit) {
    const int count = static_cast<int>(std::count_if(
        metrics.begin(), metrics.end(), [](const Metric& m) { return is_family(m.name, MetricFamilyId::touch); }));
    return limit ? std::min(count, *limit) : count;
}

// The contact phases inside the case's predictable horizon (validation/horizon.hpp): every one when
// the horizon is the whole run, else the first K the truth predicts (past it a path's phases answer
// a 1e-9 change of anything: seed_offcentre's model counts 10 at dt 1e-3, bullet 8).
std::optional<int> phase_limit(const DiagnosisInput& in, const CaseSpec& c) {
    if (!in.truths) return std::nullopt;
    for (const auto& t : *in.truths) {
        if (t.case_name != c.name || t.horizon >= c.run.duration) continue;
        return static_cast<int>(std::count_if(t.metrics.begin(), t.metrics.end(), [](const TruthMetric& m) {
            return m.predictable && is_family(m.name, MetricFamilyId::touch);
        }));
    }
    return std::nullopt;
}

// A source's contact phases in the case, at most `limit`: its job's, or the converged truth's.
std::optional<int> contact_phases(const DiagnosisInput& in, const std::string& case_name, const std::string& source,
                                  const std::optional<int>& limit) {
    for (const auto& r : *in.results)
        if (r.case_name == case_name && r.engine == source) return phases_of(r.metrics, limit);
    if (in.truths && source_id(source) == SourceId::converged)
        for (const auto& t : *in.truths)
            if (t.case_name == case_name) {
                Metrics metrics;
                for (const auto& m : t.metrics) metrics.push_back({m.name, m.value});
                return phases_of(metrics, limit);
            }
    return std::nullopt;
}

std::string short_number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.5g", value);
    return text;
}

// "contact_duration_2 0.128 → 0.052": the other side's value, then the suspect's.
std::string values_text(const Discrepancy& r) {
    return r.metric + " " + short_number(r.other_value) + " → " + short_number(r.suspect_value);
}

// The consensus's contact phases in the case, at most `limit`: those of its first member that ran
// the dynamics (a job or the converged truth); its members agree, so they count the same.
std::optional<int> consensus_phases(const DiagnosisInput& in, const DiagnosisRow& row,
                                    const std::optional<int>& limit) {
    for (const auto& source : row.agrees)
        if (const auto n = contact_phases(in, row.case_name, source, limit); n && *n > 0) return n;
    return std::nullopt;
}

// Where the suspect counts other contact phases than the consensus inside the horizon, its dynamic
// rows cross a jump (two phases merged or one split): its phases number other events, and no
// smooth change explains them. They are set apart, failed and held, the failed ones with a line.
void set_apart_jumps(const DiagnosisInput& in, const CaseSpec& c, Plan& p) {
    const auto limit = phase_limit(in, c);
    const auto theirs = consensus_phases(in, *p.row, limit);
    for (auto* rows : {&p.rows, &p.held})
        std::erase_if(*rows, [&](const Discrepancy& r) {
            const auto mine = contact_phases(in, c.name, r.suspect, limit);
            if (stage_of(r.metric) != Stage::dynamic || !mine || !theirs || *mine == *theirs) return false;
            const std::string line = "jumped: " + values_text(r) +
                " (phase structure changed: " + std::to_string(*theirs) + " → " + std::to_string(*mine) +
                " contact phases" + (limit ? " in the horizon" : "") + ")";
            if (rows == &p.rows) p.jumped_rows.push_back(r);
            if (rows == &p.rows && std::find(p.jumped.begin(), p.jumped.end(), line) == p.jumped.end())
                p.jumped.push_back(line);
            return true;
        });
}

// The attribution a case gets: a failed validation check, a suspect that can be run again, and a
// failed metric with a derivative.
std::optional<Plan> plan_for(const DiagnosisInput& in, const CaseSpec& c, const std::vector<const CheckResult*>& checks,
                             DiagnosisRow& row) {
    const bool validation_failed = std::any_of(checks.begin(), checks.end(), [](const CheckResult* r) {
        return r->status == CheckStatus::fail && !is_regression(r->spec);
    });
    const auto runnable = std::find_if(row.suspect.begin(), row.suspect.end(),
                                       [](const std::string& s) { return !lineage_of(s)->probe.empty(); });
    if (!validation_failed || runnable == row.suspect.end()) return std::nullopt;
    Plan p{};
    p.row = &row;
    p.engine = std::string(lineage_of(*runnable)->probe);
    p.group = std::string(lineage_of(*runnable)->code);
    const CaseSpec as_run = c.as_run_by(p.engine);
    const auto suspects = of_one_code(row.suspect, *runnable);
    p.rows = predictable(in, c, discrepancies(checks, suspects, as_run.run.dt));
    if (p.rows.empty()) return std::nullopt;
    p.held = predictable(in, c, held_rows(checks, suspects, as_run.run.dt));
    set_apart_jumps(in, c, p);
    // Every failed row jumped: nothing to fit or probe; only the run of its group's common
    // explanation can back it (run_common_on_set_apart).
    if (p.rows.empty()) p.round = kNotProbed;
    p.twin = lineage_of(*runnable)->twin;
    if (p.twin)  // the twin's runs must reach the suspect's values: the other side of each row
        for (auto* rows : {&p.rows, &p.held})
            for (auto& r : *rows) r.scaled = -r.scaled;
    p.parameters = parameters_to_vary(c);
    p.stages = stages_for(whole_rows(p));
    p.base = metrics_of_job(*in.results, p);
    p.node_steps =
        as_run.scene.total_nodes() * (p.stages.dynamic ? std::max(1.0, as_run.run.duration / as_run.run.dt) : 1.0);
    p.stepped.resize(p.parameters.size());
    p.first.resize(p.parameters.size());
    return p;
}

// One engine's run of a case with one parameter changed (none: as the suspect ran it), into `slot`.
struct Task {
    const Plan* plan;
    int parameter;  // −1: none
    double change;
    std::optional<Metrics>* slot;
};

// The probe runs on the job pool, counted: what the diagnosis cost.
struct Prober {
    const DiagnosisInput& in;
    int runs = 0;
    void run(const std::vector<Task>& tasks) {
        runs += static_cast<int>(tasks.size());
        parallel_for(static_cast<int>(tasks.size()), in.jobs, [&](int t) {
            const Task& task = tasks[t];
            const Plan& p = *task.plan;
            auto probe = task.parameter < 0
                ? std::nullopt
                : std::optional<Override>(relative_change(p.parameters[task.parameter], task.change, p.engine));
            *task.slot = probe_run(in.cases_dir, in.overrides, p.row->case_name, p.engine, p.stages, probe);
        });
    }
};

// Every parameter changed by kProbeStep, and the first estimate of its change from the steady,
// smooth rows, for the plans of `round`; every plan's base run.
void first_estimates(Prober& probes, std::vector<Plan>& plans, int round) {
    std::vector<Task> tasks;
    for (auto& p : plans) {
        if (!p.base) tasks.push_back({&p, -1, 0, &p.base});
        if (p.round != round) continue;
        if (!p.parameters.empty()) tasks.push_back({&p, 0, kChaosNudge, &p.nudged});
        for (int i = 0; i < static_cast<int>(p.parameters.size()); ++i)
            tasks.push_back({&p, i, kProbeStep, &p.stepped[i]});
    }
    probes.run(tasks);
    for (auto& p : plans) {
        if (p.round != round) continue;
        if (p.base && p.nudged && p.stepped[0]) {
            p.rows = steady_rows(p.rows, *p.base, *p.nudged, *p.stepped[0]);
            p.held = steady_rows(p.held, *p.base, *p.nudged, *p.stepped[0]);
        }
        // One smooth row is fitted by every parameter alike: the rough ones then rank them.
        const auto smooth = smooth_rows(p.rows);
        const auto& ranked = smooth.size() > 1 ? smooth : p.rows;
        for (std::size_t i = 0; i < p.parameters.size(); ++i)
            if (p.base && p.stepped[i]) p.first[i] = fit(ranked, p.held, *p.base, *p.stepped[i], kProbeStep);
    }
}

// A defect in an engine acts on every case it runs: the estimates from the statics of all the
// engine's cases together, the best `kPooled` of them, are tried in each case too (a case whose
// dynamics are too rough for a small step to read gets its change from the cases that can).
constexpr int kPooled = 3;

// The change of `key` that the statics of the engine's cases ask for together, from each case's
// run of `key` changed by `change_of(plan)` into `run_of(plan)`; none without statics.
template <typename Run, typename Change>
std::optional<Fit> pooled_fit(const std::vector<Plan>& plans, const std::string& group, const std::string& key,
                              const Run& run_of, const Change& change_of) {
    FitSums total;
    for (const auto& p : plans) {
        const auto at = std::find(p.parameters.begin(), p.parameters.end(), key);
        if (p.group != group || at == p.parameters.end() || !p.base) continue;
        const int i = static_cast<int>(at - p.parameters.begin());
        const std::optional<Metrics>* run = run_of(p, i);
        if (!run || !*run) continue;
        if (const auto sums = fit_sums(static_rows(p.rows), *p.base, **run, change_of(p, i)))
            total.sd += sums->sd, total.ss += sums->ss, total.dd += sums->dd;
    }
    if (!(total.ss > 0) || !(total.dd > 0)) return std::nullopt;
    const double share = total.sd * total.sd / (total.ss * total.dd);
    return Fit{-total.sd / total.ss, share, share, 0};
}

// The kPooled parameters the engine's statics explain best together, from the small steps.
std::vector<std::pair<std::string, double>> pooled(const std::vector<Plan>& plans, const std::string& group) {
    std::vector<std::tuple<double, std::string, double>> ranked;  // explained, parameter, change
    for (const auto& key : physical_parameters()) {
        const auto f = pooled_fit(
            plans, group, key, [](const Plan& p, int i) { return &p.stepped[i]; },
            [](const Plan&, int) { return kProbeStep; });
        if (f && std::abs(f->change) <= kLargestChange) ranked.emplace_back(f->explained, key, f->change);
    }
    std::sort(ranked.begin(), ranked.end(),
              [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
    std::vector<std::pair<std::string, double>> best;
    for (const auto& [explained, key, change] : ranked)
        if (static_cast<int>(best.size()) < kPooled) best.emplace_back(key, change);
    return best;
}

// The chords to try on a case: the kOwn parameters its own smooth rows explain best, and the
// pooled ones.
constexpr int kOwn = 2;

void add_candidates(Plan& p, const std::vector<std::pair<std::string, double>>& pool) {
    std::vector<int> own;
    for (int i = 0; i < static_cast<int>(p.parameters.size()); ++i)
        if (p.first[i] && std::abs(p.first[i]->change) <= kLargestChange) own.push_back(i);
    std::sort(own.begin(), own.end(), [&](int a, int b) { return better(*p.first[a], *p.first[b]); });
    if (own.size() > kOwn) own.resize(kOwn);
    for (const int i : own) p.candidates.push_back({i, p.first[i]->change, false, {}, {}});
    for (const auto& [key, change] : pool) {
        const auto at = std::find(p.parameters.begin(), p.parameters.end(), key);
        if (at != p.parameters.end())
            p.candidates.push_back({static_cast<int>(at - p.parameters.begin()), change, true, {}, {}});
    }
}

// Two changes within 1% of each other are one trial.
bool same_change(double a, double b) { return std::abs(a - b) <= 0.01 * std::abs(b); }

// Runs every candidate not yet run at its change (the small step's change reuses its run, where
// there is one; a change below it is run, since its sign may be the other).
void run_candidates(Prober& probes, std::vector<Plan>& plans) {
    std::vector<Task> tasks;
    for (auto& p : plans)
        for (auto& c : p.candidates)
            if (c.run)
                continue;
            else if (!same_change(c.change, kProbeStep) || !p.stepped[c.parameter])
                tasks.push_back({&p, c.parameter, c.change, &c.run});
            else
                c.run = p.stepped[c.parameter], c.change = kProbeStep;
    probes.run(tasks);
}

// Each candidate's change corrected by a secant along its chord, on its case's smooth rows, a
// pooled one on the statics of all the engine's cases: the first estimate is linear, and at a
// coarse dt a change 1% off still moves the rough metrics by their roughness.
void correct(std::vector<Plan>& plans, int round) {
    std::vector<std::vector<double>> next(plans.size());
    for (std::size_t k = 0; k < plans.size(); ++k) {
        if (plans[k].round != round) continue;
        for (const auto& c : plans[k].candidates) {
            std::optional<Fit> f;
            if (c.pooled)
                f = pooled_fit(
                    plans, plans[k].group, plans[k].parameters[c.parameter],
                    [](const Plan& p, int i) -> const std::optional<Metrics>* {
                        for (const auto& own : p.candidates)
                            if (own.parameter == i && !own.pooled) return &own.run;
                        return nullptr;
                    },
                    [](const Plan& p, int i) {
                        for (const auto& own : p.candidates)
                            if (own.parameter == i && !own.pooled) return own.change;
                        return kProbeStep;
                    });
            else if (c.run)
                f = fit(smooth_rows(plans[k].rows), *plans[k].base, *c.run, c.change);
            next[k].push_back(f && std::abs(f->change) <= kLargestChange ? f->change : c.change);
        }
    }
    for (std::size_t k = 0; k < plans.size(); ++k)
        for (std::size_t j = 0; j < next[k].size(); ++j) {
            plans[k].candidates[j].change = next[k][j];
            plans[k].candidates[j].run.reset();
        }
}

// The rows the chords run so far find smooth (attribution.hpp, smooth_along) are kept, failed and
// held; the failed others are set apart as what no factor backs.
void keep_smooth(std::vector<Plan>& plans, int round) {
    for (auto& p : plans) {
        if (p.round != round || !p.base) continue;
        std::vector<Chord> along;
        for (const auto& c : p.candidates)
            if (c.run && p.stepped[c.parameter]) along.push_back({&*p.stepped[c.parameter], &*c.run, c.change});
        p.rows = smooth_along(p.rows, *p.base, along, &p.rough);
        p.held = smooth_along(p.held, *p.base, along, nullptr);
    }
}

void fit_candidates(std::vector<Plan>& plans) {
    for (auto& p : plans)
        for (auto& c : p.candidates) c.fit = c.run ? fit(p.rows, p.held, *p.base, *c.run, c.change) : std::nullopt;
}

// Each candidate run at its change, its change corrected by a secant along that chord, run again
// and fitted on every failed metric: the true parameter taken the whole way back reproduces the
// other side, jumps of contact durations and energy included, where a wrong one does not.
void chords(Prober& probes, std::vector<Plan>& plans, int round) {
    for (auto& p : plans)
        if (p.round == round) add_candidates(p, pooled(plans, p.group));
    run_candidates(probes, plans);
    correct(plans, round);
    run_candidates(probes, plans);
    keep_smooth(plans, round);
    fit_candidates(plans);
}

const Candidate* best_candidate(const Plan& p) {
    const Candidate* best = nullptr;
    for (const auto& c : p.candidates)
        if (c.fit && (!best || better(*c.fit, *best->fit))) best = &c;
    return best;
}

// The engine's common explanation: a defect acts on every case the engine runs with one factor
// (the suspect's value over the table's), so the parameter that is the best explanation of the
// most cases enough, at the factor that explains the most of them when tried on all. A rough case
// (a coarse dt, a chaotic path) can be fitted by a tiny change of almost any parameter, so the
// factor is not the median of the cases' own: each case's own factor is tried on every case, and
// the factor a smooth case found is the one the others confirm.
struct Common {
    std::string parameter;
    double change = 0;  // along the chords of the group's plans (Plan::factor turns it into a factor)
};

// The candidates of `key` run at `change` (within 1%), with their fits.
std::vector<const Candidate*> candidates_at(const Plan& p, const std::string& key, double change) {
    std::vector<const Candidate*> found;
    for (const auto& c : p.candidates)
        if (c.fit && p.parameters[c.parameter] == key && same_change(c.change, change)) found.push_back(&c);
    return found;
}

// The most a run of `t` on the case itself takes back (Fit::explained from `reproduced`), and the
// best fit along the chords of those runs.
std::optional<Fit> best_reproduced(const Plan& p, const Common& t) {
    std::optional<Fit> best;
    for (const Candidate* c : candidates_at(p, t.parameter, t.change))
        if (const auto run = reproduced(p.rows, p.held, *p.base, *c->run, c->change);
            run && (!best || better(*run, *best)))
            best = run;
    return best;
}
std::optional<Fit> best_chord(const Plan& p, const Common& t) {
    std::optional<Fit> best;
    for (const Candidate* c : candidates_at(p, t.parameter, t.change))
        if (!best || better(*c->fit, *best)) best = c->fit;
    return best;
}

// The explanations to try on every case of a group: each case's best that explains enough, as
// (parameter, change). Every change of the parameter most cases name; of the others the change of
// the case it explains best. Cases that name different parameters (a bounce that a weaker dashpot
// and a higher drop both take back) are settled by what each proposal does to the other cases.
std::vector<Common> proposals(const std::vector<Plan>& plans, const std::string& group) {
    std::map<std::string, std::vector<std::pair<double, double>>> named;  // parameter → (explained, change)
    for (const auto& p : plans)
        if (const Candidate* c = best_candidate(p); p.group == group && c && c->fit->explained >= kExplainedEnough)
            named[p.parameters[c->parameter]].emplace_back(c->fit->explained, c->fit->change);
    const auto most = std::max_element(named.begin(), named.end(),
                                       [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
    std::vector<Common> tried;
    for (const auto& [key, found] : named)
        if (key == most->first)
            for (const auto& f : found) tried.push_back({key, f.second});
        else
            tried.push_back({key, std::max_element(found.begin(), found.end())->second});
    return tried;
}

// Every proposal tried, as a candidate, on every case of the group up to `round` that has not run it.
void try_proposals(Prober& probes, std::vector<Plan>& plans, const std::string& group, const std::vector<Common>& tried,
                   int round) {
    for (auto& p : plans) {
        if (p.group != group || p.round > round) continue;
        for (const auto& t : tried) {
            const auto at = std::find(p.parameters.begin(), p.parameters.end(), t.parameter);
            if (at != p.parameters.end() && candidates_at(p, t.parameter, t.change).empty())
                p.candidates.push_back({static_cast<int>(at - p.parameters.begin()), t.change, true, {}, {}});
        }
    }
    run_candidates(probes, plans);
    fit_candidates(plans);
}

// The proposal whose runs reproduce the most of the group's discrepancies, each case's share
// counted from 0 to 1 (a chaotic case that no change reproduces weighs nothing either way).
Common confirmed(const std::vector<Plan>& plans, const std::string& group, const std::vector<Common>& tried) {
    double best = -1;
    Common chosen = tried.front();
    for (const auto& t : tried) {
        double score = 0;
        for (const auto& p : plans)
            if (const auto run = p.group == group ? best_reproduced(p, t) : std::nullopt)
                score += std::clamp(run->explained, 0.0, 1.0);
        if (score > best) best = score, chosen = t;
    }
    return chosen;
}

// The secant steps along the dear cases' chords: a choice far off (×1.007 for a planted ×1.001
// radius) comes within 1% of the change in two or three (from ×1.007 to ×1.00100).
constexpr int kRefinements = 3;

// The dear cases of a group (round 1) were not probed, so no change was read off them, yet a
// smooth one reads it best (big_drop's dashpots at ×0.901 where the cheaper cases chose ×0.914).
// Run at the group's choice, each one's chord, from its run as planted to that run, refines the
// change by one secant step; the refined changes that differ are proposals too.
std::vector<Common> refined_on_dear_cases(const std::vector<Plan>& plans, const std::string& group,
                                          const Common& choice) {
    std::vector<Common> refined;
    for (const auto& p : plans) {
        if (p.group != group || p.round != 1) continue;
        const auto chord = best_chord(p, choice);
        if (!chord || chord->explained < kExplainedEnough || std::abs(chord->change) > kLargestChange ||
            same_change(chord->change, choice.change))
            continue;
        if (std::none_of(refined.begin(), refined.end(),
                         [&](const Common& r) { return same_change(r.change, chord->change); }))
            refined.push_back({choice.parameter, chord->change});
    }
    return refined;
}

std::map<std::string, Common> common_explanations(Prober& probes, std::vector<Plan>& plans) {
    std::map<std::string, Common> common;
    std::vector<std::string> groups;
    for (const auto& p : plans)
        if (std::find(groups.begin(), groups.end(), p.group) == groups.end()) groups.push_back(p.group);
    for (const auto& group : groups) {
        std::vector<Common> tried = proposals(plans, group);
        if (tried.empty()) continue;
        try_proposals(probes, plans, group, tried, 0);
        Common choice = confirmed(plans, group, tried);  // by the cases probed
        try_proposals(probes, plans, group, {choice}, 1);
        for (int step = 0; step < kRefinements; ++step) {
            const std::vector<Common> refined = refined_on_dear_cases(plans, group, choice);
            if (refined.empty()) break;
            try_proposals(probes, plans, group, refined, 1);
            tried.insert(tried.end(), refined.begin(), refined.end());
            choice = confirmed(plans, group, tried);
        }
        common.emplace(group, choice);
    }
    return common;
}

// The explanation a case gets: the common one when its run here reproduces enough of the
// discrepancy, else when its chord does, else the case's own best.
std::optional<std::pair<std::string, Fit>> best_of(const Plan& p, const std::optional<Common>& common) {
    if (common) {
        if (const auto run = best_reproduced(p, *common); run && run->explained >= kExplainedEnough)
            return std::pair{common->parameter, *run};
        if (const auto chord = best_chord(p, *common); chord && chord->explained >= kExplainedEnough)
            return std::pair{common->parameter, *chord};
    }
    if (const Candidate* c = best_candidate(p)) return std::pair{p.parameters[c->parameter], *c->fit};
    return std::nullopt;
}

// Whether a run of the common explanation on the case takes back enough of its discrepancy.
bool explained_by_common(const Plan& p, const std::optional<Common>& common) {
    const auto run = common ? best_reproduced(p, *common) : std::nullopt;
    return run && run->explained >= kExplainedEnough;
}

// The dearest cases of a group that make up half of what its probe runs cost, each more than
// kDearer times the group's median case, wait for round 1 (big_drop's and threaded_drop's runs
// cost 76 and 107 seed drops', half of every probe run together), where they are
// probed only if the common explanation of the others does not explain them.
constexpr double kDearer = 4;

void defer_dear_cases(std::vector<Plan>& plans) {
    std::map<std::string, std::vector<Plan*>> groups;
    for (auto& p : plans)
        if (p.round != kNotProbed) groups[p.group].push_back(&p);
    for (auto& [group, members] : groups) {
        std::stable_sort(members.begin(), members.end(),
                         [](const Plan* a, const Plan* b) { return a->node_steps > b->node_steps; });
        const double median = members[members.size() / 2]->node_steps;  // the lower, dearest first
        double total = 0, deferred = 0;
        for (const Plan* p : members) total += p->node_steps;
        for (Plan* p : members) {
            if (deferred >= total / 2 || p->node_steps <= kDearer * median) break;
            p->round = 1;
            deferred += p->node_steps;
        }
    }
}

// The dear cases the common explanation leaves unexplained, probed as round 0 was; the others are
// done (round 2). The groups of those probed then choose their common explanation again, from
// every case's best as in round 0 and the choice so far.
void probe_unexplained(Prober& probes, std::vector<Plan>& plans, std::map<std::string, Common>& common) {
    std::vector<std::string> reopened;
    for (auto& p : plans) {
        if (p.round != 1) continue;
        const auto c = common.find(p.group);
        if (explained_by_common(p, c == common.end() ? std::nullopt : std::optional(c->second))) {
            p.round = 2;
        } else {
            p.candidates.clear();
            if (std::find(reopened.begin(), reopened.end(), p.group) == reopened.end()) reopened.push_back(p.group);
        }
    }
    if (reopened.empty()) return;
    first_estimates(probes, plans, 1);
    chords(probes, plans, 1);
    for (const auto& group : reopened) {
        std::vector<Common> tried = proposals(plans, group);
        if (const auto c = common.find(group); c != common.end()) tried.push_back(c->second);
        if (tried.empty()) continue;
        try_proposals(probes, plans, group, tried, 1);
        common.insert_or_assign(group, confirmed(plans, group, tried));
    }
}

// What no factor backs: the failed rows that jumped, then one line per metric of those no chord
// found smooth.
std::vector<std::string> unbacked_rows(const Plan& p) {
    std::vector<std::string> lines = p.jumped, seen;
    for (const auto& r : p.rough) {
        if (std::find(seen.begin(), seen.end(), r.metric) != seen.end()) continue;
        seen.push_back(r.metric);
        lines.push_back("not smooth: " + values_text(r) + " (off the small step's line along a chord that moved it)");
    }
    return lines;
}

// A smooth case: every failed row smooth, and its factor explains it. A case of the same group
// that names the same parameter on the other side of 1 is fitted on rows that do not follow the
// law the smooth case shows: its factor is not offered.
// A factor within kSmallestChange of 1 names a change no row resolves: set apart with its line.
void below_resolution(DiagnosisRow& r) {
    if (!r.factor || std::abs(*r.factor - 1) >= kSmallestChange) return;
    r.unbacked.push_back("below resolution: " + r.parameter + " ×" + csv::format_number(*r.factor) +
                         " (a change below 1e-6 of its value)");
    r.parameter.clear(), r.factor.reset(), r.explained.reset();
}

// A case with rows set apart is still backed by its group's common explanation where a run of it
// takes back kExplainedEnough of every failed row, those set apart included: the run shows what
// no chord can (seed_drop's stiffness 1% high splits its second contact; the run at ×1.01 merges
// it again). Runs the common change on each such case that has not run it.
void run_common_on_set_apart(Prober& probes, std::vector<Plan>& plans, const std::map<std::string, Common>& common) {
    for (auto& p : plans) {
        const auto c = common.find(p.group);
        const auto at = c == common.end() ? p.parameters.end()
                                          : std::find(p.parameters.begin(), p.parameters.end(), c->second.parameter);
        if (p.rough.empty() && p.jumped_rows.empty()) continue;
        if (at == p.parameters.end() || !p.base) continue;
        const bool ran = std::any_of(p.candidates.begin(), p.candidates.end(), [&](const Candidate& k) {
            return k.run && p.parameters[k.parameter] == c->second.parameter && same_change(k.change, c->second.change);
        });
        if (!ran) p.candidates.push_back({static_cast<int>(at - p.parameters.begin()), c->second.change, true, {}, {}});
    }
    run_candidates(probes, plans);
}

// The share of every failed row the common change's run takes back, none without such a run.
std::optional<Fit> whole_reproduced(const Plan& p, const Common& t) {
    std::vector<Discrepancy> failed = p.rows;
    failed.insert(failed.end(), p.rough.begin(), p.rough.end());
    failed.insert(failed.end(), p.jumped_rows.begin(), p.jumped_rows.end());
    std::optional<Fit> best;
    for (const auto& c : p.candidates)
        if (c.run && p.parameters[c.parameter] == t.parameter && same_change(c.change, t.change))
            if (const auto f = reproduced(failed, p.held, *p.base, *c.run, c.change); f && (!best || better(*f, *best)))
                best = f;
    return best;
}

// The row's explanation: the common change where its run takes back enough of every failed row,
// else the best of the smooth rows (best_of).
void name_explanation(const Plan& p, const std::map<std::string, Common>& common) {
    const auto c = common.find(p.group);
    const std::optional<Common> chosen = c == common.end() ? std::nullopt : std::optional(c->second);
    std::optional<std::pair<std::string, Fit>> best = best_of(p, chosen);
    if (!best || best->second.explained < kExplainedEnough)
        if (const auto whole = chosen ? whole_reproduced(p, *chosen) : std::nullopt;
            whole && whole->explained >= kExplainedEnough)
            best = std::pair{chosen->parameter, *whole};
    if (!best) return;
    p.row->parameter = best->first;
    p.row->factor = p.factor(best->second.change);
    p.row->explained = best->second.explained;
}

bool is_smooth_case(const Plan& p) {
    return p.rough.empty() && p.jumped_rows.empty() && p.row->explains() && p.row->factor;
}

void oppose_signs(const std::vector<Plan>& plans) {
    for (const auto& smooth : plans) {
        if (!is_smooth_case(smooth)) continue;
        const DiagnosisRow& s = *smooth.row;
        for (const auto& p : plans) {
            DiagnosisRow& r = *p.row;
            if (is_smooth_case(p) || p.group != smooth.group || r.parameter != s.parameter || !r.factor ||
                (*r.factor - 1) * (*s.factor - 1) >= 0)
                continue;
            r.unbacked.push_back("opposite sign: " + r.parameter + " ×" + short_number(*r.factor) + " against " +
                                 s.case_name + "'s ×" + short_number(*s.factor));
            r.parameter.clear(), r.factor.reset(), r.explained.reset();
        }
    }
}

}  // namespace

Diagnosis diagnose(const DiagnosisInput& in) {
    Diagnosis diagnosis;
    std::vector<DiagnosisRow>& rows = diagnosis.rows;
    std::vector<const CaseSpec*> failing;
    for (const CaseSpec* c : in.cases) {
        const auto checks = checks_of(*in.outcomes, c->name);
        if (std::none_of(checks.begin(), checks.end(),
                         [](const CheckResult* r) { return r->status == CheckStatus::fail; }))
            continue;
        std::vector<std::string> planted;
        for (const auto& v : c->variants) planted.push_back(v.engine);
        const Consensus consensus = find_consensus(checks, planted);
        rows.push_back({c->name, consensus.suspect, consensus.agrees, consensus.disagrees, "", {}, {}, {}});
        failing.push_back(c);
    }
    std::vector<Plan> plans;
    for (std::size_t k = 0; k < rows.size(); ++k)
        if (auto p = plan_for(in, *failing[k], checks_of(*in.outcomes, failing[k]->name), rows[k]))
            plans.push_back(std::move(*p));
    Prober probes{in};
    defer_dear_cases(plans);
    first_estimates(probes, plans, 0);
    chords(probes, plans, 0);
    std::map<std::string, Common> common = common_explanations(probes, plans);
    probe_unexplained(probes, plans, common);
    run_common_on_set_apart(probes, plans, common);
    for (const auto& p : plans) name_explanation(p, common);
    for (const auto& p : plans) {
        p.row->unbacked = unbacked_rows(p);
        below_resolution(*p.row);
    }
    oppose_signs(plans);
    diagnosis.probe_runs = probes.runs;
    return diagnosis;
}

}  // namespace tramp
