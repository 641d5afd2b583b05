// Who disagrees with whom in one case (docs/metrics.md#diagnosis): the engines, the converged truth
// and the baseline that its judged checks compare, which of them agree, and the consensus against
// which the odd ones out are the suspects.
#pragma once

#include "tables/check_table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tramp {

// A check's tolerance in the metric's own unit: abs as written, rel times |reference|; none for a
// bound (max), which says nothing of how far apart two values may be.
std::optional<double> absolute_tolerance(const CheckResult& check);

// `source`'s value in a check that compares it (its reference or candidate engine).
std::optional<double> value_of(const CheckResult& check, const std::string& source);

// Whether a check compares two sources' values: PASS or FAIL, both values there, no stated figure.
bool compares_sources(const CheckResult& check);

struct Consensus {
    std::vector<std::string> suspect;  // empty: no consensus
    std::vector<std::string> agrees;  // the consensus
    std::vector<std::string> disagrees;  // the consensus members a suspect disagrees with
};

// The consensus of one case's checks (every one of `checks` names the case). `planted`: the
// engines a scoped --set changed in the case, which lose a tie between two equally weighty
// consensuses.
Consensus find_consensus(const std::vector<const CheckResult*>& checks, const std::vector<std::string>& planted);

}  // namespace tramp
