// The coverage of the scene features in the report (reports/coverage_matrix.hpp): coverage.csv read
// through tables/coverage_table, one matrix row per feature counting its checks per engine (n/a
// where it does not apply), the unjudged ones flagged with their reason, in report.html (well-formed, escaped, linked from the
// contents) and report.md; absent without coverage.csv; a damaged one is an InputError.
#include "core/input_error.hpp"
#include "reports/coverage_matrix.hpp"
#include "reports/report.hpp"
#include "sample_out.hpp"
#include "tables/case_table.hpp"
#include "xml_check.hpp"

#include <gtest/gtest.h>

namespace tramp::reports {
namespace {

using test::read_text;
using test::TempFolder;
using test::write_text;

const std::vector<CoverageRow> kCoverage = {
    {"model",
     "gravity",
     {"drop"},
     {"drop/apex_1/bullet/model", "drop/passed_through/1/model", "drop/rest_sag/exact/model"},
     {}},
    {"bullet", "gravity", {"drop"}, {"drop/apex_1/bullet/model"}, {}},
    {"model", "tilt", {"drop", "still"}, {"drop/apex_1/model/bullet", "still/apex_1/bullet/model"}, {}},
    {"bullet", "tilt", {"drop", "still"}, {"drop/apex_1/model/bullet", "still/apex_1/bullet/model"}, {}},
    {"model",
     "release_time",
     {"drop"},
     {},
     {"its checks against mujoco were SKIPPED: <too big> & more", "only checks against converged"}},
    {"bullet", "release_time", {"late"}, {"late/apex_1/converged/bullet"}, {}},
    {"model", "two_threads", {}, {}, {"no case has this feature"}},
    {"bullet", "two_threads", {}, {}, {std::string(kNotApplicable) + "the model's own"}},
};

TEST(CoverageMatrix, CountsTheChecksOfEachEngine) {
    const auto matrix = coverage_matrix(kCoverage);
    EXPECT_EQ(matrix.engines, (std::vector<std::string>{"model", "bullet"}));
    ASSERT_EQ(matrix.rows.size(), 4u);
    EXPECT_EQ(matrix.rows[0].cells[0].checks, 3u);
    EXPECT_EQ(matrix.rows[0].cells[1].checks, 1u);
    EXPECT_EQ(matrix.rows[1].cases, 2u);
    EXPECT_EQ(matrix.rows[2].cases, 2u) << "the cases of every engine";
    EXPECT_TRUE(matrix.rows[0].judged());
    EXPECT_FALSE(matrix.rows[2].judged());
    EXPECT_EQ(matrix.rows[2].reason,
              "model: its checks against mujoco were SKIPPED: <too big> & more; only checks against converged");
    EXPECT_FALSE(matrix.rows[3].cells[1].applies);
    EXPECT_EQ(coverage_matrix_header(matrix),
              (std::vector<std::string>{"feature", "unjudged because", "cases", "model", "bullet"}));
    EXPECT_EQ(coverage_matrix_cells(matrix.rows[0]), (std::vector<std::string>{"gravity", "", "1", "3", "1"}));
    EXPECT_EQ(coverage_matrix_cells(matrix.rows[3]),
              (std::vector<std::string>{"two_threads", "model: no case has this feature", "0", "", "n/a"}));
}

TEST(CoverageReport, TheMatrixInThePageAndTheSummary) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    write_coverage(dir.path() / "coverage.csv", kCoverage);
    write_report(dir.path());
    const std::string html = read_text(dir.path() / "report.html"), md = read_text(dir.path() / "report.md");
    const auto page_error = test::xml_error(html);
    EXPECT_FALSE(page_error) << *page_error;
    EXPECT_NE(html.find("<a href=\"#coverage\">"), std::string::npos);
    EXPECT_NE(html.find("<section id=\"coverage\">"), std::string::npos);
    EXPECT_NE(html.find("2 of 4 features unjudged for an engine they apply to"), std::string::npos);
    EXPECT_NE(html.find("<tr class=\"pass\"><td>gravity</td><td></td><td class=\"num\">1</td><td class=\"num\">3</td>"
                        "<td class=\"num\">1</td></tr>"),
              std::string::npos);
    EXPECT_NE(html.find("<tr class=\"fail\"><td>release_time</td><td>model: its checks against mujoco were SKIPPED: "
                        "&lt;too big&gt; &amp; more; only checks against converged</td>"),
              std::string::npos)
        << "an unjudged feature flagged, its reason escaped";
    EXPECT_NE(md.find("## Coverage of the scene features"), std::string::npos);
    EXPECT_NE(md.find("| feature | unjudged because | cases | model | bullet |"), std::string::npos);
    EXPECT_NE(md.find("| gravity |  | 1 | 3 | 1 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| ⚠ two_threads | model: no case has this feature | 0 |  | n/a |"), std::string::npos) << md;
}

TEST(CoverageReport, NoSectionWithoutCoverageCsv) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    write_report(dir.path());
    EXPECT_EQ(read_text(dir.path() / "report.html").find("id=\"coverage\""), std::string::npos);
    EXPECT_EQ(read_text(dir.path() / "report.md").find("Coverage of the scene features"), std::string::npos);
}

TEST(CoverageReport, ADamagedCoverageCsvIsAnInputErrorNamingItsCell) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    write_text(dir.path() / "coverage.csv",
               "feature,cases,judged_by,reason\ngravity,drop,drop/apex_1/baseline/model,\n");
    try {
        write_report(dir.path());
        FAIL() << "a check id that judges nothing was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("coverage.csv:2:14: column 'judged_by'"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "report.html"));
}

}  // namespace
}  // namespace tramp::reports
