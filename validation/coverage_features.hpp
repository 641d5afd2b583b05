// The scene features whose coverage `tramp validate` reports (OUT/coverage.csv,
// docs/metrics.md#coverage-of-the-scene-features): each a named predicate on a case, written once
// here. A material feature is a value other than the seed net's, which is core's default
// (TrampolineSpec, BallSpec, Scene); the model's code paths come from the model's own rules
// (runs/model_paths.hpp).
#pragma once

#include "tables/case_table.hpp"

#include <functional>
#include <string>
#include <vector>

namespace tramp {

struct SceneFeature {
    std::string name;  // coverage.csv's `feature`
    std::function<bool(const CaseSpec&)> has;
};

// Every feature, in coverage.csv's order: the nets' material, then the ball, the world, one
// integrator_<name> per integrator of core/integrator_names.hpp, and the model's fast paths.
const std::vector<SceneFeature>& scene_features();

// The names of the features `c` has, in that order.
std::vector<std::string> features_of(const CaseSpec& c);

}  // namespace tramp
