// OUT/junit.xml: the checks of a validation in the JUnit XML that CI systems (GitLab, Jenkins,
// GitHub test reporters) read, so each failing check shows in the merge request (docs/cli.md).
// Made from the rows of checks.csv and failures.csv (tables/check_table.hpp,
// tables/failure_table.hpp) as they are in memory, so `validate` and `merge` write the same file
// from the same rows.
#pragma once

#include "tables/check_table.hpp"
#include "tables/failure_table.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

// One <testsuite> per case (cases in the order the checks first name them), one <testcase> per
// check, named "<metric> <reference>→<candidate>" with classname the case:
//   PASS           no child
//   FAIL           <failure> with both values, the difference and the tolerance
//   MISSING        <error> naming the job failure of an engine the check reads,
//                  or <failure> with the reason when no job failed (a metric not defined)
//   UNPREDICTABLE, SKIPPED  <skipped message="<status>: <reason>"/>
// A job failure no MISSING check carries is in its case's <system-err> (a testsuite of its own,
// without testcases, when its case has no check). Every number is written as checks.csv and
// failures.csv write it (csv::format_number); every text is XML-escaped, and characters XML 1.0
// cannot hold (control characters) become U+FFFD.
std::string junit_xml(const std::vector<CheckRow>& checks, const std::vector<FailureRow>& failures);

// junit_xml written to OUT/junit.xml atomically.
void write_junit(const std::filesystem::path& out, const std::vector<CheckRow>& checks,
                 const std::vector<FailureRow>& failures);

}  // namespace tramp
