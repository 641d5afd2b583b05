#include "tables/model_judge.hpp"

#include "core/engine_names.hpp"
#include "tables/check_table.hpp"

namespace tramp {

namespace {

constexpr std::size_t kStatedColumn = kModelJudges.size() - 1;  // kStatedJudge's

// The column of engine `engine` among the judges, or nothing for an engine that does not judge the model.
std::optional<std::size_t> engine_judge(std::string_view engine) {
    const auto id = engine_id(engine);
    for (std::size_t i = 0; id && i < kStatedColumn; ++i)
        if (engine_id(kModelJudges[i]) == id) return i;
    return std::nullopt;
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

std::optional<std::size_t> model_judge_column(std::string_view reference, std::string_view candidate) {
    if (engine_id(candidate) == EngineId::model)
        return is_stated_figure(reference) ? std::optional(kStatedColumn) : engine_judge(reference);
    if (engine_id(reference) == EngineId::model) return engine_judge(candidate);
    return std::nullopt;
}

}  // namespace

std::optional<std::string_view> model_judge(std::string_view reference, std::string_view candidate) {
    const auto column = model_judge_column(reference, candidate);
    return column ? std::optional(kModelJudges[*column]) : std::nullopt;
}

std::optional<std::size_t> model_judge_column_of_id(std::string_view id) {
    const auto sides = sides_of_id(id);
    return sides ? model_judge_column(sides->first, sides->second) : std::nullopt;
}

std::optional<std::string_view> model_judge_of_id(std::string_view id) {
    const auto column = model_judge_column_of_id(id);
    return column ? std::optional(kModelJudges[*column]) : std::nullopt;
}

}  // namespace tramp
