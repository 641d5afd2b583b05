// Who judges engine `model` in a check (docs/metrics.md#coverage-of-the-scene-features): code
// independent of the model — `exact`, `bullet`, `mujoco` — or a figure stated in checks.csv. Not
// `converged` (integrated by the model's own force code, it moves with a defect there), not
// `baseline` (the model against itself), not `bullet_native` (a study of another contact law).
// Written once for the suite, which finds what judges each scene feature, and for the report,
// which counts those checks by judge.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace tramp {

// The judges, in the order the report's coverage matrix shows them: the engines, then a stated figure.
inline constexpr std::array<std::string_view, 5> kModelJudges = {"exact", "bullet", "mujoco", "modal", "stated"};
// A stated figure as a judge: the last column.
inline constexpr std::string_view kStatedJudge = kModelJudges.back();

// The judge of a check whose one side is `model` and whose other side is independent of it
// (either side for an engine, the reference for a stated figure); nothing for any other check.
std::optional<std::string_view> model_judge(std::string_view reference, std::string_view candidate);

// The same for a check named by its id, "case/metric/reference/candidate" (CheckSpec::id); nothing
// for text that is not such an id.
std::optional<std::string_view> model_judge_of_id(std::string_view id);
// The same judge as its position in kModelJudges (the report's column).
std::optional<std::size_t> model_judge_column_of_id(std::string_view id);

}  // namespace tramp
