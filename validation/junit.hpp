// OUT/junit.xml: the checks of a validation in the JUnit XML that CI systems (GitLab, Jenkins,
// GitHub test reporters) read, so each failing check shows in the merge request (docs/cli.md).
// Drawn from checks.csv and failures.csv alone, so `validate` and `merge` write the same file
// from the same rows.
#pragma once

#include "tables/csv.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace tramp {

// One <testsuite> per case (cases in the order checks.csv first names them), one <testcase> per
// check, named "<metric> <reference>→<candidate>" with classname the case:
//   PASS           no child
//   FAIL           <failure> with both values, the difference and the tolerance
//   MISSING        <error> naming the job failure (failures.csv) of an engine the check reads,
//                  or <failure> with the reason when no job failed (a metric not defined)
//   UNPREDICTABLE, SKIPPED  <skipped message="<status>: <reason>"/>
// A job failure no MISSING check carries is in its case's <system-err> (a testsuite of its own,
// without testcases, when its case has no check). Every text is XML-escaped; characters XML 1.0
// cannot hold (control characters) become U+FFFD.
// A status none of these is a csv::Error at its cell.
std::string junit_xml(const csv::Table& checks, const std::optional<csv::Table>& failures);

// Reads OUT/checks.csv and OUT/failures.csv (when present) and writes OUT/junit.xml atomically.
void write_junit(const std::filesystem::path& out);

}  // namespace tramp
