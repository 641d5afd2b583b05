#include "reports/check_groups.hpp"

#include "reports/number_format.hpp"
#include "reports/summary.hpp"

#include <algorithm>

namespace tramp::reports {

namespace {

// Larger is worse; a check without a ratio (missing, unpredictable, skipped) ranks below any
// judged one here, since it is listed by itself when it did not pass anyway.
double badness(const CheckRow& c) {
    const auto r = c.ratio();
    return r && !c.unpredictable() && !c.skipped() ? *r : -1;
}

const CheckRow* worst_of(const std::vector<const CheckRow*>& checks) {
    const CheckRow* worst = nullptr;
    for (const CheckRow* c : checks)
        if (!worst || badness(*c) > badness(*worst)) worst = c;
    return worst;
}

void add_validation(const std::vector<const CheckRow*>& checks, std::vector<CheckLine>& lines) {
    if (checks.empty()) return;
    const CheckRow* worst = worst_of(checks);
    lines.push_back({worst, false, static_cast<int>(checks.size())});
    for (const CheckRow* c : checks)
        if (c != worst && !c->passed()) lines.push_back({c, false, 1});
}

void add_regression(const std::vector<const CheckRow*>& checks, std::vector<CheckLine>& lines) {
    std::vector<const CheckRow*> passed;
    for (const CheckRow* c : checks)
        if (c->passed()) passed.push_back(c);
    // A single passing check is shown as itself: a line saying "1 passed" would hide its name.
    if (!passed.empty()) lines.push_back({worst_of(passed), true, static_cast<int>(passed.size())});
    for (const CheckRow* c : checks)
        if (!c->passed()) lines.push_back({c, true, 1});
}

}  // namespace

std::string CheckLine::label() const {
    if (!collapsed()) return check->id();
    const std::string what = std::to_string(count) + (regression ? " baseline checks" : " validation checks");
    const std::string shown = check->metric + "/" + check->reference + "/" + check->candidate;
    return check->case_name + ": " + (regression ? what + " passed, worst " : "worst of " + what + ": ") + shown;
}

std::vector<CheckLine> grouped_checks(const std::vector<CheckRow>& checks) {
    std::vector<std::string> cases;
    for (const auto& c : checks)
        if (std::find(cases.begin(), cases.end(), c.case_name) == cases.end()) cases.push_back(c.case_name);
    std::vector<CheckLine> validation, regression;
    for (const auto& name : cases) {
        std::vector<const CheckRow*> v, r;
        for (const auto& c : checks)
            if (c.case_name == name) (c.regression() ? r : v).push_back(&c);
        add_validation(v, validation);
        add_regression(r, regression);
    }
    validation.insert(validation.end(), regression.begin(), regression.end());
    return validation;
}

std::vector<std::string> check_line_header() {
    return {"kind",
            "status",
            "check",
            "reference value",
            "candidate value",
            "difference",
            "tolerance",
            "difference / tolerance",
            "reason"};
}

std::vector<std::string> check_line_cells(const CheckLine& line) {
    const CheckRow& c = *line.check;
    std::vector<std::string> cells = {line.regression ? "regression" : "validation", c.status_text(), line.label()};
    for (auto& value : check_value_cells(c)) cells.push_back(std::move(value));
    return cells;
}

}  // namespace tramp::reports
