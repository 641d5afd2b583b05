// Who judges an engine in a check (docs/metrics.md#coverage-of-the-scene-features): a source of
// another lineage (core/engine_names.hpp's kLineages: another code, not a study, not `baseline`)
// or a figure stated in checks.csv. For the model: `exact`, `bullet`, `mujoco`, `independent`, the
// modal engines and a stated figure, not `converged` (integrated by the model's own force code, it
// moves with a defect there), not `baseline` (the model against itself), not `bullet_native` (a
// study of another contact law). For `bullet` and `mujoco`: `model`, `converged`, `exact`,
// `independent`, the modal engines, each other and a stated figure. Written
// once for the suite, which finds what judges each scene feature of each engine, and for the
// report, which counts those checks.
#pragma once

#include <optional>
#include <string_view>

namespace tramp {

// A stated figure as a judge.
inline constexpr std::string_view kStatedJudge = "stated";

// The judge of `engine` in a check between `reference` and `candidate`: the other side when one
// side is `engine` and the other a source of another lineage, kStatedJudge when `engine` is the
// candidate and the reference a stated figure; nothing for any other check.
std::optional<std::string_view> engine_judge(std::string_view engine, std::string_view reference,
                                             std::string_view candidate);

// The same for a check named by its id, "case/metric/reference/candidate" (CheckSpec::id); nothing
// for text that is not such an id.
std::optional<std::string_view> engine_judge_of_id(std::string_view engine, std::string_view id);

}  // namespace tramp
