// The model's schemes that step at the case's dt: every integrator but the error-controlled one,
// whose dt only samples (its step follows its error estimate). The order and amplification tests
// run these; tests/model/integrators/adaptive_test.cpp holds the error-controlled one to its
// underlying step and its cap.
#pragma once

#include "core/integrator_names.hpp"
#include "model/integrators/integrator.hpp"

#include <string>
#include <vector>

namespace tramp::test {

inline std::vector<std::string> fixed_step_schemes() {
    std::vector<std::string> names;
    for (const std::string& name : integrator_names())
        if (!make_integrator(name)->error_controlled()) names.push_back(name);
    return names;
}

}  // namespace tramp::test
