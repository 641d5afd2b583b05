#include "validation/junit.hpp"

#include "core/engine_names.hpp"
#include "tables/csv.hpp"
#include "tables/output_paths.hpp"
#include "tables/xml_text.hpp"

#include <map>
#include <sstream>
#include <vector>

namespace tramp {

namespace {

struct JobFailure {
    std::string engine, line;  // line: format_failure's, its time as failures.csv holds it
    bool carried = false;  // shown as the <error> of a MISSING check
};

// Engines a check reads: what is neither baseline, converged nor a stated figure (a number).
bool reads_engine(const std::string& side, const std::string& engine) {
    return side == engine && !is_reference_word(side);
}

std::string number_or_dash(const std::optional<double>& v) { return v ? csv::format_number(*v) : "-"; }

struct Case {
    std::string name;
    std::vector<std::string> testcases;  // rendered <testcase> elements
    int failures = 0, errors = 0, skipped = 0;
    std::vector<JobFailure> jobs;
};

// One check as a <testcase>, counted into its case's failures, errors or skipped; a MISSING
// check carries the job failures of the engines it reads.
std::string testcase_xml(const CheckRow& row, Case& k) {
    const std::string& reference = row.reference;
    const std::string& candidate = row.candidate;
    const std::string& reason = row.reason;
    std::ostringstream t;
    t << "    <testcase name=\"" << xml_escaped(row.metric + " " + reference + "\u2192" + candidate)
      << "\" classname=\"" << xml_escaped(k.name) << "\" time=\"0\"";
    const std::string values = "reference " + number_or_dash(row.reference_value) + ", candidate " +
        number_or_dash(row.candidate_value) + ", difference " +
        (row.status == CheckStatus::missing ? std::string("missing") : number_or_dash(row.difference)) +
        ", tolerance " + csv::format_number(row.tolerance) + " (" + row.kind_text() + ")";
    if (row.status == CheckStatus::pass) {
        t << "/>\n";
    } else if (row.status == CheckStatus::fail) {
        ++k.failures;
        t << ">\n      <failure type=\"FAIL\" message=\"" << xml_escaped(values) << "\">" << xml_escaped(values);
        if (!reason.empty()) t << "&#10;" << xml_escaped(reason);
        t << "</failure>\n    </testcase>\n";
    } else if (row.status == CheckStatus::missing) {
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
        t << ">\n      <skipped message=\"" << xml_escaped(row.status_text() + ": " + reason)
          << "\"/>\n    </testcase>\n";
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

std::string junit_xml(const std::vector<CheckRow>& checks, const std::vector<FailureRow>& failures) {
    std::vector<Case> cases;
    std::map<std::string, std::size_t> index;
    auto case_of = [&](const std::string& name) -> Case& {
        const auto [it, fresh] = index.emplace(name, cases.size());
        if (fresh) cases.push_back({name, {}, 0, 0, 0, {}});
        return cases[it->second];
    };
    for (const auto& row : checks) case_of(row.case_name);
    for (const auto& f : failures)
        case_of(f.case_name).jobs.push_back({f.engine, format_failure(f, FailureTime::exact), false});
    for (const auto& row : checks) {
        Case& k = case_of(row.case_name);
        k.testcases.push_back(testcase_xml(row, k));
    }
    return document_xml(cases);
}

void write_junit(const std::filesystem::path& out, const std::vector<CheckRow>& checks,
                 const std::vector<FailureRow>& failures) {
    csv::write_text_atomic(output_path(out, {"junit.xml"}), junit_xml(checks, failures));
}

}  // namespace tramp
