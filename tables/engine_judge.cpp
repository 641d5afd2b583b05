#include "tables/engine_judge.hpp"

#include "core/engine_names.hpp"
#include "tables/check_table.hpp"

namespace tramp {

namespace {

// Whether `other`'s numbers come from code that does not move with a defect in `engine`'s: another
// code, not a study (another contact law), not the blessed baseline (the model's past self, which
// vouches for no engine's present).
bool of_another_lineage(std::string_view engine, std::string_view other) {
    const Lineage* mine = lineage_of(engine);
    const Lineage* theirs = lineage_of(other);
    return mine && theirs && !theirs->study && source_id(other) != SourceId::baseline && theirs->code != mine->code;
}

bool same_engine(std::string_view a, std::string_view b) {
    const auto id = engine_id(a);
    return id && id == engine_id(b);
}

// "case/metric/reference/candidate" split into its last two parts, the sides: neither holds a '/'
// (an engine, converged, baseline or a figure), so they are the sides whatever the metric's text.
std::optional<std::pair<std::string_view, std::string_view>> sides_of_id(std::string_view id) {
    const auto last = id.rfind('/');
    if (last == std::string_view::npos || last == 0) return std::nullopt;
    const auto before = id.rfind('/', last - 1);
    if (before == std::string_view::npos) return std::nullopt;
    return std::pair(id.substr(before + 1, last - before - 1), id.substr(last + 1));
}

}  // namespace

std::optional<std::string_view> engine_judge(std::string_view engine, std::string_view reference,
                                             std::string_view candidate) {
    if (same_engine(engine, candidate)) {
        if (is_stated_figure(reference)) return kStatedJudge;
        if (of_another_lineage(engine, reference)) return reference;
    }
    if (same_engine(engine, reference) && of_another_lineage(engine, candidate)) return candidate;
    return std::nullopt;
}

std::optional<std::string_view> engine_judge_of_id(std::string_view engine, std::string_view id) {
    const auto sides = sides_of_id(id);
    return sides ? engine_judge(engine, sides->first, sides->second) : std::nullopt;
}

}  // namespace tramp
