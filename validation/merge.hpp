// `tramp merge`: joins the output folders of shards (or of any runs of disjoint cases) into one,
// as if one run had made it (docs/cli.md). Works on the files alone, each table read and written
// through its one reader and writer (tables/), so a merged folder holds exactly the rows its parts held.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

// Merges `inputs` into `out`: metrics.csv, checks.csv, failures.csv and truth.csv (rows ordered by
// the cases.csv order of the tables, a case's rows in the order its folder had them), every
// case's trajectory files (OUT/<case>/...), the case tables (OUT/cases/), run_info.csv (the
// shared fields, `command` = `command`, the latest date), coverage.csv (the folders' rows united
// feature by feature, validation/coverage.hpp) and, when there are checks, junit.xml.
//
// Refuses with InputError — one line naming the folders and what differs, before anything is
// written — folders that are not the output of `run` or `validate`, that differ in git_commit,
// bullet_version, mujoco_version, case_tables or overrides (run_info.csv), that hold different
// tables (one has checks.csv or coverage.csv, another none; different headers), a table its
// reader refuses (a check status none of PASS, FAIL, MISSING, UNPREDICTABLE, SKIPPED, say), a case
// present in two of them, and an `out` that is one of the inputs. Every file is written atomically.
void merge_outputs(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out,
                   const std::string& command);

// The run_info fields that must agree for folders to merge.
inline constexpr const char* kMergeKeys[] = {"git_commit", "bullet_version", "mujoco_version", "case_tables",
                                             "overrides"};

}  // namespace tramp
