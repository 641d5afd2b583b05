// A check's verdict and its kind of comparison (docs/metrics.md#checks) as types: parsed once where
// a table is read, printed once where one is written, so no comparison of bare strings can drift.
#pragma once

#include <optional>
#include <string_view>

namespace tramp {

enum class CheckStatus {
    pass,
    fail,
    missing,  // a value that was not produced (the job's failure says why): fails
    unpredictable,  // past the predictable horizon (validation/horizon.hpp): never passes, never blessed
    skipped,  // an engine that cannot represent the case (engine_refusal: scene or integrator): neither judged nor failed
};

// How checks.csv and checks lines spell it: PASS, FAIL, MISSING, UNPREDICTABLE, SKIPPED.
std::string_view status_name(CheckStatus status);
std::optional<CheckStatus> parse_check_status(std::string_view text);

// Whether the status makes a validation fail (exit 1): FAIL, MISSING and UNPREDICTABLE.
constexpr bool fails_validation(CheckStatus status) {
    return status == CheckStatus::fail || status == CheckStatus::missing || status == CheckStatus::unpredictable;
}

// abs: |candidate − reference| ≤ tolerance; rel: that over |reference|; max: candidate ≤
// reference + tolerance (a bound: "max_energy_gain at most 0 + 0.2").
enum class CheckKind { abs, rel, max };

std::string_view kind_name(CheckKind kind);
std::optional<CheckKind> parse_check_kind(std::string_view text);

}  // namespace tramp
