// The checks as a reader takes them in: validation first — against exact, converged or
// another engine, the question whether the model is right — then regression, against baseline,
// which only asks whether anything moved. Each case's section still lists every check in full.
#pragma once

#include "reports/run_data.hpp"

#include <string>
#include <vector>

namespace tramp::reports {

// One line of the grouped checks: a check shown by itself, or one that stands for `count`
// passing checks of its case and kind (the worst of them, by difference / tolerance).
struct CheckLine {
    const CheckRow* check = nullptr;
    bool regression = false;
    int count = 1;  // checks this line stands for; > 1 only for a collapsed line
    bool collapsed() const { return count > 1; }
    // "seed_drop/apex_1/converged/model", or for a collapsed line "seed_drop: 10 baseline checks
    // passed, worst apex_1/baseline/model" and "seed_drop: worst of 42 validation checks: …".
    std::string label() const;
};

// Validation: per case its worst check, then every other one that did not pass. Regression: per
// case one line for its passing checks, and every one that did not pass by itself. Cases in the
// order their checks first appear.
std::vector<CheckLine> grouped_checks(const std::vector<CheckRow>& checks);

// The grouped lines as table cells, the same in report.html and report.md; values from 3 on.
std::vector<std::string> check_line_header();
std::vector<std::string> check_line_cells(const CheckLine& line);

}  // namespace tramp::reports
