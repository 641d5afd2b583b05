// What a report needs to say where its numbers came from, written beside the results:
// OUT/run_info.csv (key,value: command, date, git commit, Bullet and MuJoCo versions) and a copy of the case
// tables used, OUT/cases/*.csv, so `tramp report` renders from OUT alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

struct RunInfo {
    std::string command;          // the tramp command line
    std::string date_utc;         // ISO 8601
    std::string git_commit;       // of the source tree, "unknown" when git cannot tell
    std::string bullet_version;   // "none" when built without Bullet
    std::string mujoco_version;   // "none" when built without MuJoCo
};

RunInfo current_run_info(const std::string& command);
void write_run_info(const std::filesystem::path& out, const RunInfo& info, const std::filesystem::path& cases_dir);

}  // namespace tramp
