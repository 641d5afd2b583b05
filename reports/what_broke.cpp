#include "reports/what_broke.hpp"

#include "core/metric_families.hpp"
#include "reports/summary.hpp"

#include <algorithm>
#include <cmath>

namespace tramp::reports {

namespace {

bool names(const std::vector<std::string>& list, const std::string& name) {
    return std::find(list.begin(), list.end(), name) != list.end();
}

// Failed checks of the group's cases that read a suspect: validation before regression, then
// those that measure the size of the discrepancy before the exact counts (a touch or a passage
// with tolerance 0 fails by an infinite ratio for any miss, so its ratio ranks nothing), then by
// how far past its tolerance.
std::vector<const CheckRow*> telling_checks(const RunData& data, const std::vector<const DiagnosisRow*>& group) {
    std::vector<const CheckRow*> failed;
    if (!data.checks) return failed;
    for (const auto& c : *data.checks) {
        const auto row = std::find_if(group.begin(), group.end(),
                                      [&](const DiagnosisRow* r) { return r->case_name == c.case_name; });
        if (row == group.end() || c.status != CheckStatus::fail) continue;
        const auto& suspect = (*row)->suspect;
        if (suspect.empty() || names(suspect, c.reference) || names(suspect, c.candidate)) failed.push_back(&c);
    }
    std::stable_sort(failed.begin(), failed.end(), [](const CheckRow* a, const CheckRow* b) {
        if (a->regression() != b->regression()) return !a->regression();
        const bool a_counts = a->tolerance == 0, b_counts = b->tolerance == 0;
        if (a_counts != b_counts) return !a_counts;
        return a->ratio().value_or(0) > b->ratio().value_or(0);
    });
    if (failed.size() > 3) failed.resize(3);
    return failed;
}

const EngineRun* run_of(const CaseData& c, const std::vector<std::string>& engines, bool wanted) {
    for (const auto& r : c.runs)
        if (names(engines, r.engine) == wanted && !r.ball.empty()) return &r;
    return nullptr;
}

std::optional<Parting> parting_in(const RunData& data, const DiagnosisRow& row) {
    const auto c =
        std::find_if(data.cases.begin(), data.cases.end(), [&](const CaseData& d) { return d.name == row.case_name; });
    if (c == data.cases.end() || row.suspect.empty()) return std::nullopt;
    const EngineRun* suspect = run_of(*c, row.suspect, true);
    const EngineRun* consensus = run_of(*c, row.agrees, true);
    if (!suspect || !consensus) return std::nullopt;
    Parting p{row.case_name, suspect->engine, consensus->engine, &suspect->ball, &consensus->ball, kTubeFloor, {}, {}};
    p.tube = tube_of(checks_of(data, row.case_name));
    p.horizon = horizon_of(data, row.case_name);
    p.parted = first_parting(suspect->ball, consensus->ball, p.tube, p.horizon);
    return p;
}

}  // namespace

double tube_of(const std::vector<const CheckRow*>& checks) {
    double tube = kTubeFloor;
    for (const auto* c : checks) {
        if (!is_family(c->metric, MetricFamilyId::apex)) continue;
        if (c->kind == CheckKind::abs) tube = std::max(tube, c->tolerance);
        if (c->kind == CheckKind::rel && c->reference_value)
            tube = std::max(tube, c->tolerance * std::abs(*c->reference_value));
    }
    return tube;
}

std::optional<double> first_parting(const BallSeries& suspect, const BallSeries& consensus, double tube,
                                    std::optional<double> until) {
    std::size_t j = 0;
    for (std::size_t i = 0; i < suspect.t.size(); ++i) {
        const double t = suspect.t[i];
        if (until && t > *until) break;
        while (j + 1 < consensus.t.size() && consensus.t[j + 1] < t) ++j;
        if (j + 1 >= consensus.t.size() || t < consensus.t[j]) continue;  // outside the consensus's span
        const double span = consensus.t[j + 1] - consensus.t[j];
        const double w = span > 0 ? (t - consensus.t[j]) / span : 0;
        const double z = consensus.z[j] + w * (consensus.z[j + 1] - consensus.z[j]);
        if (!(std::abs(suspect.z[i] - z) <= tube)) return t;
    }
    return std::nullopt;
}

std::vector<SuspectView> what_broke(const RunData& data) {
    std::vector<SuspectView> views;
    for (const auto& group : rows_by_suspect(data.diagnosis)) {
        SuspectView v{group.front()->suspect, diagnosis_paragraph(group), telling_checks(data, group), {}};
        const auto chart_case = v.telling.empty() ? group.front()->case_name : v.telling.front()->case_name;
        for (const auto* row : group)
            if (row->case_name == chart_case) v.parting = parting_in(data, *row);
        views.push_back(std::move(v));
    }
    return views;
}

}  // namespace tramp::reports
