#include "reports/summary.hpp"

#include "core/engine_names.hpp"
#include "core/metric_families.hpp"
#include "reports/number_format.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace tramp::reports {

CheckTotals check_totals(const std::vector<CheckRow>& checks) {
    CheckTotals t;
    for (const auto& c : checks) {
        (c.regression() ? t.by_kind.regression : t.by_kind.validation).add(c.status);
        t.missing += c.status == CheckStatus::missing;
    }
    return t;
}

std::vector<std::string> check_value_cells(const CheckRow& c) {
    return {display_number(c.reference_value),
            display_number(c.candidate_value),
            display_number(c.difference),
            display_number(c.tolerance) + " " + c.kind_text(),
            c.ratio() ? display_number(*c.ratio(), 3) : "—",
            c.reason.empty() ? "—" : c.reason};
}

std::string totals_line(const CheckTotals& totals) { return format_totals(totals.by_kind); }

std::vector<const TruthRow*> truth_of(const RunData& data, const std::string& case_name) {
    std::vector<const TruthRow*> rows;
    for (const auto& r : data.truth)
        if (r.case_name == case_name) rows.push_back(&r);
    return rows;
}

std::optional<double> horizon_of(const RunData& data, const std::string& case_name) {
    const auto rows = truth_of(data, case_name);
    const bool all = std::all_of(rows.begin(), rows.end(), [](const TruthRow* r) { return r->predictable; });
    if (rows.empty() || all) return std::nullopt;
    return rows.front()->horizon;  // the same on every row of a case
}

const CheckRow* worst_check(const std::vector<CheckRow>& checks) {
    // A failed validation check says more than any regression row: the model against itself.
    const bool validation_failed = std::any_of(checks.begin(), checks.end(), [](const CheckRow& c) {
        return !c.regression() && c.status == CheckStatus::fail;
    });
    const CheckRow* worst = nullptr;
    for (const auto& c : checks)
        if (!c.unpredictable() && c.ratio() && !(validation_failed && c.regression()) &&
            (!worst || *c.ratio() > *worst->ratio()))
            worst = &c;
    return worst;
}

std::optional<double> MetricTable::value(const std::string& metric, const std::string& column) const {
    const auto it = values.find({metric, column});
    if (it == values.end()) return std::nullopt;
    return it->second;
}

namespace {

// A metric's family and index to group and order a table's rows by (core/metric_families.hpp); a
// name no family has is its own group.
std::pair<std::string, long> split_index(const std::string& name) {
    const auto m = parse_metric(name);
    return m ? std::pair<std::string, long>(m->family->name, m->index) : std::pair<std::string, long>(name, 0);
}

}  // namespace

MetricTable metric_table(const RunData& data, const std::string& case_name, bool with_baseline) {
    MetricTable table;
    std::vector<std::string> families, engines, baseline_engines;
    auto note = [&](const MetricRow& m, const std::string& column) {
        table.values[{m.metric, column}] = m.value;
        if (std::find(table.metrics.begin(), table.metrics.end(), m.metric) == table.metrics.end()) {
            table.metrics.push_back(m.metric);
            const auto family = split_index(m.metric).first;
            if (std::find(families.begin(), families.end(), family) == families.end()) families.push_back(family);
        }
    };
    for (const auto& m : data.metrics) {
        if (m.case_name != case_name) continue;
        note(m, m.engine);
        if (std::find(engines.begin(), engines.end(), m.engine) == engines.end()) engines.push_back(m.engine);
    }
    if (with_baseline)
        for (const auto& m : data.baseline) {
            if (m.case_name != case_name) continue;
            note(m, "baseline " + m.engine);
            if (std::find(baseline_engines.begin(), baseline_engines.end(), m.engine) == baseline_engines.end())
                baseline_engines.push_back(m.engine);
        }
    auto by_engine = [](const std::string& a, const std::string& b) {
        return engine_rank(a) != engine_rank(b) ? engine_rank(a) < engine_rank(b) : a < b;
    };
    std::sort(engines.begin(), engines.end(), by_engine);
    std::sort(baseline_engines.begin(), baseline_engines.end(), by_engine);
    table.columns = engines;
    for (const auto& e : baseline_engines) table.columns.push_back("baseline " + e);
    auto family_rank = [&](const std::string& metric) {
        const auto [family, k] = split_index(metric);
        return std::make_pair(std::find(families.begin(), families.end(), family) - families.begin(), k);
    };
    std::stable_sort(table.metrics.begin(), table.metrics.end(),
                     [&](const std::string& a, const std::string& b) { return family_rank(a) < family_rank(b); });
    return table;
}

std::vector<double> apex_values(const RunData& data, const std::string& case_name, const std::string& engine) {
    std::map<long, double> by_k;
    for (const auto& m : data.metrics) {
        if (m.case_name != case_name || m.engine != engine) continue;
        const auto parsed = parse_metric(m.metric);
        if (parsed && parsed->is(MetricFamilyId::apex)) by_k[parsed->index] = m.value;
    }
    std::vector<double> values;
    for (long k = 1; by_k.count(k); ++k) values.push_back(by_k[k]);
    return values;
}

std::vector<const CheckRow*> checks_of(const RunData& data, const std::string& case_name) {
    std::vector<const CheckRow*> found;
    if (data.checks)
        for (const auto& c : *data.checks)
            if (c.case_name == case_name) found.push_back(&c);
    return found;
}

TruthTable truth_table(const RunData& data, const std::string& case_name) {
    TruthTable t;
    t.horizon = horizon_of(data, case_name);
    // The dynamic engines beside the truth: not the truth itself, not a static solve.
    auto beside_truth = [](const std::string& engine) {
        const EngineTraits* e = find_engine(engine);
        return source_id(engine) != SourceId::converged && (!e || e->dynamic);
    };
    for (const auto& m : data.metrics)
        if (m.case_name == case_name && beside_truth(m.engine) &&
            std::find(t.engines.begin(), t.engines.end(), m.engine) == t.engines.end())
            t.engines.push_back(m.engine);
    std::sort(t.engines.begin(), t.engines.end(), [](const std::string& a, const std::string& b) {
        return engine_rank(a) != engine_rank(b) ? engine_rank(a) < engine_rank(b) : a < b;
    });
    for (const TruthRow* r : truth_of(data, case_name)) {
        if (!r->predictable) continue;
        TruthTable::Row row{r->metric, r->value, r->error_estimate, false, {}};
        const auto parsed = parse_metric(r->metric);
        row.relative = parsed && parsed->family->truth == TruthRule::ladder;
        for (const auto& e : t.engines) {
            std::optional<double> d;
            for (const auto& m : data.metrics)
                if (m.case_name == case_name && m.engine == e && m.metric == r->metric) {
                    d = std::abs(m.value - r->value);
                    if (row.relative && r->value != 0) *d /= std::abs(r->value);
                }
            row.distances.push_back(d);
        }
        t.rows.push_back(std::move(row));
    }
    return t;
}

std::string failure_line(const FailureRow& f) {
    std::string line = f.case_name + " " + f.engine + ", ";
    if (parse_stage(f.stage) == Stage::start)
        line += f.message.find("exceeds the stability estimate") != std::string::npos ? "refused before the first step"
                                                                                      : "could not start";
    else
        line += f.stage + " stage at t = " + display_number(f.time) + " s";
    return line + ": " + f.message;
}

namespace {

// What one check expects, in words.
std::string expectation(const CheckRow& c) {
    if (is_family(c.metric, MetricFamilyId::refused)) return "refused before it starts";
    const bool stated = !c.reference.empty() &&
        (std::isdigit(static_cast<unsigned char>(c.reference[0])) || c.reference[0] == '-' || c.reference[0] == '.');
    const std::string tolerance = display_number(c.tolerance);
    if (c.kind == CheckKind::max)
        return c.metric + " ≤ " +
            (stated && c.reference_value && *c.reference_value == 0 ? tolerance : c.reference + " + " + tolerance);
    if (stated) return c.metric + " = " + c.reference + (c.tolerance > 0 ? " ± " + tolerance : "");
    return c.metric + " within " + tolerance + (c.kind == CheckKind::rel ? " (rel)" : "") + " of " + c.reference;
}

std::optional<double> metric_of(const RunData& data, const std::string& case_name, EngineId engine,
                                const std::string& metric) {
    for (const auto& m : data.metrics)
        if (m.case_name == case_name && engine_id(m.engine) == engine && m.metric == metric) return m.value;
    return std::nullopt;
}

}  // namespace

std::vector<HardCaseRow> hard_case_rows(const RunData& data) {
    std::vector<HardCaseRow> rows;
    for (const auto& c : data.cases) {
        if (!c.spec || !c.spec->has_tag("hard")) continue;
        HardCaseRow row;
        row.case_name = c.name;
        const auto checks = checks_of(data, c.name);
        int passed = 0;
        for (const CheckRow* k : checks) {
            if (engine_id(k->candidate) != EngineId::model) continue;
            row.expected += (row.expected.empty() ? "" : "; ") + expectation(*k);
        }
        for (const CheckRow* k : checks) passed += k->passed();
        if (row.expected.empty()) row.expected = "—";
        std::vector<const FailureRow*> failed;
        for (const auto& f : data.failures)
            if (f.case_name == c.name) failed.push_back(&f);
        const bool refused = metric_of(data, c.name, EngineId::model, "refused").value_or(0) == 1;
        if (refused) {
            row.happened = "refused: the dt is above the stability estimate";
        } else if (!failed.empty()) {
            row.happened = "failed: " + failure_line(*failed.front());
        } else if (metric_of(data, c.name, EngineId::model, "steps")) {
            row.happened = "ran " + display_number(c.spec->run.duration) + " s";
            for (const char* m : {"passed_through", "max_contacts"})
                if (const auto v = metric_of(data, c.name, EngineId::model, m))
                    row.happened += std::string(", ") + m + " " + display_number(*v);
        } else {
            row.happened = "no model run in this output";
        }
        row.happened += " (" + std::to_string(passed) + " of " + std::to_string(checks.size()) + " checks passed)";
        row.as_expected = !checks.empty() && passed == static_cast<int>(checks.size()) && failed.empty();
        row.energy_gain = metric_of(data, c.name, EngineId::model, "max_energy_gain");
        for (const auto& p : data.stability)
            if (p.case_name == c.name && p.integrator == c.spec->run.integrator && c.spec->run.dt > 0) {
                row.margin = p.dt_largest_stable / c.spec->run.dt;
                row.estimate_margin = p.dt_estimate / c.spec->run.dt;
            }
        rows.push_back(std::move(row));
    }
    return rows;
}

std::optional<ComparisonCase> comparison_case(const RunData& data) {
    std::string name;
    for (const auto& p : data.work_precision)
        if (name.empty() || p.case_name == "seed_drop") name = p.case_name;
    for (const auto& c : data.cases)
        if (c.name == name && c.spec && c.spec->run.duration > 0) return ComparisonCase{name, c.spec->run.duration};
    return std::nullopt;
}

}  // namespace tramp::reports
