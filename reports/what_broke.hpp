// What broke, as the report opens with it (docs/cli.md, `tramp report`; docs/metrics.md#diagnosis):
// per suspect of OUT/diagnosis.csv its paragraph, its three most telling checks, and its ball
// height against the consensus's with the first time the two part by more than the tube.
#pragma once

#include "reports/run_data.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tramp::reports {

// How far two ball heights may be apart and still tell the same story: the widest tolerance, in
// metres, of the case's apex_k checks (what the checks accept between agreeing engines), at least
// kTubeFloor.
inline constexpr double kTubeFloor = 1e-3;  // m
double tube_of(const std::vector<const CheckRow*>& checks);

// The first time of `suspect` at or before `until` where its height is more than `tube` from
// `consensus` (linear between the consensus's samples, inside its time span); none when it never is.
std::optional<double> first_parting(const BallSeries& suspect, const BallSeries& consensus, double tube,
                                    std::optional<double> until);

// The suspect's trajectory against the consensus's in one case.
struct Parting {
    std::string case_name, suspect_engine, consensus_engine;
    const BallSeries* suspect = nullptr;
    const BallSeries* consensus = nullptr;
    double tube = kTubeFloor;
    std::optional<double> horizon;  // truth.csv's predictable horizon (s)
    std::optional<double> parted;  // first_parting up to the horizon
};

struct SuspectView {
    std::vector<std::string> suspect;  // empty: the cases without a consensus
    std::string paragraph;  // tables/diagnosis_table.hpp's, as validate prints it
    std::vector<const CheckRow*> telling;  // up to three: failed, validation first, sizes before counts, worst first
    std::optional<Parting> parting;  // in the case of the most telling check, when both have a ball.csv
};

std::vector<SuspectView> what_broke(const RunData& data);

}  // namespace tramp::reports
