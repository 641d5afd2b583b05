// Where the validation tests find what the validation_run fixture computed once
// (tests/validation/CMakeLists.txt): OUT = the build tree's validation_run folder.
#pragma once

#include <filesystem>

namespace tramp {

inline const std::filesystem::path kValidationCases = std::filesystem::path(TRAMP_SOURCE_DIR) / "cases";
inline const std::filesystem::path kValidationRun = std::filesystem::path(TRAMP_BINARY_DIR) / "validation_run";

}  // namespace tramp
