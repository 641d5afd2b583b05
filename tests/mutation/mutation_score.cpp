// mutation_score OUT VALIDATE_STATUS: the score of one mutant (tests/mutation/README.md), from the
// exit status of its `tramp validate` and the OUT/checks.csv that validate wrote. Prints one CSV
// record `killed,checks_failed,first_failing_check`:
//   checks_failed        the validation checks (reference not `baseline`) that are FAIL or MISSING;
//   killed               1 when validate exited 1 and checks_failed > 0, else 0;
//   first_failing_check  the id (case/metric/reference/candidate) of the first of them, in table order.
// A regression check (against `baseline`) compares the model with itself, so it never kills; an
// UNPREDICTABLE check is past the truth's horizon, no verdict on the physics, so it does not either.
// checks.csv missing or malformed is exit 2 with its one-line reason.
#include "tables/case_table.hpp"
#include "tables/check_status.hpp"
#include "tables/check_tally.hpp"
#include "tables/csv.hpp"
#include "tables/table_reader.hpp"

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

namespace {

struct Score {
    int checks_failed = 0;
    std::string first_failing_check;
};

Score score_checks(const std::filesystem::path& checks_csv) {
    const tramp::TableReader t(checks_csv, {"case", "metric", "reference", "candidate", "status"});
    Score score;
    for (std::size_t i = 0; i < t.size(); ++i) {
        tramp::CheckSpec check;
        check.case_name = t.text(i, "case");
        check.metric = t.text(i, "metric");
        check.reference = t.text(i, "reference");
        check.candidate = t.text(i, "candidate");
        const tramp::CheckStatus status = t.word(i, "status", tramp::parse_check_status, "check status");
        if (tramp::is_regression(check)) continue;
        if (status != tramp::CheckStatus::fail && status != tramp::CheckStatus::missing) continue;
        if (score.checks_failed++ == 0) score.first_failing_check = check.id();
    }
    return score;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string status_text = argc == 3 ? argv[2] : "";
    if (argc != 3 || status_text.empty() || status_text.find_first_not_of("0123456789") != std::string::npos) {
        std::cerr << "usage: mutation_score OUT VALIDATE_STATUS (the exit status of tramp validate --out OUT)\n";
        return 2;
    }
    try {
        const Score score = score_checks(std::filesystem::path(argv[1]) / "checks.csv");
        const bool killed = std::atoi(status_text.c_str()) == 1 && score.checks_failed > 0;
        std::cout << tramp::csv::format_row(
            {killed ? "1" : "0", std::to_string(score.checks_failed), score.first_failing_check});
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "mutation_score: " << e.what() << "\n";
        return 2;
    }
}
