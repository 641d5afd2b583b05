#include "tables/check_tally.hpp"

namespace tramp {

bool is_regression(const CheckSpec& check) { return is_regression_reference(check.reference); }

bool CheckTotals::all_passed() const {
    return validation.failed + validation.unpredictable + regression.failed + regression.unpredictable == 0;
}

void CheckTally::add(CheckStatus status) {
    switch (status) {
        case CheckStatus::pass:
            ++passed;
            break;
        case CheckStatus::skipped:
            ++skipped;
            break;
        case CheckStatus::unpredictable:
            ++unpredictable;
            break;
        case CheckStatus::fail:
        case CheckStatus::missing:
            ++failed;
            break;
    }
}

CheckTotals tally(const std::vector<CheckResult>& results) {
    CheckTotals t;
    for (const auto& r : results) (is_regression(r.spec) ? t.regression : t.validation).add(r.status);
    return t;
}

std::string format_totals(const CheckTotals& totals) {
    auto part = [](const char* name, const CheckTally& k) {
        std::string s =
            std::string(name) + ": " + std::to_string(k.passed) + " passed, " + std::to_string(k.failed) + " failed";
        if (k.unpredictable) s += ", " + std::to_string(k.unpredictable) + " unpredictable";
        if (k.skipped) s += ", " + std::to_string(k.skipped) + " skipped";
        return s;
    };
    return part("validation", totals.validation) + "; " + part("regression", totals.regression);
}

}  // namespace tramp
