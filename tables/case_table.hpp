// The case tables of docs/tables.md: scenes.csv (one row per trampoline) and cases.csv (one row per
// case), read strictly, with defaults for empty cells, and `--set` overrides applied to the raw
// cells before conversion, so an override is checked exactly like a cell. An override scoped to one
// engine (`--set model:stiffness*=1.01`) plants a defect in that engine alone: the case keeps its
// scene as written for every other engine and for the converged truth.
#pragma once

#include "core/input_error.hpp"
#include "core/scene.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace tramp {

// A case as one engine runs it, where `--set ENGINE:…` changed it for that engine.
struct EngineVariant {
    std::string engine;
    Scene scene;
    RunSettings run;
};

struct CaseSpec {
    std::string name;
    std::string scene_name;
    Scene scene;
    RunSettings run;
    std::vector<std::string> engines;  // model, bullet, bullet_native, mujoco, exact
    std::vector<std::string> tags;
    std::string description;
    std::vector<EngineVariant> variants;  // engines whose scene a scoped --set changed
    bool has_tag(const std::string& tag) const;
    // The case as `engine` runs it: its variant's scene and run settings, else the case as written.
    CaseSpec as_run_by(const std::string& engine) const;
};

// One `--set`: `KEY=VALUE` sets a column, `KEY*=FACTOR` multiplies each case's own value (its cell,
// or the default) by FACTOR; `ENGINE:` in front limits either to that engine of the case's
// `engines`. Unscoped overrides act first, then scoped ones, each group in the order typed.
// `relative_change` is `tramp detect`'s probe, not typed: v·(1 + ε) where v ≠ 0, else v + ε.
enum class OverrideOp { set, scale, relative_change };

struct Override {
    std::string key;
    std::string value;  // the value; the factor for scale; ε for relative_change
    std::string engine = {};  // empty: every engine and the converged truth
    OverrideOp op = OverrideOp::set;
    std::string text() const;  // as typed: "model:stiffness*=1.01" ("model:stiffness~=1e-06" for a probe)
};

// "[ENGINE:]KEY=VALUE" or "[ENGINE:]KEY*=FACTOR" → Override; throws InputError for a malformed one,
// a factor that is not a finite number, or an ENGINE that is not one of the engines.
Override parse_override(const std::string& text);

struct CaseLibrary {
    std::filesystem::path folder;
    std::vector<CaseSpec> cases;  // in cases.csv order
    const CaseSpec& find(const std::string& name) const;  // throws InputError
};

std::vector<std::string> known_engines();

// The columns that are physical quantities of the scene (SI units), scenes.csv's then cases.csv's,
// in table order: spacing … z, ball_mass … gravity. Not n, dt, duration, release_time or the words.
std::vector<std::string> physical_parameters();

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
