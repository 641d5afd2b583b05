// Where the validation tests keep the converged truth they share (tests/validation/CMakeLists.txt).
#pragma once

#include <filesystem>

namespace tramp {

inline const std::filesystem::path kValidationCases = std::filesystem::path(TRAMP_SOURCE_DIR) / "cases";
inline const std::filesystem::path kValidationTruthCache = std::filesystem::path(TRAMP_BINARY_DIR) / "validation_truth";

}  // namespace tramp
