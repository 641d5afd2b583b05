// `tramp report` as a user runs it: after a real `tramp validate`, from the output folder alone;
// and bad usage exiting 2 with one line naming the problem.
#include "process.hpp"
#include "reports/svg.hpp"
#include "tables/csv.hpp"
#include "xml_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#ifndef TRAMP_EXE
#error "TRAMP_EXE must name the tramp executable"
#endif

namespace tramp::test {
namespace {

TEST(ReportCommand, RendersAValidateOutputNamingEveryCaseAndCheck) {
    TempFolder dir;
    Outcome r;
    ASSERT_NO_FATAL_FAILURE(validate_and_report_small_cases(dir.path(), r));
    const fs::path out = dir.path() / "out";
    EXPECT_NE(r.out.find("report.html"), std::string::npos);
    const std::string html = read_text(out / "report.html"), md = read_text(out / "report.md");
    ASSERT_FALSE(html.empty());
    ASSERT_FALSE(md.empty());
    const auto error = xml_error(html);
    EXPECT_FALSE(error) << *error;

    // Every check that validate judged: as a row of its case's table, and by its id in the
    // grouped checks when it did not pass (a passing one may stand in its case's worst line);
    // every case by its heading.
    // The four rows of checks.csv, the twins of the three against exact (against independent) and
    // independent's agreement with exact on the four static metrics both give (bounce: rest_sag,
    // loaded_sag, ball_rest_z; net_alone: rest_sag), made by rule (docs/metrics.md).
    const csv::Table checks = csv::read_file(out / "checks.csv");
    ASSERT_EQ(checks.rows.size(), 11u);
    const int status = checks.column("status");
    for (const auto& row : checks.rows) {
        const std::string id =
            row.cells[0].text + "/" + row.cells[1].text + "/" + row.cells[2].text + "/" + row.cells[3].text;
        const std::string& verdict = row.cells[static_cast<std::size_t>(status)].text;
        if (verdict != "PASS") {
            EXPECT_NE(html.find(id), std::string::npos) << id;
        }
        const std::string cells = "<td>" + verdict + "</td><td>" + row.cells[1].text + "</td><td>" + row.cells[2].text +
            "</td><td>" + row.cells[3].text + "</td>";
        EXPECT_NE(html.find(cells, html.find("Case " + row.cells[0].text + "<")), std::string::npos) << id;
    }
    for (const char* name : {"bounce", "net_alone"}) {
        EXPECT_NE(html.find("Case " + std::string(name) + "<"), std::string::npos) << name;
        EXPECT_NE(md.find("### " + std::string(name)), std::string::npos) << name;
    }
    // Validation (against exact or independent) and regression (against baseline) counted apart:
    // loaded_sag's 1e-300 m fails against exact and against its twin.
    EXPECT_NE(html.find("validation: 8 passed, 2 failed; regression: 0 passed, 1 failed"), std::string::npos);
    EXPECT_NE(md.find("validation: 8 passed, 2 failed; regression: 0 passed, 1 failed"), std::string::npos);
    EXPECT_NE(html.find(xml_escaped("A ball <&> \"quoted\" bouncing")), std::string::npos);
    EXPECT_EQ(html.find("A ball <&>"), std::string::npos);
    // The bounce has a trajectory: its height chart with apex marks is on the page.
    EXPECT_NE(html.find("Ball height — bounce"), std::string::npos);
    EXPECT_NE(html.find("model apex_1 = "), std::string::npos);
}

TEST(ReportCommand, MissingMetricsExitsTwoWithOneLineNamingTheFile) {
    TempFolder dir;
    const Outcome r = tramp("report --out '" + dir.path().string() + "'", dir.path());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find((dir.path() / "metrics.csv").string()), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir.path() / "report.html"));
}

// failures.csv and stability_map.csv, malformed: exit 2, one line naming the file and
// where in it, and no report written.
TEST(ReportCommand, MalformedFailuresAndStabilityMapExitTwoNamingFileAndPlace) {
    struct Bad {
        std::string file, text, at;
    };
    const std::vector<Bad> tables = {
        {"failures.csv", "case,engine,stage,message\nc,model,dynamic,boom\n", ":1:"},  // no time column
        {"failures.csv", "case,engine,stage,time,message\nc,model,dynamic,soon,boom\n", ":2:17:"},
        {"failures.csv", "case,engine,stage,time,message\nc,model,\"dyn\n", ":2:9:"},  // unterminated quote
        {"stability_map.csv",
         "case,integrator,contact_stiffness,dt_estimate,dt_largest_stable,capped\nc,rk4,1e5,1e-3,2e-3,2\n", ":2:21:"},
        {"stability_map.csv",
         "case,integrator,contact_stiffness,dt_estimate,dt_largest_stable,dt\nc,rk4,1e5,1e-3,2e-3,x\n", ":2:21:"},
        {"checks.csv",
         "case,metric,reference,candidate,reference_value,candidate_value,difference,tolerance,kind,status\n"
         "c,m,0,model,0,1,1,lots,max,FAIL\n",
         ":2:19:"},
    };
    for (const auto& bad : tables) {
        TempFolder dir;
        write_text(dir.path() / "metrics.csv", "case,engine,metric,value\nc,model,steps,3\n");
        write_text(dir.path() / bad.file, bad.text);
        const Outcome r = tramp("report --out '" + dir.path().string() + "'", dir.path());
        EXPECT_EQ(r.status, 2) << bad.file << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find((dir.path() / bad.file).string() + bad.at), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir.path() / "report.html")) << bad.file;
        EXPECT_FALSE(fs::exists(dir.path() / "report.md")) << bad.file;
    }
}

TEST(ReportCommand, UnknownOptionIsAUsageError) {
    TempFolder dir;
    EXPECT_EQ(tramp("report --cases x", dir.path()).status, 2);
    const Outcome help = tramp("--help", dir.path());
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("report"), std::string::npos);
}

}  // namespace
}  // namespace tramp::test
