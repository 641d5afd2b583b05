// The SVG writer and every chart: escaping, number output, and well-formed XML for ordinary,
// hostile (<&>" in names) and degenerate (empty, zero, non-finite) input.
#include "reports/svg.hpp"

#include "reports/charts.hpp"
#include "reports/check_groups.hpp"
#include "reports/palette.hpp"
#include "xml_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace tramp::reports {
namespace {

using test::xml_error;

::testing::AssertionResult well_formed(const std::string& xml) {
    if (const auto error = xml_error(xml))
        return ::testing::AssertionFailure() << *error << "\n" << xml.substr(0, 2000);
    return ::testing::AssertionSuccess();
}

const std::string kHostile = "a<b & c>\"d\" 'e'";

TEST(XmlChecker, AcceptsWellFormedAndRejectsEachKindOfMistake) {
    // The checker is the tests' only parser, so it must itself catch what it claims to.
    EXPECT_FALSE(xml_error("<a x=\"1\"><b/>t &amp; &#38; &#x26;</a>"));
    EXPECT_FALSE(xml_error("<!DOCTYPE html>\n<html><!-- c < & --><p>x</p></html>"));
    EXPECT_TRUE(xml_error("<a><b></a></b>"));  // crossed
    EXPECT_TRUE(xml_error("<a><b></b>"));  // unclosed
    EXPECT_TRUE(xml_error("<a x=1></a>"));  // unquoted
    EXPECT_TRUE(xml_error("<a x=\"1\" x=\"2\"></a>"));  // duplicate attribute
    EXPECT_TRUE(xml_error("<a>1 & 2</a>"));  // bare &
    EXPECT_TRUE(xml_error("<a>1 < 2</a>"));  // bare <
    EXPECT_TRUE(xml_error("<a x=\"<\"></a>"));  // < in attribute
    EXPECT_TRUE(xml_error("<a></a><b></b>"));  // two roots
    EXPECT_TRUE(xml_error("text"));  // no root
}

TEST(SvgNumber, TwoDecimalsAtMostWithoutTrailingZeros) {
    EXPECT_EQ(svg_number(3), "3");
    EXPECT_EQ(svg_number(2.5), "2.5");
    EXPECT_EQ(svg_number(-0.001), "0");
    EXPECT_EQ(svg_number(12.3456), "12.35");
    EXPECT_EQ(svg_number(std::numeric_limits<double>::quiet_NaN()), "0");
}

TEST(Svg, EveryElementKindIsWellFormedAndTextIsEscaped) {
    Svg svg(200, 100, kHostile);
    svg.line({0, 0}, {10, 10}, {"#000", 1, "2 2", 0.5}, kHostile);
    svg.polyline({{0, 0}, {1, 1}, {2, 0}}, {"#123456", 2, "", 1});
    svg.polygon({{0, 0}, {1, 1}, {2, 0}}, {"#000", 1, "", 1}, {"#fff", 0.5});
    svg.rect(1, 2, 3, 4, {}, {"red", 0.3}, kHostile);
    svg.circle({5, 5}, 2, {"#000", 1, "", 1}, {"none", 1});
    svg.text({1, 1}, kHostile, {12, Anchor::end, true, "#222", -90});
    const std::string doc = svg.str();
    EXPECT_TRUE(well_formed(doc));
    EXPECT_EQ(doc.find(kHostile), std::string::npos) << "raw text leaked into the markup";
    EXPECT_NE(doc.find(xml_escaped(kHostile)), std::string::npos);
    EXPECT_NE(doc.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
}

TEST(Svg, NonFinitePointsSplitAPolylineInsteadOfCorruptingIt) {
    Svg svg(100, 100, "t");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    svg.polyline({{0, 0}, {1, 1}, {nan, 2}, {3, 3}, {4, 4}}, {"#000", 1, "", 1});
    const std::string doc = svg.str();
    EXPECT_TRUE(well_formed(doc));
    std::size_t count = 0;
    for (auto at = doc.find("<polyline"); at != std::string::npos; at = doc.find("<polyline", at + 1)) ++count;
    EXPECT_EQ(count, 2u);
    EXPECT_EQ(doc.find("nan"), std::string::npos);
}

// Path data of Svg::lines: tenths, relative steps, separators only where numbers would run
// together, a repeated point dropped and a run of equal steps written as one.
std::string path_data(const std::vector<std::vector<Point>>& pieces) {
    Svg svg(100, 100, "t");
    svg.lines(pieces, {"#000", 1, "", 1});
    const std::string doc = svg.str();
    EXPECT_TRUE(well_formed(doc));
    const auto at = doc.find("<path d=\"");
    return at == std::string::npos ? "" : doc.substr(at + 9, doc.find('"', at + 9) - at - 9);
}

TEST(Svg, LinesAreCompactRelativePathsToATenth) {
    EXPECT_EQ(path_data({{{0, 0}, {1.04, 2}, {1.04, 2}, {2.08, 4}, {5, -3.33}}}), "M0 0l1 2 1.1 2 2.9-7.3");
    EXPECT_EQ(path_data({{{0, 0}, {1, 1}, {2, 2}, {3, 3}}}), "M0 0l3 3") << "equal steps are one straight step";
    EXPECT_EQ(path_data({{{10, 20}, {10.5, 20.5}, {10.3, 19.8}}}), "M10 20l.5.5-.2-.7");
    EXPECT_EQ(path_data({{{0.25, 1}, {2, 1}}}), "M.3 1l1.7 0")
        << "1.75 rounds to 1.8 minus .3: the step of the rounded points";
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(path_data({{{0, 0}, {1, 0}, {nan, 0}, {3, 3}, {4, 4}}, {{7, 7}, {8, 9}}}), "M0 0l1 0M3 3l1 1M7 7l1 2")
        << "a non-finite point and each piece start a new line";
    EXPECT_EQ(path_data({{{0, 0}}, {{nan, nan}}}), "") << "nothing drawable, no element";
}

BallSeries bounce() {
    BallSeries b;
    for (int i = 0; i <= 2000; ++i) {
        const double t = i * 1e-3;
        const double phase = std::fmod(t, 0.8);
        b.t.push_back(t);
        b.x.push_back(0);
        b.y.push_back(0);
        b.z.push_back(0.5 + 4 * phase * (0.8 - phase));
        b.contacts.push_back(phase < 0.05 || phase > 0.75 ? 2 : 0);
        b.energy.push_back(1);
    }
    return b;
}

TEST(Charts, HeightChartIsWellFormedWithHostileNames) {
    const BallSeries model = bounce(), other = bounce();
    const std::string doc = height_chart(kHostile, {{"model", &model, {1.14, 1.14}}, {kHostile, &other, {}}});
    EXPECT_TRUE(well_formed(doc));
    EXPECT_NE(doc.find("apex_1"), std::string::npos);
    EXPECT_NE(doc.find("apex_2"), std::string::npos);
}

TEST(Charts, HeightChartOfAFlatOrEmptySeriesIsStillWellFormed) {
    BallSeries flat = bounce();
    for (double& z : flat.z) z = 1;
    const BallSeries empty;
    EXPECT_TRUE(well_formed(height_chart("flat", {{"model", &flat, {}}})));
    EXPECT_TRUE(well_formed(height_chart("empty", {{"model", &empty, {2.0}}})));
}

CaseData sample_case() {
    CaseData c;
    c.name = kHostile;
    CaseSpec spec;
    spec.name = kHostile;
    TrampolineSpec a, b;
    b.theta_x = 0.5;
    b.translation = Vec3(0, 8, -3);
    spec.scene.trampolines = {a, b};
    spec.scene.ball = BallSpec{};
    c.spec = spec;
    EngineRun run;
    run.engine = "model";
    for (const double t : {0.0, 1.0, 2.0}) {
        SceneFrame f;
        f.time = t;
        for (int tr = 0; tr < 2; ++tr)
            for (int iy = 0; iy < 7; ++iy)
                for (int ix = 0; ix < 7; ++ix) f.nodes.push_back(spec.scene.trampolines[tr].flat_position(ix, iy));
        // The last moment has the ball far below the nets: drawn as an arrow at the edge.
        f.ball = t < 2 ? Vec3(0, 0, 7 - 3 * t) : Vec3(0, 0, -80);
        run.frames.push_back(f);
    }
    c.runs = {run};
    return c;
}

TEST(Charts, SceneChartDrawsEveryNetAndTheBall) {
    const CaseData c = sample_case();
    const std::string doc = scene_chart(c);
    EXPECT_TRUE(well_formed(doc));
    // One path per panel for both nets, each net 7 lines × 2 directions (a move each), three panels.
    std::size_t paths = 0, lines = 0;
    for (auto at = doc.find("<path d=\""); at != std::string::npos; at = doc.find("<path d=\"", at + 1)) {
        ++paths;
        const std::string d = doc.substr(at, doc.find('"', at + 9) - at);
        lines += static_cast<std::size_t>(std::count(d.begin(), d.end(), 'M'));
    }
    EXPECT_EQ(paths, 3u);
    EXPECT_EQ(lines, 3u * 2 * 7 * 2);
    EXPECT_NE(doc.find("<circle"), std::string::npos);
    EXPECT_NE(doc.find("ball at z = -80 m"), std::string::npos);
}

TEST(Charts, SceneChartWithoutSnapshotsDrawsTheFlatScene) {
    CaseData c = sample_case();
    c.runs.clear();
    const std::string doc = scene_chart(c);
    EXPECT_TRUE(well_formed(doc));
    EXPECT_NE(doc.find("no snapshots were written"), std::string::npos);
    CaseData nothing;
    nothing.name = "bare";
    EXPECT_TRUE(well_formed(scene_chart(nothing)));
}

TEST(Charts, ChecksChartNamesEveryCheckAndMarksTheTolerance) {
    std::vector<CheckRow> checks;
    auto add = [&](const std::string& metric, std::optional<double> difference, double tolerance, CheckStatus status) {
        CheckRow c;
        c.case_name = kHostile;
        c.metric = metric;
        c.reference = "exact";
        c.candidate = "model";
        c.difference = difference;
        c.tolerance = tolerance;
        c.kind = CheckKind::abs;
        c.status = status;
        checks.push_back(c);
    };
    add("small", 1e-12, 1e-6, CheckStatus::pass);
    add("zero", 0.0, 1e-9, CheckStatus::pass);
    add("over", 3.0, 1.0, CheckStatus::fail);
    add("zero_tolerance", 1.0, 0.0, CheckStatus::fail);  // infinitely over
    add("missing", std::nullopt, 1.0, CheckStatus::missing);
    const std::string doc = checks_chart(grouped_checks(checks));
    EXPECT_TRUE(well_formed(doc));
    // The worst validation check names the case's group; the others that did not pass are listed
    // by themselves, the passing ones not.
    EXPECT_NE(doc.find(xml_escaped(kHostile + ": worst of 5 validation checks: zero_tolerance/exact/model")),
              std::string::npos);
    for (const auto& c : checks)
        EXPECT_EQ(doc.find(xml_escaped(c.id())) != std::string::npos, !c.passed() && c.metric != "zero_tolerance")
            << c.id();
    EXPECT_NE(doc.find("tolerance"), std::string::npos);
    EXPECT_NE(doc.find("MISSING"), std::string::npos);
    EXPECT_NE(doc.find("Validation (exact, converged, another engine)"), std::string::npos);
    EXPECT_EQ(doc.find("Regression (against baseline)"), std::string::npos) << "no regression checks, no heading";
}

CheckRow check(const std::string& case_name, const std::string& metric, const std::string& reference, double difference,
               CheckStatus status) {
    CheckRow c;
    c.case_name = case_name, c.metric = metric, c.reference = reference, c.candidate = "model";
    c.difference = difference, c.tolerance = 1, c.status = status;
    return c;
}

TEST(CheckGroups, ValidationFirstWorstPerCaseRegressionCollapsedUnlessFailed) {
    const std::vector<CheckRow> checks = {
        check("a", "r1", "baseline", 0, CheckStatus::pass),    check("a", "v1", "exact", 0.1, CheckStatus::pass),
        check("a", "r2", "baseline", 0.5, CheckStatus::pass),  check("a", "r3", "baseline", 2, CheckStatus::fail),
        check("a", "v2", "converged", 0.3, CheckStatus::pass), check("a", "r4", "baseline", 0, CheckStatus::pass),
        check("b", "r1", "baseline", 0, CheckStatus::pass),    check("b", "r2", "baseline", 0, CheckStatus::pass),
        check("b", "v1", "bullet", 3, CheckStatus::fail),      check("b", "v2", "bullet", 0.2, CheckStatus::pass),
        check("b", "v3", "exact", 1.5, CheckStatus::fail)};
    const std::vector<CheckLine> lines = grouped_checks(checks);
    std::vector<std::string> labels;
    for (const auto& l : lines) labels.push_back(l.label());
    const std::vector<std::string> expected = {
        "a: worst of 2 validation checks: v2/converged/model",  // a's worst validation check
        "b: worst of 3 validation checks: v1/bullet/model",  // b's worst, a failure
        "b/v3/exact/model",  // b's other failure, by itself
        "a: 3 baseline checks passed, worst r2/baseline/model",  // a's passing regression checks: one line
        "a/r3/baseline/model",  // a's failed regression check, by itself
        "b: 2 baseline checks passed, worst r1/baseline/model"};
    EXPECT_EQ(labels, expected);
    EXPECT_FALSE(lines[0].regression);
    EXPECT_TRUE(lines[3].regression);
    EXPECT_EQ(lines[3].count, 3);
    EXPECT_EQ(lines[4].check->status, CheckStatus::fail);
    EXPECT_EQ(lines[4].count, 1);
}

TEST(Charts, HeightChartDrawsTheConvergedApexesWithErrorBars) {
    const BallSeries model = bounce(), bullet = bounce();
    const std::string doc = height_chart("drop", {{"model", &model, {1.14}}, {"bullet", &bullet, {1.1}}}, std::nullopt,
                                         {{1, 1.12, 0.01, 0.3}, {2, 0.9, 0.02, std::nullopt}});
    EXPECT_TRUE(well_formed(doc));
    EXPECT_NE(doc.find("converged apex_1 = 1.12 ± 0.01 m"), std::string::npos);
    // apex_2 has no engine mark and no flight start: there is nowhere to put it.
    EXPECT_EQ(doc.find("converged apex_2"), std::string::npos);
    EXPECT_NE(doc.find("converged apex ± error"), std::string::npos) << "legend";
    // Every engine in its own colour.
    EXPECT_NE(doc.find(palette::engine("model")), std::string::npos);
    EXPECT_NE(doc.find(palette::engine("bullet")), std::string::npos);
    EXPECT_EQ(height_chart("drop", {{"model", &model, {1.14}}}).find("converged apex"), std::string::npos);
}

WorkPrecisionRow work_precision(const std::string& case_name, const std::string& engine, const std::string& integrator,
                                const std::string& metric, double dt, double cpu_seconds, double error) {
    return {.case_name = case_name,
            .engine = engine,
            .integrator = integrator,
            .dt = dt,
            .cpu_seconds = cpu_seconds,
            .metric = metric,
            .error = error};
}

TEST(Charts, EngineComparisonHasOneSeriesPerEngineAndIntegrator) {
    std::vector<WorkPrecisionRow> wp;
    for (const auto& [engine, integrator] : std::vector<std::pair<std::string, std::string>>{
             {"model", "symplectic_euler"}, {"model", "rk4"}, {"bullet", "deformable"}, {"mujoco", "rk4"}})
        for (const double dt : {1e-3, 5e-4}) {
            wp.push_back(work_precision("seed_drop", engine, integrator, "apex_1", dt, 1e-3 / dt * 0.01, dt * 10));
            wp.push_back(
                work_precision("seed_drop", engine, integrator, "contact_duration_1", dt, 1e-3 / dt * 0.01, dt * 20));
            wp.push_back(work_precision("other", engine, integrator, "apex_1", dt, 1, 1));
        }
    const std::string doc = engine_comparison_chart("seed_drop", "apex_1", wp, 3);
    EXPECT_TRUE(well_formed(doc));
    EXPECT_NE(doc.find("Engines compared — apex_1 of seed_drop"), std::string::npos);
    EXPECT_NE(doc.find("CPU time per simulated second"), std::string::npos);
    std::size_t polylines = 0;
    for (auto at = doc.find("<polyline"); at != std::string::npos; at = doc.find("<polyline", at + 1)) ++polylines;
    EXPECT_EQ(polylines, 4u) << "one line per engine and integrator, nothing of the other case or metric";
    for (const char* key : {"model symplectic_euler", "model rk4", "bullet deformable", "mujoco rk4"})
        EXPECT_NE(doc.find(key), std::string::npos) << key;
    EXPECT_NE(doc.find(palette::engine("mujoco")), std::string::npos);
    EXPECT_TRUE(well_formed(engine_comparison_chart("seed_drop", "apex_1", {}, 3)));
}

TEST(Charts, StudyChartsAreWellFormedForDataAndForNothing) {
    std::vector<WorkPrecisionRow> wp = {work_precision("c", "model", "symplectic_euler", "apex_1", 1e-3, 0.01, 0.05),
                                        work_precision("c", "model", "symplectic_euler", "apex_1", 5e-4, 0.02, 0.025),
                                        // an error of 0 is not drawable on a log axis
                                        work_precision("c", "model", "rk4", "apex_1", 1e-3, 0.04, 0.0),
                                        work_precision("c", kHostile, kHostile, kHostile, 1e-3, 0.04, 1e-6)};
    const std::string w = work_precision_chart("c", wp);
    EXPECT_TRUE(well_formed(w));
    EXPECT_NE(w.find("not drawn"), std::string::npos);
    std::vector<BenchRow> bench = {{"model", "symplectic_euler", 7, 1, 0, 100, 0.01},
                                   {"model", "symplectic_euler", 15, 1, 0, 100, 0.05},
                                   {"bullet", "symplectic_euler", 7, 4, 1, 100, 0.1}};
    EXPECT_TRUE(well_formed(bench_chart(bench)));
    std::vector<StabilityRow> map = {{.case_name = "c",
                                      .integrator = "symplectic_euler",
                                      .contact_stiffness = 1e4,
                                      .dt_estimate = 1e-3,
                                      .dt_largest_stable = 2e-3},
                                     {.case_name = "c",
                                      .integrator = "symplectic_euler",
                                      .contact_stiffness = 1e5,
                                      .dt_estimate = 3e-4,
                                      .dt_largest_stable = 6e-4}};
    EXPECT_TRUE(well_formed(stability_chart(map)));
    EXPECT_TRUE(well_formed(work_precision_chart("none", {})));
    EXPECT_TRUE(well_formed(bench_chart({})));
    EXPECT_TRUE(well_formed(stability_chart({})));
}

}  // namespace
}  // namespace tramp::reports
