// The scene features whose coverage `tramp validate` reports (OUT/coverage.csv,
// docs/metrics.md#coverage-of-the-scene-features): each a named predicate on a case, written once
// here. A material feature is a value other than the seed net's, which is core's default
// (TrampolineSpec, BallSpec, Scene); the model's code paths come from the model's own rules
// (runs/model_paths.hpp).
#pragma once

#include "core/engine_names.hpp"
#include "tables/case_table.hpp"

#include <functional>
#include <string>
#include <vector>

namespace tramp {

struct SceneFeature {
    std::string name;  // coverage.csv's `feature`
    // Whether case `c`, as `engine` runs it (a scoped `--set` included), has the feature.
    std::function<bool(const CaseSpec& c, const EngineTraits& engine)> has;
    // Why the feature does not apply to `engine` (an integrator it does not run, another engine's
    // own code path); empty when it applies. Null: it applies to every engine.
    std::function<std::string(const EngineTraits& engine)> not_applicable = nullptr;

    std::string reason_not_applicable(const EngineTraits& engine) const {
        return not_applicable ? not_applicable(engine) : std::string();
    }
};

// Every feature, in coverage.csv's order: the nets' material, then the ball, the world, one
// integrator_<name> per integrator of core/integrator_names.hpp, and the model's fast paths.
const std::vector<SceneFeature>& scene_features();

// The engines coverage.csv has rows for, in kEngines' order: the dynamic ones that are not a study
// (core/engine_names.hpp's kLineages): the model and each dynamic judge.
std::vector<const EngineTraits*> covered_engines();

// The names of the features `c` has as `engine` runs it, in that order.
std::vector<std::string> features_of(const CaseSpec& c, const EngineTraits& engine = engine_traits(EngineId::model));

}  // namespace tramp
