// The values of the physical parameters (tables/case_table.hpp's physical_parameters) in a case.
#pragma once

#include "tables/case_table.hpp"

#include <string>
#include <vector>

namespace tramp {

// The largest |value| of parameter `key` in case `c` (over its trampolines for a scenes.csv
// column; 0 for a ball column of a case without a ball): 0 means no trampoline or ball has it.
double parameter_magnitude(const CaseSpec& c, const std::string& key);

}  // namespace tramp
