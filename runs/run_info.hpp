// What a report needs to say where its numbers came from, written beside the results:
// OUT/run_info.csv (key,value: command, date, git commit, Bullet and MuJoCo versions, a hash of
// the case tables and the --set overrides) and a copy of the case tables used, OUT/cases/*.csv,
// so `tramp report` renders from OUT alone and `tramp merge` can tell whether folders belong
// together.
#pragma once

#include "tables/case_table.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace tramp {

struct RunInfo {
    std::string command;  // the tramp command line
    std::string date_utc;  // ISO 8601
    std::string git_commit;  // of the source tree, "unknown" when git cannot tell
    std::string bullet_version;  // "none" when built without Bullet
    std::string mujoco_version;  // "none" when built without MuJoCo
    std::string overrides;  // the --set values in effect (overrides_text), empty for none
};

RunInfo current_run_info(const std::string& command, const std::vector<Override>& overrides = {});

// `tramp --version`: one line per component, "tramp <version> (<git_commit>)", then the Bullet
// and MuJoCo versions as run_info.csv records them ("Bullet none" when built without it).
std::string version_text();

// The overrides as they act, joined by ';': for plain sets alone the last value of each key, keys
// sorted, "key=value" (so `--set a=1 --set b=2` and `--set b=2 --set a=1` record the same text);
// with a scale or an engine's --set, whose effect depends on the order, each as typed, in order.
std::string overrides_text(const std::vector<Override>& overrides);

// The case tables in `cases_dir` (scenes, cases, checks, baseline; those present) as one hash,
// hash_text of each name and content: two runs with the same value read the same tables.
std::string case_tables_hash(const std::filesystem::path& cases_dir);

// Writes OUT/run_info.csv (with `case_tables` = case_tables_hash(cases_dir)) and the copies in
// OUT/cases/.
void write_run_info(const std::filesystem::path& out, const RunInfo& info, const std::filesystem::path& cases_dir);

// The case tables a run copies into OUT/cases/, in this order.
inline constexpr const char* kCaseTableFiles[] = {"scenes.csv", "cases.csv", "checks.csv", "baseline.csv"};

}  // namespace tramp
