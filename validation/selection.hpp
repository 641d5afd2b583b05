// Which cases a validation takes: those named, else every case with a check, then one shard's
// slice of them, so one validation splits over a CI matrix or a Slurm array (docs/cli.md).
#pragma once

#include "core/input_error.hpp"
#include "tables/case_table.hpp"
#include "validation/checks.hpp"

#include <string>
#include <vector>

namespace tramp {

// Shard K of N: every N-th selected case starting at the K-th, in cases.csv order, so the slices
// stay fixed as results come and go and together hold every case exactly once.
struct Shard {
    int index = 1, count = 1;  // 1 ≤ index ≤ count
};

// "K/N" with 1 ≤ K ≤ N; empty text is the whole (1/1). InputError naming --shard otherwise.
Shard parse_shard(const std::string& text);

// `names` (in the order given; InputError for an unknown one), or, when empty, every case of
// `library` that a check of `checks` names; then shard's slice of those.
std::vector<const CaseSpec*> select_cases(const CaseLibrary& library, const std::vector<CheckSpec>& checks,
                                          const std::vector<std::string>& names, const Shard& shard);

}  // namespace tramp
