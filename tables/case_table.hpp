// The case tables of docs/tables.md: scenes.csv (one row per trampoline) and cases.csv (one row per
// case), read strictly, with defaults for empty cells, and `--set KEY=VALUE` overrides applied to
// the raw cells before conversion, so an override is checked exactly like a cell.
#pragma once

#include "core/scene.hpp"

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace tramp {

// Bad input: a one-line message naming the file, line and column, or the parameter.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct CaseSpec {
    std::string name;
    std::string scene_name;
    Scene scene;
    RunSettings run;
    std::vector<std::string> engines;  // model, bullet, bullet_native, mujoco, exact
    std::vector<std::string> tags;
    std::string description;
    bool has_tag(const std::string& tag) const;
};

struct Override {
    std::string key;
    std::string value;
};

// "KEY=VALUE" → Override; throws InputError for a malformed one.
Override parse_override(const std::string& text);

struct CaseLibrary {
    std::filesystem::path folder;
    std::vector<CaseSpec> cases;  // in cases.csv order
    const CaseSpec& find(const std::string& name) const;  // throws InputError
};

std::vector<std::string> known_engines();

// Reads DIR/scenes.csv and DIR/cases.csv. Every override must name a cases.csv column other than
// `case` and `scene`, or a scenes.csv column other than `scene` (applied to every trampoline of
// the case's scene). `selected` limits the cases (empty: all); an unknown name is an error.
// Every case is checked (its scene via validate_scene) before anything runs. Names become paths
// under OUT, so every case and scene name in the tables, selected or not, must be an identifier
// (core/identifier.hpp) and unique ignoring letter case; a case name must not be one of the names
// at the top of OUT (tables/output_paths.hpp); a case lists each engine at most once.
CaseLibrary load_cases(const std::filesystem::path& folder, const std::vector<Override>& overrides = {},
                       const std::vector<std::string>& selected = {});

}  // namespace tramp
