#include "validation/diagnosis.hpp"

#include "core/engine_names.hpp"
#include "runs/parallel.hpp"
#include "tables/physical_parameters.hpp"
#include "tables/check_tally.hpp"
#include "validation/attribution.hpp"
#include "validation/consensus.hpp"

#include <algorithm>
#include <cmath>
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
    DiagnosisRow* row;
    std::string engine;
    std::vector<Discrepancy> rows;
    std::vector<std::string> parameters;
    Stages stages;
    std::optional<Metrics> base;  // the engine's metrics as the suspect ran (from the jobs, else a run)
    std::vector<std::optional<Metrics>> stepped;  // one per parameter, changed by kProbeStep
    std::vector<std::optional<Fit>> first;  // one per parameter: the estimate from the smooth rows
    std::vector<Candidate> candidates;
};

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

std::optional<Metrics> metrics_of_job(const std::vector<EngineResult>& results, const Plan& p) {
    for (const auto& r : results)
        if (r.case_name == p.row->case_name && r.engine == p.engine) {
            for (const auto& d : p.rows)
                if (!find_metric(r.metrics, d.metric)) return std::nullopt;
            return r.metrics;
        }
    return std::nullopt;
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
    Plan p{&row, std::string(lineage_of(*runnable)->probe), {}, {}, {}, {}, {}, {}, {}};
    const CaseSpec as_run = c.as_run_by(p.engine);
    p.rows = discrepancies(checks, of_one_code(row.suspect, *runnable), as_run.run.dt);
    if (p.rows.empty()) return std::nullopt;
    p.parameters = parameters_to_vary(c);
    p.stages = stages_for(p.rows);
    p.base = metrics_of_job(*in.results, p);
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

void run_tasks(const DiagnosisInput& in, const std::vector<Task>& tasks) {
    parallel_for(static_cast<int>(tasks.size()), in.jobs, [&](int t) {
        const Task& task = tasks[t];
        const Plan& p = *task.plan;
        auto probe = task.parameter < 0
            ? std::nullopt
            : std::optional<Override>(relative_change(p.parameters[task.parameter], task.change, p.engine));
        *task.slot = probe_run(in.cases_dir, in.overrides, p.row->case_name, p.engine, p.stages, probe);
    });
}

// Every parameter changed by kProbeStep, and the first estimate of its change from the smooth rows.
void first_estimates(const DiagnosisInput& in, std::vector<Plan>& plans) {
    std::vector<Task> tasks;
    for (auto& p : plans) {
        if (!p.base) tasks.push_back({&p, -1, 0, &p.base});
        for (int i = 0; i < static_cast<int>(p.parameters.size()); ++i)
            tasks.push_back({&p, i, kProbeStep, &p.stepped[i]});
    }
    run_tasks(in, tasks);
    for (auto& p : plans) {
        // One smooth row is fitted by every parameter alike: the rough ones then rank them.
        const auto smooth = smooth_rows(p.rows);
        const auto& ranked = smooth.size() > 1 ? smooth : p.rows;
        for (std::size_t i = 0; i < p.parameters.size(); ++i)
            if (p.base && p.stepped[i]) p.first[i] = fit(ranked, *p.base, *p.stepped[i], kProbeStep);
    }
}

// A defect in an engine acts on every case it runs: the estimates from the statics of all the
// engine's cases together, the best `kPooled` of them, are tried in each case too (a case whose
// dynamics are too rough for a small step to read gets its change from the cases that can).
constexpr int kPooled = 3;

// The change of `key` that the statics of the engine's cases ask for together, from each case's
// run of `key` changed by `change_of(plan)` into `run_of(plan)`; none without statics.
template <typename Run, typename Change>
std::optional<Fit> pooled_fit(const std::vector<Plan>& plans, const std::string& engine, const std::string& key,
                              const Run& run_of, const Change& change_of) {
    FitSums total;
    for (const auto& p : plans) {
        const auto at = std::find(p.parameters.begin(), p.parameters.end(), key);
        if (p.engine != engine || at == p.parameters.end() || !p.base) continue;
        const int i = static_cast<int>(at - p.parameters.begin());
        const std::optional<Metrics>* run = run_of(p, i);
        if (!run || !*run) continue;
        if (const auto sums = fit_sums(static_rows(p.rows), *p.base, **run, change_of(p, i)))
            total.sd += sums->sd, total.ss += sums->ss, total.dd += sums->dd;
    }
    if (!(total.ss > 0) || !(total.dd > 0)) return std::nullopt;
    return Fit{-total.sd / total.ss, total.sd * total.sd / (total.ss * total.dd)};
}

// The kPooled parameters the engine's statics explain best together, from the small steps.
std::vector<std::pair<std::string, double>> pooled(const std::vector<Plan>& plans, const std::string& engine) {
    std::vector<std::tuple<double, std::string, double>> ranked;  // explained, parameter, change
    for (const auto& key : physical_parameters()) {
        const auto f = pooled_fit(
            plans, engine, key, [](const Plan& p, int i) { return &p.stepped[i]; },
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
    std::sort(own.begin(), own.end(), [&](int a, int b) { return p.first[a]->explained > p.first[b]->explained; });
    if (own.size() > kOwn) own.resize(kOwn);
    for (const int i : own) p.candidates.push_back({i, p.first[i]->change, false, {}, {}});
    for (const auto& [key, change] : pool) {
        const auto at = std::find(p.parameters.begin(), p.parameters.end(), key);
        if (at != p.parameters.end())
            p.candidates.push_back({static_cast<int>(at - p.parameters.begin()), change, true, {}, {}});
    }
}

// Runs every candidate not yet run at its change (a change within kProbeStep reuses the small step).
void run_candidates(const DiagnosisInput& in, std::vector<Plan>& plans) {
    std::vector<Task> tasks;
    for (auto& p : plans)
        for (auto& c : p.candidates)
            if (c.run)
                continue;
            else if (std::abs(c.change) > kProbeStep)
                tasks.push_back({&p, c.parameter, c.change, &c.run});
            else
                c.run = p.stepped[c.parameter], c.change = kProbeStep;
    run_tasks(in, tasks);
}

// Each candidate's change corrected by a secant along its chord, on its case's smooth rows, a
// pooled one on the statics of all the engine's cases: the first estimate is linear, and at a
// coarse dt a change 1% off still moves the rough metrics by their roughness.
void correct(std::vector<Plan>& plans) {
    std::vector<std::vector<double>> next(plans.size());
    for (std::size_t k = 0; k < plans.size(); ++k)
        for (const auto& c : plans[k].candidates) {
            std::optional<Fit> f;
            if (c.pooled)
                f = pooled_fit(
                    plans, plans[k].engine, plans[k].parameters[c.parameter],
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
    for (std::size_t k = 0; k < plans.size(); ++k)
        for (std::size_t j = 0; j < plans[k].candidates.size(); ++j) {
            plans[k].candidates[j].change = next[k][j];
            plans[k].candidates[j].run.reset();
        }
}

void fit_candidates(std::vector<Plan>& plans) {
    for (auto& p : plans)
        for (auto& c : p.candidates) c.fit = c.run ? fit(p.rows, *p.base, *c.run, c.change) : std::nullopt;
}

// Each candidate run at its change, its change corrected by a secant along that chord, run again
// and fitted on every failed metric: the true parameter taken the whole way back reproduces the
// other side, jumps of contact durations and energy included, where a wrong one does not.
void chords(const DiagnosisInput& in, std::vector<Plan>& plans) {
    for (auto& p : plans) add_candidates(p, pooled(plans, p.engine));
    run_candidates(in, plans);
    correct(plans);
    run_candidates(in, plans);
    fit_candidates(plans);
}

// The share parameter `key` explains of a case at best (0 when it was not tried there).
double explained_by(const Plan& p, const std::string& key) {
    double best = 0;
    for (const auto& c : p.candidates)
        if (c.fit && p.parameters[c.parameter] == key) best = std::max(best, c.fit->explained);
    return best;
}

const Candidate* best_candidate(const Plan& p) {
    const Candidate* best = nullptr;
    for (const auto& c : p.candidates)
        if (c.fit && (!best || c.fit->explained > best->fit->explained)) best = &c;
    return best;
}

// The engine's common explanation: a defect acts on every case the engine runs with one factor
// (the suspect's value over the table's), so the parameter that explains the most cases enough,
// with the median of their factors; none when no case is explained.
struct Common {
    std::string parameter;
    double factor = 1;
};

std::optional<Common> common_explanation(const std::vector<Plan>& plans, const std::string& engine) {
    std::map<std::string, std::vector<double>> factors;
    for (const auto& p : plans)
        if (const Candidate* c = best_candidate(p); p.engine == engine && c && c->fit->explained >= kExplainedEnough)
            factors[p.parameters[c->parameter]].push_back(factor_of(c->fit->change));
    const auto most = std::max_element(factors.begin(), factors.end(),
                                       [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
    if (most == factors.end()) return std::nullopt;
    auto& f = most->second;
    std::nth_element(f.begin(), f.begin() + f.size() / 2, f.end());
    return Common{most->first, f[f.size() / 2]};
}

// The common explanation tried, at its factor, on every case of the engine that has not tried it.
void try_common(const DiagnosisInput& in, std::vector<Plan>& plans, const std::map<std::string, Common>& common) {
    for (auto& p : plans) {
        const auto c = common.find(p.engine);
        if (c == common.end()) continue;
        const auto at = std::find(p.parameters.begin(), p.parameters.end(), c->second.parameter);
        const int i = static_cast<int>(at - p.parameters.begin());
        // Tried already when a candidate of the parameter came within 1% of the common change.
        const double change = 1 / c->second.factor - 1;
        const bool tried = std::any_of(p.candidates.begin(), p.candidates.end(), [&](const Candidate& k) {
            return k.parameter == i && k.fit && std::abs(k.fit->change - change) <= 0.01 * std::abs(change);
        });
        if (at != p.parameters.end() && !tried) p.candidates.push_back({i, change, true, {}, {}});
    }
    run_candidates(in, plans);
    fit_candidates(plans);
}

// The best explanation of a case: the engine's common one when it explains enough here, else the
// case's own best.
const Candidate* best_of(const Plan& p, const std::optional<Common>& common) {
    const bool shared = common && explained_by(p, common->parameter) >= kExplainedEnough;
    const Candidate* best = nullptr;
    for (const auto& c : p.candidates) {
        if (!c.fit || (shared && p.parameters[c.parameter] != common->parameter)) continue;
        if (!best || c.fit->explained > best->fit->explained) best = &c;
    }
    return best;
}

}  // namespace

std::vector<DiagnosisRow> diagnose(const DiagnosisInput& in) {
    std::vector<DiagnosisRow> rows;
    std::vector<const CaseSpec*> failing;
    for (const CaseSpec* c : in.cases) {
        const auto checks = checks_of(*in.outcomes, c->name);
        if (std::none_of(checks.begin(), checks.end(),
                         [](const CheckResult* r) { return r->status == CheckStatus::fail; }))
            continue;
        std::vector<std::string> planted;
        for (const auto& v : c->variants) planted.push_back(v.engine);
        const Consensus consensus = find_consensus(checks, planted);
        rows.push_back({c->name, consensus.suspect, consensus.agrees, consensus.disagrees, "", {}, {}});
        failing.push_back(c);
    }
    std::vector<Plan> plans;
    for (std::size_t k = 0; k < rows.size(); ++k)
        if (auto p = plan_for(in, *failing[k], checks_of(*in.outcomes, failing[k]->name), rows[k]))
            plans.push_back(std::move(*p));
    first_estimates(in, plans);
    chords(in, plans);
    std::map<std::string, Common> common;
    for (const auto& p : plans)
        if (const auto c = common_explanation(plans, p.engine)) common.emplace(p.engine, *c);
    try_common(in, plans, common);
    for (const auto& p : plans)
        if (const Candidate* best =
                best_of(p, common.count(p.engine) ? std::optional(common.at(p.engine)) : std::nullopt)) {
            p.row->parameter = p.parameters[best->parameter];
            p.row->factor = factor_of(best->fit->change);
            p.row->explained = best->fit->explained;
        }
    return rows;
}

}  // namespace tramp
