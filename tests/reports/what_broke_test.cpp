// The "What broke" section (reports/what_broke.hpp): it opens both files, names the suspect with
// its most telling checks, draws the suspect against the consensus with where they part, and the
// headline is the worst validation check whenever one failed.
#include "reports/what_broke.hpp"

#include "reports/report.hpp"
#include "reports/summary.hpp"
#include "sample_out.hpp"
#include "xml_check.hpp"

#include <gtest/gtest.h>

namespace tramp::reports {
namespace {

using test::read_text;
using test::TempFolder;
using test::write_text;

// The sample's drop case: model against bullet failed, diagnosed as the model's stiffness.
void write_diagnosis_of_sample(const std::filesystem::path& out) {
    test::write_sample_out(out);
    write_text(out / "diagnosis.csv",
               "case,suspect,agrees,disagrees,parameter,factor,explained,unbacked\n"
               "drop,model,bullet;exact,bullet,stiffness,1.01,0.97,\n");
}

BallSeries line(std::vector<double> t, std::vector<double> z) {
    BallSeries b;
    b.t = std::move(t);
    b.z = std::move(z);
    return b;
}

TEST(WhatBroke, OpensThePageAndTheSummary) {
    TempFolder dir;
    write_diagnosis_of_sample(dir.path());
    write_report(dir.path());
    const std::string html = read_text(dir.path() / "report.html"), md = read_text(dir.path() / "report.md");
    const auto section = html.find("<h2>What broke</h2>");
    ASSERT_NE(section, std::string::npos);
    EXPECT_LT(section, html.find("id=\"summary\""));
    EXPECT_NE(html.find("model (the model&#39;s force code (model/)) disagrees with bullet in 1 case"),
              std::string::npos);
    EXPECT_NE(html.find("stiffness ×1.01 (explains 97%)"), std::string::npos);
    EXPECT_NE(html.find("<td>drop</td><td>apex_1</td><td>bullet</td><td>model</td>", section), std::string::npos);
    EXPECT_NE(html.find("What broke — drop: model against the consensus (bullet)"), std::string::npos);
    const auto page_error = test::xml_error(html);
    EXPECT_FALSE(page_error) << *page_error;
    EXPECT_EQ(md.find("## What broke"), md.find("\n\n") + 2);
    EXPECT_NE(md.find("- drop/apex_1/bullet/model: "), std::string::npos);
}

// A touch count misses by an infinite ratio against its zero tolerance, whatever the size of the
// defect; the apex that says how far the model is off leads.
TEST(WhatBroke, SizesLeadTheExactCounts) {
    TempFolder dir;
    write_diagnosis_of_sample(dir.path());
    std::string checks = read_text(dir.path() / "checks.csv");
    checks += "drop,touch_2,bullet,model,1,0,1,0,abs,FAIL\n";
    write_text(dir.path() / "checks.csv", checks);
    const RunData data = load_run(dir.path());
    const auto views = what_broke(data);
    ASSERT_EQ(views.size(), 1u);
    ASSERT_EQ(views[0].telling.size(), 2u);
    EXPECT_EQ(views[0].telling[0]->metric, "apex_1");
    EXPECT_EQ(views[0].telling[1]->metric, "touch_2");
}

TEST(WhatBroke, NoSectionWithoutADiagnosis) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    write_text(dir.path() / "diagnosis.csv", "case,suspect,agrees,disagrees,parameter,factor,explained,unbacked\n");
    write_report(dir.path());
    EXPECT_EQ(read_text(dir.path() / "report.html").find("What broke"), std::string::npos);
    EXPECT_EQ(read_text(dir.path() / "report.md").find("What broke"), std::string::npos);
}

TEST(WhatBroke, FirstPartingIsTheFirstSampleOutsideTheTube) {
    const BallSeries consensus = line({0, 1, 2, 3}, {0, 1, 2, 3});
    // 0.05 off at t = 0.5 (within 0.1), 0.3 off at t = 1.5.
    const BallSeries suspect = line({0.5, 1.5, 2.5}, {0.55, 1.8, 2.5});
    EXPECT_EQ(first_parting(suspect, consensus, 0.1, std::nullopt), 1.5);
    EXPECT_EQ(first_parting(suspect, consensus, 0.5, std::nullopt), std::nullopt);
    EXPECT_EQ(first_parting(suspect, consensus, 0.1, 1.0), std::nullopt);  // past the horizon: not judged
}

TEST(WhatBroke, TheTubeIsTheWidestApexToleranceInMetres) {
    CheckRow rel, abs, other;
    rel.metric = "apex_1", rel.kind = CheckKind::rel, rel.tolerance = 0.01, rel.reference_value = 5.0;
    abs.metric = "apex_2", abs.kind = CheckKind::abs, abs.tolerance = 0.02;
    other.metric = "rest_sag", other.kind = CheckKind::abs, other.tolerance = 1;
    EXPECT_DOUBLE_EQ(tube_of({&rel, &abs, &other}), 0.05);
    EXPECT_DOUBLE_EQ(tube_of({}), kTubeFloor);
}

TEST(WhatBroke, TheHeadlineIsTheWorstValidationCheckWhenOneFailed) {
    CheckRow validation, regression;
    validation.reference = "bullet", validation.status = CheckStatus::fail;
    validation.difference = 2, validation.tolerance = 1;
    regression.reference = "baseline", regression.status = CheckStatus::fail;
    regression.difference = 1e9, regression.tolerance = 1;
    EXPECT_EQ(worst_check({validation, regression})->reference, "bullet");
    validation.difference = 0.5, validation.status = CheckStatus::pass;  // validation passed
    EXPECT_EQ(worst_check({validation, regression})->reference, "baseline");
}

}  // namespace
}  // namespace tramp::reports
