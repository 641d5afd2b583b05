// When checks fail, what broke (docs/metrics.md#diagnosis): per case with a failed check the
// consensus and its suspects (validation/consensus.hpp), and for a case with a failed validation
// check the physical parameter that best explains the suspect (validation/attribution.hpp), its
// probe runs on the job pool.
#pragma once

#include "runs/runner.hpp"
#include "tables/case_table.hpp"
#include "tables/check_table.hpp"
#include "tables/diagnosis_table.hpp"
#include "truth/truth.hpp"

#include <filesystem>
#include <vector>

namespace tramp {

struct DiagnosisInput {
    std::filesystem::path cases_dir;  // the tables the cases were loaded from
    std::vector<Override> overrides;  // as the validation applied them
    std::vector<const CaseSpec*> cases;  // the slice, in order
    const std::vector<CheckResult>* outcomes = nullptr;  // the judged checks
    const std::vector<EngineResult>* results = nullptr;  // the jobs' results (no truth)
    int jobs = 1;
    // The converged truths: a metric past a case's predictable horizon is left out of its
    // attribution, as it is of its checks (a chaotic path answers a tiny change of any parameter).
    const std::vector<CaseTruth>* truths = nullptr;
};

struct Diagnosis {
    std::vector<DiagnosisRow> rows;  // one per case with a FAIL check, in the cases' order
    int probe_runs = 0;  // the engine runs it took: none when nothing failed
};
Diagnosis diagnose(const DiagnosisInput& input);

}  // namespace tramp
