#include "suite/checks.hpp"

#include "suite/csv.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

namespace tramp {

namespace {

std::string at(const std::string& file, const csv::Cell& cell) {
    return file + ":" + std::to_string(cell.line) + ":" + std::to_string(cell.column);
}

// Exactly these columns, in any order.
void require_columns(const csv::Table& table, const std::vector<std::string>& columns) {
    for (const auto& cell : table.header)
        if (std::find(columns.begin(), columns.end(), cell.text) == columns.end())
            throw InputError(at(table.file, cell) + ": unknown column " + csv::quoted_for_message(cell.text) + "");
    for (const auto& name : columns)
        if (table.column(name) < 0)
            throw InputError(table.file + ":" + std::to_string(table.header.front().line) +
                             ":1: missing required column " + csv::quoted_for_message(name) + "");
}

const csv::Cell& cell(const csv::Table& table, const csv::Row& row, const std::string& column) {
    const csv::Cell& c = row.cells[table.column(column)];
    if (c.text.empty())
        throw InputError(at(table.file, c) + ": column " + csv::quoted_for_message(column) + " is required");
    return c;
}

void require_one_of(const csv::Table& table, const csv::Cell& c, const std::string& column,
                    const std::vector<std::string>& allowed) {
    if (std::find(allowed.begin(), allowed.end(), c.text) != allowed.end()) return;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError(at(table.file, c) + ": column " + csv::quoted_for_message(column) + ": " +
                     csv::quoted_for_message(c.text) + " is not one of " + list);
}

}  // namespace

std::string CheckSpec::id() const { return case_name + "/" + metric + "/" + reference + "/" + candidate; }

std::vector<CheckSpec> load_checks(const std::filesystem::path& path, const CaseLibrary& library) {
    const csv::Table table = csv::read_file(path);
    require_columns(table, {"case", "metric", "reference", "candidate", "tolerance", "kind"});
    std::vector<CheckSpec> checks;
    std::set<std::string> ids;
    for (const auto& row : table.rows) {
        CheckSpec c;
        c.line = row.line;
        const csv::Cell& name = cell(table, row, "case");
        c.case_name = name.text;
        bool known = false;
        for (const auto& spec : library.cases) known = known || spec.name == c.case_name;
        if (!known)
            throw InputError(at(table.file, name) + ": unknown case " + csv::quoted_for_message(c.case_name) + "");
        c.metric = cell(table, row, "metric").text;
        const csv::Cell& reference = cell(table, row, "reference");
        c.reference = reference.text;
        const bool figure = !reference.text.empty() &&
            (std::isdigit(static_cast<unsigned char>(reference.text[0])) || reference.text[0] == '-' ||
             reference.text[0] == '+' || reference.text[0] == '.');
        if (figure) {
            try {
                c.stated = csv::parse_number(reference, table.file, "reference");
            } catch (const csv::Error&) {
                throw InputError(at(table.file, reference) +
                                 ": column 'reference': " + csv::quoted_for_message(reference.text) +
                                 " is neither an engine, converged, baseline nor a finite number");
            }
        } else {
            require_one_of(table, reference, "reference",
                           {"exact", "converged", "bullet", "bullet_native", "mujoco", "model", "baseline"});
        }
        const csv::Cell& candidate = cell(table, row, "candidate");
        require_one_of(table, candidate, "candidate", {"exact", "bullet", "bullet_native", "mujoco", "model"});
        c.candidate = candidate.text;
        const csv::Cell& tolerance = cell(table, row, "tolerance");
        c.tolerance = csv::parse_number(tolerance, table.file, "tolerance");
        if (c.tolerance < 0) throw InputError(at(table.file, tolerance) + ": column 'tolerance' must be >= 0");
        const csv::Cell& kind = cell(table, row, "kind");
        require_one_of(table, kind, "kind", {"abs", "rel", "max"});
        c.kind = *parse_check_kind(kind.text);
        if (c.kind == CheckKind::rel && c.stated && *c.stated == 0)
            throw InputError(at(table.file, reference) +
                             ": column 'reference': a relative check needs a figure other than 0");
        if (!ids.insert(c.id()).second) throw InputError(at(table.file, name) + ": duplicate check " + c.id());
        checks.push_back(c);
    }
    return checks;
}

Baseline load_baseline(const std::filesystem::path& path) {
    Baseline baseline;
    if (!std::filesystem::exists(path)) return baseline;
    const csv::Table table = csv::read_file(path);
    require_columns(table, {"case", "engine", "metric", "value"});
    for (const auto& row : table.rows) {
        const BaselineKey key{cell(table, row, "case").text, cell(table, row, "engine").text,
                              cell(table, row, "metric").text};
        const csv::Cell& value = cell(table, row, "value");
        if (!baseline.emplace(key, csv::parse_number(value, table.file, "value")).second)
            throw InputError(at(table.file, value) + ": duplicate baseline row");
    }
    return baseline;
}

void write_baseline(const std::filesystem::path& path, const Baseline& baseline) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& [key, value] : baseline)
        rows.push_back({std::get<0>(key), std::get<1>(key), std::get<2>(key), csv::format_number(value)});
    csv::write_file_atomic(path, {"case", "engine", "metric", "value"}, rows);
}

void bless(Baseline& baseline, const std::vector<EngineResult>& results) {
    for (const auto& r : results) {
        // The run defines the case's metrics anew: drop what it no longer produces.
        for (auto it = baseline.begin(); it != baseline.end();)
            it = (std::get<0>(it->first) == r.case_name && std::get<1>(it->first) == r.engine) ? baseline.erase(it)
                                                                                               : std::next(it);
        for (const auto& m : r.metrics)
            if (!is_machine_cost(m.name)) baseline[{r.case_name, r.engine, m.name}] = m.value;
    }
}

std::vector<std::string> engines_of(const CheckSpec& check) {
    std::vector<std::string> engines;
    if (check.reference != "baseline" && check.reference != "converged" && !check.stated)
        engines.push_back(check.reference);
    if (std::find(engines.begin(), engines.end(), check.candidate) == engines.end()) engines.push_back(check.candidate);
    return engines;
}

std::vector<std::string> engines_needed(const std::vector<CheckSpec>& checks, const std::string& name) {
    std::vector<std::string> engines;
    for (const auto& c : checks)
        if (c.case_name == name)
            for (const auto& e : engines_of(c))
                if (std::find(engines.begin(), engines.end(), e) == engines.end()) engines.push_back(e);
    return engines;
}

Stages stages_needed(const std::vector<CheckSpec>& checks, const std::string& name, const std::string& engine) {
    Stages stages{false, false, false};
    for (const auto& c : checks) {
        if (c.case_name != name) continue;
        const auto engines = engines_of(c);
        if (std::find(engines.begin(), engines.end(), engine) == engines.end()) continue;
        const std::string stage = stage_of(c.metric);
        stages.rest = stages.rest || stage == "rest";
        stages.loaded = stages.loaded || stage == "loaded";
        stages.dynamic = stages.dynamic || stage == "dynamic";
    }
    return stages;
}

bool refusal_expected(const std::vector<CheckSpec>& checks, const std::string& name, const std::string& engine) {
    return std::any_of(checks.begin(), checks.end(), [&](const CheckSpec& c) {
        return c.case_name == name && c.metric == "refused" && c.candidate == engine;
    });
}

namespace {

// Why `engine` has no value of `metric` for the case: the failure of the stage that makes it, the
// note that names it, or that the job did not produce it.
std::string why_missing(const CheckSpec& check, const std::string& engine, const std::vector<EngineResult>& results) {
    const std::string stage = stage_of(check.metric);
    for (const auto& r : results) {
        if (r.case_name != check.case_name || r.engine != engine) continue;
        for (const auto& f : r.failures)
            if (f.stage == "start" || f.stage == stage) {
                std::ostringstream why;
                why << engine << " " << (f.stage == "start" ? "did not start" : f.stage + " failed");
                if (f.time > 0) why << " at t = " << f.time << " s";
                why << ": " << f.message;
                return why.str();
            }
        for (const auto& note : r.notes) {
            const std::string names = note.substr(0, note.find(':'));
            if ((", " + names + ",").find(", " + check.metric + ",") != std::string::npos) return engine + ": " + note;
        }
        if (check.metric == "refused") return engine + " accepted the case's dt (no refusal)";
        return engine + " did not produce " + check.metric;
    }
    return "no " + engine + " run of " + check.case_name;
}

const EngineResult* job_of(const std::vector<EngineResult>& results, const std::string& case_name,
                           const std::string& engine) {
    for (const auto& result : results)
        if (result.case_name == case_name && result.engine == engine) return &result;
    return nullptr;
}

// A difference exists only where both values do.
bool has_difference(const CheckResult& r) {
    return r.status != CheckStatus::missing && r.status != CheckStatus::skipped;
}

}  // namespace

CheckResult evaluate_check(const CheckSpec& check, const std::vector<EngineResult>& results, const Baseline& baseline) {
    CheckResult r;
    r.spec = check;
    auto value_of = [&](const std::string& engine) -> std::optional<double> {
        const EngineResult* job = job_of(results, check.case_name, engine);
        return job ? find_metric(job->metrics, check.metric) : std::nullopt;
    };
    if (check.stated) {
        r.reference_value = check.stated;
    } else if (check.reference == "baseline") {
        const auto it = baseline.find({check.case_name, check.candidate, check.metric});
        if (it != baseline.end())
            r.reference_value = it->second;
        else
            r.reason = "no baseline value for " + check.candidate + " (bless one with --update-baseline)";
    } else {
        r.reference_value = value_of(check.reference);
        if (!r.reference_value) r.reason = why_missing(check, check.reference, results);
    }
    r.candidate_value = value_of(check.candidate);
    if (!r.candidate_value) r.reason = why_missing(check, check.candidate, results);
    // An engine that cannot represent the case judges nothing and is judged by nothing.
    for (const std::string& engine : engines_of(check))
        if (const EngineResult* job = job_of(results, check.case_name, engine); job && !job->unsupported.empty()) {
            r.status = CheckStatus::skipped;
            r.reason = engine + " cannot run this case: " + job->unsupported;
            return r;
        }
    if (!r.reference_value || !r.candidate_value) {
        r.status = CheckStatus::missing;
        return r;
    }
    const double signed_difference = *r.candidate_value - *r.reference_value;
    if (check.kind == CheckKind::max) {
        // NaN stays NaN (and fails); below the reference counts as 0.
        r.difference = signed_difference > 0 || std::isnan(signed_difference) ? signed_difference : 0.0;
    } else {
        r.difference = std::abs(signed_difference);
        // Relative to a reference of 0 only an equal candidate has a finite difference: 0, not 0/0.
        if (check.kind == CheckKind::rel && r.difference != 0) r.difference /= std::abs(*r.reference_value);
    }
    // NaN differences fail: the comparison is written so that only a number within tolerance passes.
    r.status = r.difference <= check.tolerance ? CheckStatus::pass : CheckStatus::fail;
    return r;
}

void write_check_results(const std::filesystem::path& path, const std::vector<CheckResult>& results) {
    std::vector<std::vector<std::string>> rows;
    auto number = [](const std::optional<double>& v) { return v ? csv::format_number(*v) : std::string(); };
    for (const auto& r : results)
        rows.push_back({r.spec.case_name, r.spec.metric, r.spec.reference, r.spec.candidate, number(r.reference_value),
                        number(r.candidate_value), has_difference(r) ? csv::format_number(r.difference) : "",
                        csv::format_number(r.spec.tolerance), std::string(kind_name(r.spec.kind)),
                        std::string(status_name(r.status)), r.reason});
    csv::write_file_atomic(path,
                           {"case", "metric", "reference", "candidate", "reference_value", "candidate_value",
                            "difference", "tolerance", "kind", "status", "reason"},
                           rows);
}

std::string format_check_line(const CheckResult& r) {
    std::ostringstream line;
    auto number = [](const std::optional<double>& v) { return v ? csv::format_number(*v) : std::string("-"); };
    // A missing value fails like any other: the line says FAIL and why.
    line << status_name(r.status == CheckStatus::missing ? CheckStatus::fail : r.status) << "  " << r.spec.case_name
         << "  " << r.spec.metric << "  " << r.spec.reference << " -> " << r.spec.candidate << "  reference "
         << number(r.reference_value) << "  candidate " << number(r.candidate_value) << "  difference "
         << (has_difference(r) ? csv::format_number(r.difference) : "missing") << "  tolerance "
         << csv::format_number(r.spec.tolerance) << " (" << kind_name(r.spec.kind) << ")";
    if (!r.reason.empty()) line << (r.status == CheckStatus::missing ? "  because " : "  ") << r.reason;
    return line.str();
}

std::vector<RunJob> validation_jobs(const std::vector<const CaseSpec*>& cases, const std::vector<CheckSpec>& checks,
                                    bool all_stages) {
    std::vector<RunJob> jobs;
    for (const CaseSpec* c : cases)
        for (const auto& engine : engines_needed(checks, c->name))
            jobs.push_back({c, engine, all_stages ? Stages{} : stages_needed(checks, c->name, engine)});
    return jobs;
}

std::vector<FailureRow> unexpected_failures(const std::vector<EngineResult>& results,
                                            const std::vector<CheckSpec>& checks) {
    std::vector<FailureRow> rows;
    for (const auto& r : results) {
        const bool expected = r.refused && refusal_expected(checks, r.case_name, r.engine);
        for (const auto& f : r.failures)
            if (!(expected && f.stage == "start")) rows.push_back({r.case_name, r.engine, f.stage, f.time, f.message});
    }
    return rows;
}

}  // namespace tramp
