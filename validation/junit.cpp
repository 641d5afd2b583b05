#include "validation/junit.hpp"

#include "core/engine_names.hpp"
#include "tables/case_table.hpp"
#include "tables/check_status.hpp"
#include "tables/output_paths.hpp"
#include "tables/xml_text.hpp"

#include <map>
#include <sstream>
#include <vector>

namespace tramp {

namespace fs = std::filesystem;

namespace {

// A table's cell by column name; "" when the table lacks the column (an older file).
struct Rows {
    const csv::Table& table;
    std::string at(const csv::Row& row, std::string_view column) const {
        const int i = table.column(column);
        return i < 0 ? std::string() : row.cells[static_cast<std::size_t>(i)].text;
    }
};

struct JobFailure {
    std::string engine, line;  // line: "<case> <engine> <stage> at t = <t> s: <message>"
    bool carried = false;  // shown as the <error> of a MISSING check
};

// Engines a check reads: what is neither baseline, converged nor a stated figure (a number).
bool reads_engine(const std::string& side, const std::string& engine) {
    return side == engine && !is_reference_word(side);
}

std::string value_or_dash(const std::string& v) { return v.empty() ? "-" : v; }

struct Case {
    std::string name;
    std::vector<std::string> testcases;  // rendered <testcase> elements
    int failures = 0, errors = 0, skipped = 0;
    std::vector<JobFailure> jobs;
};

// One check as a <testcase>, counted into its case's failures, errors or skipped; a MISSING
// check carries the job failures of the engines it reads.
std::string testcase_xml(const csv::Table& checks, const csv::Row& row, Case& k) {
    const Rows c{checks};
    const std::string reference = c.at(row, "reference"), candidate = c.at(row, "candidate");
    const std::string status_text = c.at(row, "status"), reason = c.at(row, "reason");
    const auto parsed = parse_check_status(status_text);
    if (!parsed) {
        const int column = checks.column("status");
        throw csv::Error(
            checks.file, row.line, column < 0 ? 1 : row.cells[static_cast<std::size_t>(column)].column,
            "status " + csv::quoted_for_message(status_text) + " is not PASS, FAIL, MISSING, UNPREDICTABLE or SKIPPED");
    }
    const CheckStatus status = *parsed;
    std::ostringstream t;
    t << "    <testcase name=\"" << xml_escaped(c.at(row, "metric") + " " + reference + "\u2192" + candidate)
      << "\" classname=\"" << xml_escaped(k.name) << "\" time=\"0\"";
    const std::string values = "reference " + value_or_dash(c.at(row, "reference_value")) + ", candidate " +
        value_or_dash(c.at(row, "candidate_value")) + ", difference " +
        (status == CheckStatus::missing ? std::string("missing") : value_or_dash(c.at(row, "difference"))) +
        ", tolerance " + c.at(row, "tolerance") + " (" + c.at(row, "kind") + ")";
    if (status == CheckStatus::pass) {
        t << "/>\n";
    } else if (status == CheckStatus::fail) {
        ++k.failures;
        t << ">\n      <failure type=\"FAIL\" message=\"" << xml_escaped(values) << "\">" << xml_escaped(values);
        if (!reason.empty()) t << "&#10;" << xml_escaped(reason);
        t << "</failure>\n    </testcase>\n";
    } else if (status == CheckStatus::missing) {
        std::vector<std::string> jobs;
        for (auto& j : k.jobs)
            if (reads_engine(reference, j.engine) || reads_engine(candidate, j.engine)) {
                jobs.push_back(j.line);
                j.carried = true;
            }
        const std::string message = "missing: " + (reason.empty() ? std::string("no value") : reason);
        if (jobs.empty()) {
            ++k.failures;
            t << ">\n      <failure type=\"MISSING\" message=\"" << xml_escaped(message) << "\">" << xml_escaped(values)
              << "</failure>\n    </testcase>\n";
        } else {
            ++k.errors;
            t << ">\n      <error type=\"job failure\" message=\"" << xml_escaped(message) << "\">";
            for (const auto& j : jobs) t << "job failed: " << xml_escaped(j) << "&#10;";
            t << xml_escaped(values) << "</error>\n    </testcase>\n";
        }
    } else {  // UNPREDICTABLE, SKIPPED: judged by no one, which a CI reporter shows as skipped
        ++k.skipped;
        t << ">\n      <skipped message=\"" << xml_escaped(status_text + ": " + reason) << "\"/>\n    </testcase>\n";
    }
    return t.str();
}

// The document: the totals, then one <testsuite> per case with the job failures no check carried.
std::string document_xml(const std::vector<Case>& cases) {
    int tests = 0, failed = 0, errors = 0;
    for (const auto& k : cases) {
        tests += static_cast<int>(k.testcases.size());
        failed += k.failures;
        errors += k.errors;
    }
    std::ostringstream x;
    x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"tramp validate\" tests=\"" << tests << "\" failures=\"" << failed << "\" errors=\""
      << errors << "\" time=\"0\">\n";  // the common schema (Jenkins junit-10.xsd) has no skipped here
    for (const auto& k : cases) {
        x << "  <testsuite name=\"" << xml_escaped(k.name) << "\" tests=\"" << k.testcases.size() << "\" failures=\""
          << k.failures << "\" errors=\"" << k.errors << "\" skipped=\"" << k.skipped << "\" time=\"0\">\n";
        for (const auto& t : k.testcases) x << t;
        std::string uncarried;
        for (const auto& j : k.jobs)
            if (!j.carried) uncarried += "FAILED  " + j.line + "\n";
        if (!uncarried.empty()) x << "    <system-err>" << xml_escaped(uncarried) << "</system-err>\n";
        x << "  </testsuite>\n";
    }
    x << "</testsuites>\n";
    return x.str();
}

}  // namespace

std::string junit_xml(const csv::Table& checks, const std::optional<csv::Table>& failures) {
    std::vector<Case> cases;
    std::map<std::string, std::size_t> index;
    auto case_of = [&](const std::string& name) -> Case& {
        const auto [it, fresh] = index.emplace(name, cases.size());
        if (fresh) cases.push_back({name, {}, 0, 0, 0, {}});
        return cases[it->second];
    };
    const Rows c{checks};
    for (const auto& row : checks.rows) case_of(c.at(row, "case"));
    if (failures) {
        const Rows f{*failures};
        for (const auto& row : failures->rows) {
            std::string line = f.at(row, "case") + " " + f.at(row, "engine") + " " + f.at(row, "stage");
            if (const std::string t = f.at(row, "time"); !t.empty() && t != "0") line += " at t = " + t + " s";
            line += ": " + f.at(row, "message");
            case_of(f.at(row, "case")).jobs.push_back({f.at(row, "engine"), line, false});
        }
    }
    for (const auto& row : checks.rows) {
        Case& k = case_of(c.at(row, "case"));
        k.testcases.push_back(testcase_xml(checks, row, k));
    }
    return document_xml(cases);
}

void write_junit(const fs::path& out) {
    try {
        const csv::Table checks = csv::read_file(output_path(out, {"checks.csv"}));
        std::optional<csv::Table> failures;
        if (const auto path = output_path(out, {"failures.csv"}); fs::exists(path)) failures = csv::read_file(path);
        csv::write_text_atomic(output_path(out, {"junit.xml"}), junit_xml(checks, failures));
    } catch (const csv::Error& e) {
        throw InputError(e.what());
    }
}

}  // namespace tramp
