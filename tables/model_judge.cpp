#include "tables/model_judge.hpp"

#include "core/engine_names.hpp"
#include "tables/check_table.hpp"

#include <algorithm>

namespace tramp {

namespace {

std::optional<std::string_view> engine_judge(std::string_view engine) {
    const auto id = engine_id(engine);
    if (!id) return std::nullopt;
    const auto it = std::find_if(kModelJudges.begin(), kModelJudges.end(),
                                 [id](std::string_view judge) { return engine_id(judge) == id; });
    if (it == kModelJudges.end()) return std::nullopt;
    return *it;
}

}  // namespace

std::optional<std::string_view> model_judge(std::string_view reference, std::string_view candidate) {
    if (engine_id(candidate) == EngineId::model)
        return is_stated_figure(reference) ? std::optional(kStatedJudge) : engine_judge(reference);
    if (engine_id(reference) == EngineId::model) return engine_judge(candidate);
    return std::nullopt;
}

std::optional<std::string_view> model_judge_of_id(std::string_view id) {
    // Neither side holds a '/' (an engine, converged, baseline or a figure), so the last two parts
    // are the sides whatever the metric's text.
    const auto last = id.rfind('/');
    if (last == std::string_view::npos || last == 0) return std::nullopt;
    const auto before = id.rfind('/', last - 1);
    if (before == std::string_view::npos) return std::nullopt;
    return model_judge(id.substr(before + 1, last - before - 1), id.substr(last + 1));
}

}  // namespace tramp
