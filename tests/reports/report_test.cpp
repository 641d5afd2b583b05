// The whole report rendered in-process from a hand-made output folder: every case and check is
// named, markup in a description is escaped, the page is well-formed, the summary leads, the
// Markdown carries totals and failures, and bad input is an InputError naming the file.
#include "reports/report.hpp"

#include "core/input_error.hpp"
#include "reports/run_data.hpp"
#include "reports/svg.hpp"
#include "sample_out.hpp"
#include "xml_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace tramp::reports {
namespace {

using test::read_text;
using test::TempFolder;
using test::write_text;

struct Rendered {
    std::string html, md;
};

Rendered render(const std::filesystem::path& out) {
    const ReportFiles files = write_report(out);
    EXPECT_EQ(files.html, out / "report.html");
    EXPECT_EQ(files.markdown, out / "report.md");
    return {read_text(files.html), read_text(files.markdown)};
}

// The dynamic runs of a case come model, bullet, bullet_native first, then others by name.
TEST(Report, RunsOfACaseInEngineOrder) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    for (const char* engine : {"zeta", "bullet_native", "mujoco"})
        write_text(dir.path() / "drop" / engine / "ball.csv", test::bounce_csv(0.5));
    const RunData data = load_run(dir.path());
    const auto found =
        std::find_if(data.cases.begin(), data.cases.end(), [](const auto& c) { return c.name == "drop"; });
    ASSERT_NE(found, data.cases.end());
    std::vector<std::string> engines;
    for (const auto& run : found->runs) engines.push_back(run.engine);
    EXPECT_EQ(engines, (std::vector<std::string>{"model", "bullet", "bullet_native", "mujoco", "zeta"}));
}

TEST(Report, NamesEveryCaseAndEveryCheck) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    const Rendered r = render(dir.path());
    for (const char* name : {"drop", "still", "orphan_case"}) {
        EXPECT_NE(r.html.find("Case " + std::string(name) + "<"), std::string::npos) << name;
        EXPECT_NE(r.md.find("### " + std::string(name)), std::string::npos) << name;
    }
    // The grouped checks name the worst and every one that did not pass; each case's own table
    // lists every check, the passing ones too.
    for (const char* id : {"drop/apex_1/bullet/model", "still/rest_sag/baseline/model"})
        EXPECT_NE(r.html.find(id), std::string::npos) << id;
    const auto drop = r.html.find("Case drop<");
    EXPECT_NE(r.html.find("<td>PASS</td><td>rest_sag</td><td>exact</td><td>model</td>", drop), std::string::npos);
}

TEST(Report, EscapesMarkupInACaseDescription) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    const Rendered r = render(dir.path());
    EXPECT_EQ(r.html.find(test::kHostileDescription), std::string::npos) << "the description went in unescaped";
    EXPECT_NE(r.html.find(xml_escaped(test::kHostileDescription)), std::string::npos);
}

TEST(Report, PageAndEveryChartAreWellFormedXml) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    const Rendered r = render(dir.path());
    const auto page_error = test::xml_error(r.html);
    EXPECT_FALSE(page_error) << *page_error;
    const auto svgs = test::svg_documents(r.html);
    // The checks chart, the height chart of `drop`, and the scenes of `drop` and `still`.
    EXPECT_GE(svgs.size(), 4u);
    for (const auto& svg : svgs) {
        const auto error = test::xml_error(svg);
        EXPECT_FALSE(error) << *error;
    }
}

// The one script is inline, after the last replay; the replays' frames are inline data.
TEST(Report, SelfContainedWithOneInlineScriptAndNoNetwork) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    const Rendered r = render(dir.path());
    std::size_t scripts = 0, data = 0;
    for (auto at = r.html.find("<script"); at != std::string::npos; at = r.html.find("<script", at + 1)) {
        const std::string data_tag = "<script type=\"application/json\" class=\"replay-data\">";
        const bool is_data = r.html.compare(at, data_tag.size(), data_tag) == 0;
        (is_data ? data : scripts) += 1;
    }
    EXPECT_EQ(scripts, 1u);
    EXPECT_EQ(data, 1u) << "one replay: drop's";
    EXPECT_GT(r.html.find("<script>"), r.html.rfind("<figure class=\"replay\">"));
    for (const char* reach : {"fetch(", "XMLHttpRequest", "import(", "http:", "https:"}) {
        // The SVG namespace names a URL without fetching it.
        std::string page = r.html;
        for (auto at = page.find("http://www.w3.org/2000/svg"); at != std::string::npos;
             at = page.find("http://www.w3.org/2000/svg"))
            page.erase(at, 26);
        EXPECT_EQ(page.find(reach), std::string::npos) << reach;
    }
    EXPECT_EQ(r.html.find("<link"), std::string::npos);
    EXPECT_EQ(r.html.find("<img"), std::string::npos);
    EXPECT_EQ(r.html.find("src="), std::string::npos);
    EXPECT_EQ(r.html.find("url("), std::string::npos);
    EXPECT_NE(r.html.find("<style>"), std::string::npos);
}

// A replay for the case with a ball and a replay.csv, none for the net alone.
TEST(Report, ReplaysTheCaseWithABallAndNotTheNetAlone) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    // The net alone with a replay.csv: a case without a ball still gets no replay.
    write_text(dir.path() / "still" / "model" / "ball.csv", test::bounce_csv(0.8));
    write_text(dir.path() / "still" / "model" / "replay.csv", test::replay_csv());
    const Rendered r = render(dir.path());
    const auto drop = r.html.find("<h2>Case drop</h2>"), still = r.html.find("<h2>Case still</h2>");
    ASSERT_NE(drop, std::string::npos);
    ASSERT_NE(still, std::string::npos);
    const auto replay = r.html.find("<figure class=\"replay\">", drop);
    EXPECT_LT(replay, r.html.find("</section>", drop));
    EXPECT_EQ(r.html.find("<figure class=\"replay\">", still), std::string::npos);
    // Three frames, the slider over them, the data's times those of replay.csv.
    EXPECT_NE(r.html.find("max=\"2\"", replay), std::string::npos);
    EXPECT_NE(r.html.find("\"t\":[0,0.5,1]", replay), std::string::npos);
}

TEST(Report, SummaryLeadsWithTotalsWorstDiscrepancyAndProvenance) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    const Rendered r = render(dir.path());
    const std::string top = r.html.substr(0, r.html.find("<h2"));
    EXPECT_NE(top.find("validation: 1 passed, 1 failed; regression: 0 passed, 1 failed"), std::string::npos) << top;
    EXPECT_NE(top.find("drop/apex_1/bullet/model"), std::string::npos) << "worst discrepancy: " << top;
    EXPECT_NE(top.find("Bullet 3.24 (float64)"), std::string::npos);
    EXPECT_NE(top.find("2030-01-02T03:04:05Z"), std::string::npos);
    EXPECT_NE(top.find("abc123def456"), std::string::npos);
}

TEST(Report, MarkdownHasTotalsFailedChecksAndMetricTables) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    const Rendered r = render(dir.path());
    EXPECT_NE(r.md.find("validation: 1 passed, 1 failed; regression: 0 passed, 1 failed"), std::string::npos);
    EXPECT_NE(r.md.find("Worst discrepancy: drop/apex_1/bullet/model"), std::string::npos);
    const std::string failed =
        r.md.substr(r.md.find("## Failed checks"), r.md.find("## Metrics") - r.md.find("## Failed checks"));
    EXPECT_NE(failed.find("| drop/apex_1/bullet/model | validation | FAIL |"), std::string::npos) << failed;
    EXPECT_NE(failed.find("| still/rest_sag/baseline/model | regression | MISSING |"), std::string::npos) << failed;
    EXPECT_EQ(failed.find("drop/rest_sag/exact/model"), std::string::npos) << "a passed check is listed as failed";
    EXPECT_NE(r.md.find("| metric | model | bullet | exact |"), std::string::npos);
    EXPECT_NE(r.md.find("| apex_1 | 1.52 | 1.45 | — |"), std::string::npos);
}

// With truth.csv (tramp validate): a check past the horizon is UNPREDICTABLE, counted apart from
// passed and failed and listed with its reason; the case shows the truth with every engine's
// distance to it, and its height chart is hatched from the horizon on.
void write_truth(const std::filesystem::path& out) {
    write_text(out / "truth.csv",
               "case,metric,value,error_estimate,observed_order,predictable,reason,phase_begin,horizon\n"
               "drop,apex_1,1.5,1e-08,4.1,1,extrapolated,0.45,0.9\n"
               "drop,apex_2,1.2,0.01,,0,the 1e-9 m nudge moves it by 0.01,0.9,0.9\n");
    write_text(
        out / "checks.csv",
        "case,metric,reference,candidate,reference_value,candidate_value,difference,tolerance,kind,status,reason\n"
        "drop,apex_1,converged,model,1.5,1.52,0.0133333333333333,0.02,rel,PASS,\n"
        "drop,apex_2,baseline,model,1.1,1.1,0,1e-09,rel,UNPREDICTABLE,the 1e-9 m nudge moves it by 0.01\n");
}

TEST(Report, UnpredictableChecksAreCountedApartWithTheirReason) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    write_truth(dir.path());
    const Rendered r = render(dir.path());
    const std::string line = "validation: 1 passed, 0 failed; regression: 0 passed, 0 failed, 1 unpredictable";
    EXPECT_NE(r.html.find(line), std::string::npos);
    EXPECT_NE(r.md.find(line), std::string::npos);
    EXPECT_NE(r.md.find("❌"), std::string::npos) << "an unpredictable check is no pass";
    const std::string failed =
        r.md.substr(r.md.find("## Failed checks"), r.md.find("## Metrics") - r.md.find("## Failed checks"));
    EXPECT_NE(failed.find("| drop/apex_2/baseline/model | regression | UNPREDICTABLE |"), std::string::npos) << failed;
    EXPECT_NE(failed.find("the 1e-9 m nudge moves it by 0.01"), std::string::npos) << failed;
    // The worst discrepancy is a judged check, never the unpredictable one.
    EXPECT_NE(r.md.find("Worst discrepancy: drop/apex_1/converged/model"), std::string::npos);
    EXPECT_FALSE(test::xml_error(r.html)) << *test::xml_error(r.html);
}

TEST(Report, TruthTableAndHorizonShading) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    write_truth(dir.path());
    const Rendered r = render(dir.path());
    // model's apex_1 1.52 and bullet's 1.45 against the converged 1.5, relative.
    EXPECT_NE(r.md.find("| apex_1 | 1.5 | 1e-08 | 0.0133 | 0.0333 |"), std::string::npos) << r.md;
    EXPECT_NE(r.md.find("Predictable horizon: t = 0.9 s"), std::string::npos);
    EXPECT_NE(r.html.find("<h3>Converged truth</h3>"), std::string::npos);
    EXPECT_NE(r.html.find("1 unpredictable metrics"), std::string::npos);
    EXPECT_NE(r.html.find("beyond the predictable horizon: from t = 0.9 s"), std::string::npos);
    // Without truth.csv nothing is hatched.
    std::filesystem::remove(dir.path() / "truth.csv");
    EXPECT_EQ(render(dir.path()).html.find("beyond the predictable horizon"), std::string::npos);
}

TEST(Report, RunOutputWithoutChecksSaysSo) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    std::filesystem::remove(dir.path() / "checks.csv");
    const Rendered r = render(dir.path());
    EXPECT_NE(r.html.find("No checks in this output"), std::string::npos);
    EXPECT_NE(r.md.find("No checks in this output"), std::string::npos);
    EXPECT_FALSE(test::xml_error(r.html));
}

TEST(Report, StudiesAppearOnlyWhenTheirTablesExist) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    EXPECT_EQ(render(dir.path()).html.find("id=\"studies\""), std::string::npos);
    write_text(dir.path() / "work_precision.csv",
               "case,engine,integrator,dt,cpu_seconds,metric,error,reference\n"
               "drop,model,symplectic_euler,0.001,0.01,apex_1,0.08,1.5\ndrop,model,symplectic_euler,0.0005,0.02,apex_1,"
               "0.04,1.5\n");
    write_text(dir.path() / "bench.csv",
               "engine,integrator,n,threads,contact,steps,seconds,node_steps_per_second\n"
               "model,symplectic_euler,7,1,0,100,0.001,4.9e6\nmodel,symplectic_euler,31,1,0,100,0.02,4.8e6\n");
    write_text(dir.path() / "stability_map.csv",
               "case,integrator,contact_stiffness,dt_estimate,dt_largest_stable\n"
               "drop,symplectic_euler,1e4,0.002,0.003\ndrop,symplectic_euler,1e5,0.0007,0.001\n");
    const Rendered r = render(dir.path());
    EXPECT_NE(r.html.find("id=\"studies\""), std::string::npos);
    for (const char* title : {"Work–precision — drop", "Benchmark — throughput", "Stability map"})
        EXPECT_NE(r.html.find(title), std::string::npos) << title;
    EXPECT_FALSE(test::xml_error(r.html));
}

// Failed jobs lead the page and the summary; every hard case has a row in the stability
// section with its expectation, what happened, its energy gain and the stability map's margins.
TEST(Report, FailuresComeFirstAndHardCasesHaveAStabilitySection) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    write_text(dir.path() / "cases" / "cases.csv",
               "case,scene,ball_mass,ball_radius,ball_z,dt,duration,engines,tags,description\n"
               "drop,net,1,0.5,2,0.001,1.5,model;bullet;exact,,A drop\n"
               "still,net,0,,,0.001,0.2,model;exact,,The net alone\n"
               "slips,net,1,0.1,2,0.001,1,model,hard;stability,A small ball\n"
               "stiff_refused,net,1,0.5,0.45,0.01,1,model,hard,Refused\n");
    write_text(dir.path() / "metrics.csv",
               "case,engine,metric,value\ndrop,model,rest_sag,-0.0051\ndrop,model,steps,1500\n"
               "slips,model,max_energy_gain,0.004\nslips,model,passed_through,1\nslips,model,steps,1000\n"
               "stiff_refused,model,refused,1\n");
    write_text(
        dir.path() / "checks.csv",
        "case,metric,reference,candidate,reference_value,candidate_value,difference,tolerance,kind,status,reason\n"
        "drop,rest_sag,exact,model,,-0.0051,,1e-08,abs,MISSING,exact did not start: boom\n"
        "slips,passed_through,1,model,1,1,0,0,abs,PASS,\n"
        "slips,max_energy_gain,0,model,0,0.004,0.004,0.01,max,PASS,\n"
        "stiff_refused,refused,1,model,1,1,0,0,abs,PASS,\n");
    write_text(
        dir.path() / "failures.csv",
        "case,engine,stage,time,message\ndrop,exact,start,0,boom\ndrop,model,dynamic,1.536,the energy ran away\n");
    write_text(dir.path() / "stability_map.csv",
               "case,integrator,contact_stiffness,dt,dt_estimate,dt_largest_stable,capped\n"
               "slips,symplectic_euler,1e5,0.001,0.0013,0.005,0\n");
    const Rendered r = render(dir.path());
    EXPECT_FALSE(test::xml_error(r.html));
    // Both failures, in order, before the verdict; the blow-up with its time.
    const auto blow_up = r.html.find("drop model, dynamic stage at t = 1.536 s: the energy ran away");
    ASSERT_NE(blow_up, std::string::npos);
    EXPECT_LT(r.html.find("drop exact, could not start: boom"), blow_up);
    EXPECT_LT(blow_up, r.html.find("class=\"verdict fail\">3 passed"));
    EXPECT_LT(r.md.find("drop model, dynamic stage at t = 1.536 s"), r.md.find("3 passed, 1 failed"));
    EXPECT_NE(r.html.find("exact did not start: boom"), std::string::npos) << "the missing value's reason";
    // The stability section: one row per hard case, in cases.csv order.
    const auto section = r.html.find("<section id=\"stability\">");
    ASSERT_NE(section, std::string::npos);
    const std::string rows = r.html.substr(section, r.html.find("</section>", section) - section);
    EXPECT_NE(rows.find("passed_through = 1; max_energy_gain ≤ 0.01"), std::string::npos) << rows;
    EXPECT_NE(rows.find("ran 1 s, passed_through 1"), std::string::npos) << rows;
    EXPECT_NE(rows.find("×5"), std::string::npos) << "largest stable dt / dt" << rows;
    EXPECT_NE(rows.find("×1.3"), std::string::npos) << "estimate / dt" << rows;
    EXPECT_NE(rows.find("refused: the dt is above the stability estimate"), std::string::npos) << rows;
    EXPECT_LT(rows.find(">slips<"), rows.find(">stiff_refused<"));
    EXPECT_EQ(rows.find(">drop<"), std::string::npos) << "only hard cases";
    EXPECT_NE(r.md.find("## Stability on hard cases"), std::string::npos);
}

// Regression checks collapse per case unless one failed, the converged apexes
// are drawn, and the engines are compared on one chart per metric.
TEST(Report, ChecksGroupedByKindConvergedApexesAndEngineComparison) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    write_truth(dir.path());
    std::string checks =
        "case,metric,reference,candidate,reference_value,candidate_value,difference,tolerance,kind,status,reason\n"
        "drop,apex_1,converged,model,1.5,1.52,0.0133333333333333,0.02,rel,PASS,\n"
        "drop,rest_sag,baseline,model,-0.0051,-0.0052,1e-04,1e-09,abs,FAIL,\n";
    for (int i = 0; i < 30; ++i) checks += "drop,m" + std::to_string(i) + ",baseline,model,1,1,0,1e-09,rel,PASS,\n";
    write_text(dir.path() / "checks.csv", checks);
    write_text(dir.path() / "work_precision.csv",
               "case,engine,integrator,dt,cpu_seconds,metric,error\n"
               "drop,model,rk4,0.001,0.01,apex_1,0.001\ndrop,model,rk4,0.0005,0.02,apex_1,0.0001\n"
               "drop,bullet,deformable,0.001,0.05,apex_1,0.01\ndrop,mujoco,rk4,0.001,0.03,apex_1,0.002\n"
               "drop,model,rk4,0.001,0.01,contact_duration_1,0.003\n");
    const Rendered r = render(dir.path());
    EXPECT_FALSE(test::xml_error(r.html)) << *test::xml_error(r.html);
    const auto section = r.html.find("<section id=\"checks\">");
    ASSERT_NE(section, std::string::npos);
    const std::string grouped = r.html.substr(section, r.html.find("</section>", section) - section);
    EXPECT_NE(grouped.find("drop: 30 baseline checks passed, worst m0/baseline/model"), std::string::npos);
    EXPECT_NE(grouped.find("drop/rest_sag/baseline/model"), std::string::npos) << "the failed one by itself";
    EXPECT_EQ(grouped.find("drop/m7/baseline/model"), std::string::npos) << "a passing regression check listed alone";
    EXPECT_LT(grouped.find("drop/apex_1/converged/model"), grouped.find("baseline checks passed"))
        << "validation first";
    EXPECT_NE(r.md.find("## Checks by kind"), std::string::npos);
    EXPECT_NE(r.md.find("| regression | PASS | drop: 30 baseline checks passed, worst m0/baseline/model |"),
              std::string::npos)
        << r.md;
    EXPECT_NE(r.md.find("| regression | FAIL | drop/rest_sag/baseline/model |"), std::string::npos);
    EXPECT_EQ(r.md.find("drop/m7/baseline/model"), std::string::npos);
    // truth.csv: apex_1 predictable at 1.5 ± 1e-08; apex_2 unpredictable, not drawn.
    EXPECT_NE(r.html.find("converged apex_1 = 1.5 ± 1e-08 m"), std::string::npos);
    EXPECT_EQ(r.html.find("converged apex_2"), std::string::npos);
    EXPECT_NE(r.html.find("Engines compared — apex_1 of drop"), std::string::npos);
    EXPECT_NE(r.html.find("Engines compared — contact_duration_1 of drop"), std::string::npos);
    EXPECT_NE(r.html.find("Engines swept: model, bullet, mujoco"), std::string::npos);
    // The same comparison in numbers in the Markdown, at each scheme's finest dt (drop lasts 1.5 s).
    EXPECT_NE(r.md.find("## Engines compared on drop"), std::string::npos);
    EXPECT_NE(r.md.find("| model | rk4 | 0.0005 | 0.0133 | 0.0001 | — |"), std::string::npos) << r.md;
    EXPECT_NE(r.md.find("| mujoco | rk4 | 0.001 | 0.02 | 0.002 | — |"), std::string::npos) << r.md;
}

// The Markdown goes into a CI job summary, which GitHub cuts at 1 MiB and our workflow budgets at
// 64 KB: a run the size of the default cases (21 cases, about 300 checks, five engines) must fit.
TEST(Report, MarkdownOfADefaultSizedRunFitsAJobSummary) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    const std::vector<std::string> engines = {"model", "bullet", "bullet_native", "mujoco", "exact"};
    std::string cases = "case,scene,ball_mass,ball_radius,ball_z,duration,engines,description\n";
    std::string metrics = "case,engine,metric,value\n",
                truth = "case,metric,value,error_estimate,observed_order,predictable,reason,phase_begin,horizon\n";
    std::string checks =
        "case,metric,reference,candidate,reference_value,candidate_value,difference,tolerance,kind,status,reason\n";
    for (int c = 0; c < 25; ++c) {
        const std::string name = "case_number_" + std::to_string(c);
        cases += name + ",net,1,0.5,2,1.5,model;bullet;bullet_native;mujoco;exact,A case with a longish description\n";
        for (const auto& e : engines)
            for (int m = 0; m < 14; ++m) metrics += name + "," + e + ",metric_" + std::to_string(m) + ",1.23456789\n";
        for (int m = 0; m < 8; ++m)
            truth += name + ",apex_" + std::to_string(m + 1) + ",1.2345678,1e-08,4.1,1,extrapolated,0.45,0.9\n";
        for (int k = 0; k < 20; ++k)
            checks += name + ",metric_" + std::to_string(k % 14) + "," + (k < 12 ? "baseline" : "converged") +
                ",model,1.2345678,1.2345679,1e-07,0.001,rel," + (k == 3 || k == 15 ? "FAIL" : "PASS") + ",\n";
    }
    write_text(dir.path() / "cases" / "cases.csv", cases);
    write_text(dir.path() / "metrics.csv", metrics);
    write_text(dir.path() / "truth.csv", truth);
    write_text(dir.path() / "checks.csv", checks);
    const Rendered r = render(dir.path());
    std::cout << "report.md of 25 cases, 500 checks: " << r.md.size() << " bytes\n";
    EXPECT_LT(r.md.size(), 64u * 1024) << "report.md is " << r.md.size() << " bytes";
    EXPECT_NE(r.md.find("case_number_24: 11 baseline checks passed"), std::string::npos);
    // A commit that breaks every check still fits: long lists are cut, the page has them all.
    std::string failing = checks;
    for (auto at = failing.find(",PASS,"); at != std::string::npos; at = failing.find(",PASS,", at))
        failing.replace(at, 6, ",FAIL,");
    write_text(dir.path() / "checks.csv", failing);
    const Rendered broken = render(dir.path());
    EXPECT_LT(broken.md.size(), 64u * 1024) << "report.md is " << broken.md.size() << " bytes";
    EXPECT_NE(broken.md.find("more in report.html"), std::string::npos);
    EXPECT_NE(broken.html.find("case_number_24/metric_13/converged/model"), std::string::npos);
}

TEST(Report, MissingMetricsIsAnInputErrorNamingTheFile) {
    TempFolder dir;
    try {
        write_report(dir.path());
        FAIL() << "no error for an empty folder";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find((dir.path() / "metrics.csv").string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "report.html"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "report.md"));
}

TEST(Report, MalformedTablesAreInputErrorsNamingFileAndColumn) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    write_text(dir.path() / "metrics.csv", "case,engine,metric\ndrop,model,apex_1\n");
    try {
        write_report(dir.path());
        FAIL() << "no error for a metrics.csv without its value column";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("metrics.csv"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("value"), std::string::npos) << e.what();
    }
    test::write_sample_out(dir.path());
    write_text(dir.path() / "drop" / "model" / "ball.csv", "t,x,y,z,vx,vy,vz,contacts,energy\n0,0,0,abc,0,0,0,0,1\n");
    try {
        write_report(dir.path());
        FAIL() << "no error for a non-numeric height";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("ball.csv:2:"), std::string::npos) << e.what();
    }
}

// The report reads OUT/<case>/<engine>/ for every case named in metrics.csv and
// checks.csv, so a name there that is not an identifier (a tampered or hand-made folder) would
// read outside OUT; it is bad input at its cell, and no report is written.
TEST(Report, ACaseNameThatIsNotAnIdentifierIsAnInputErrorAtItsCell) {
    const std::vector<std::pair<std::string, std::string>> tables = {
        {"metrics.csv", "case,engine,metric,value\ndrop,model,steps,1\n../../etc,model,steps,1\n"},
        {"metrics.csv", "case,engine,metric,value\ndrop,model,steps,1\n/etc,model,steps,1\n"},
        {"checks.csv",
         "case,metric,reference,candidate,reference_value,candidate_value,difference,tolerance,kind,status\n"
         "drop,rest_sag,exact,model,1,1,0,0.001,abs,PASS\n../../etc,rest_sag,exact,model,1,1,0,0.001,abs,PASS\n"},
        {"metrics.csv", "case,engine,metric,value\ndrop,model,steps,1\ndrop,../x,steps,1\n"},
    };
    for (const auto& [table, text] : tables) {
        SCOPED_TRACE(text);
        TempFolder dir;
        test::write_sample_out(dir.path());
        write_text(dir.path() / table, text);
        try {
            write_report(dir.path());
            FAIL() << "no error for a name that is not an identifier";
        } catch (const InputError& e) {
            const std::string message = e.what();
            const std::string at = (dir.path() / table).string() + ":3:";
            EXPECT_TRUE(message.starts_with(at)) << message;
            EXPECT_NE(message.find("is not a valid name"), std::string::npos) << message;
        }
        EXPECT_FALSE(std::filesystem::exists(dir.path() / "report.html"));
    }
}

// A folder under OUT/<case>/ whose name is not an identifier was not written by tramp: not an
// engine, and not read (its ball.csv here is not even a table).
TEST(Report, AFolderUnderACaseThatIsNotAnEngineNameIsNotRead) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    for (const char* folder : {"bad name", ".hidden", "con"})
        write_text(dir.path() / "drop" / folder / "ball.csv", "not \" a table");
    const Rendered r = render(dir.path());
    EXPECT_NE(r.html.find("Case drop<"), std::string::npos);
    EXPECT_EQ(r.html.find("bad name"), std::string::npos);
}

TEST(Report, WritesAtomicallyAndReplacesAnOldReport) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    write_text(dir.path() / "report.html", "old");
    render(dir.path());
    EXPECT_NE(read_text(dir.path() / "report.html"), "old");
    for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace tramp::reports
