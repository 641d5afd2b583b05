// The `tramp` command line (docs/cli.md), run as a child process: a tiny valid run, and every kind of
// bad input or usage exiting 2 with one line on stderr and nothing half-written.
#include "cli_helpers.hpp"

#include <cstdio>
#include <regex>
#include <string>
#include <vector>

namespace {

using namespace tramp_cli;

// ------------------------------------------------------------------------------------------------

class CliRun : public CliTest {};

TEST_F(CliRun, TinyCaseWritesMetricsAndBallTrajectory) {
    tables(kScenes, kCases);
    const Outcome o = run();
    ASSERT_EQ(o.status, 0) << "stderr: " << o.err;

    const auto metrics = lines_of(read_text(out_ / "metrics.csv"));
    ASSERT_FALSE(metrics.empty()) << "no " << out_ / "metrics.csv";
    EXPECT_EQ(metrics[0], "case,engine,metric,value");
    bool model_steps = false, exact_rows = false;
    for (std::size_t i = 1; i < metrics.size(); ++i) {
        EXPECT_TRUE(metrics[i].starts_with("tiny_drop,model,") || metrics[i].starts_with("tiny_drop,exact,"))
            << metrics[i];
        model_steps |= metrics[i] == "tiny_drop,model,steps,50";  // 0.05 s / 1 ms
        exact_rows |= metrics[i].starts_with("tiny_drop,exact,");
    }
    EXPECT_TRUE(model_steps) << "no 'tiny_drop,model,steps,50' row";
    EXPECT_TRUE(exact_rows) << "no row for the exact engine";

    const auto ball = lines_of(read_text(out_ / "tiny_drop" / "model" / "ball.csv"));
    ASSERT_FALSE(ball.empty()) << "no " << out_ / "tiny_drop" / "model" / "ball.csv";
    EXPECT_EQ(ball[0], "t,x,y,z,vx,vy,vz,contacts,energy");
    ASSERT_EQ(ball.size(), 52u) << "header and one row per 1 ms step, t = 0 … 0.05 s";
    // The ball starts at rest at (0, 0, 7) with no contact; 50 ms of free fall keeps it out of reach.
    EXPECT_TRUE(ball[1].starts_with("0,0,0,7,0,0,0,0,")) << ball[1];
    EXPECT_TRUE(no_temp_files());
}

// A check on a metric past the predictable horizon is UNPREDICTABLE with its reason,
// makes validate exit 1, and is never blessed. The seed drop at dt = 1e-4 has an apex_2 (its
// second contact splits in two) that the converged drop does not have.
class CliValidate : public CliTest {};

TEST_F(CliValidate, AnUnpredictableCheckFailsValidationAndIsNotBlessed) {
    tables("scene\nseed\n", "case,scene,dt,duration\nfine,seed,0.0001,3\n");
    write(dir_ / "cases" / "checks.csv",
          "case,metric,reference,candidate,tolerance,kind\n"
          "fine,apex_1,converged,model,0.0031,rel\n"
          "fine,apex_1,baseline,model,1e-9,rel\n"
          "fine,apex_2,baseline,model,1e-9,rel\n");
    const std::string validate = "validate --cases '" + cases_dir() + "' --out '" + out_.string() + "'";
    const Outcome o = tramp(validate + " --update-baseline");
    EXPECT_EQ(o.status, 1) << o.out << o.err;
    EXPECT_NE(o.out.find("UNPREDICTABLE  fine  apex_2  baseline -> model"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("no apex_2 in any converged run"), std::string::npos) << o.out;
    // The one check against converged passes, as do its twin against independent and the checks of
    // converged against independent that validate adds by rule.
    EXPECT_NE(o.out.find("PASS  fine  apex_1  independent -> model"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find(" passed, 0 failed; regression: 1 passed, 0 failed, 1 unpredictable"), std::string::npos)
        << o.out;
    const std::string baseline = read_text(dir_ / "cases" / "baseline.csv");
    EXPECT_NE(baseline.find("fine,model,apex_1,"), std::string::npos) << baseline;
    EXPECT_EQ(baseline.find("fine,model,apex_2,"), std::string::npos) << "blessed past the horizon: " << baseline;
    // The outputs: converged in metrics.csv, the truth with its columns, the reason in checks.csv.
    EXPECT_NE(read_text(out_ / "metrics.csv").find("fine,converged,apex_1,"), std::string::npos);
    const auto truth = lines_of(read_text(out_ / "truth.csv"));
    ASSERT_FALSE(truth.empty());
    EXPECT_TRUE(truth[0].starts_with("case,metric,value,error_estimate,observed_order,predictable,reason,"))
        << truth[0];
    EXPECT_NE(read_text(out_ / "checks.csv").find(",UNPREDICTABLE,no apex_2 in any converged run"), std::string::npos);
    // Without the row, validation passes, and the cached truth is reused.
    write(dir_ / "cases" / "checks.csv",
          "case,metric,reference,candidate,tolerance,kind\n"
          "fine,apex_1,converged,model,0.0031,rel\n"
          "fine,apex_1,baseline,model,1e-9,rel\n");
    const auto cache = fs::last_write_time(*fs::directory_iterator(out_ / "converged"));
    const Outcome again = tramp(validate);
    EXPECT_EQ(again.status, 0) << again.out << again.err;
    EXPECT_EQ(fs::last_write_time(*fs::directory_iterator(out_ / "converged")), cache);
}

// The tiny case's 0.5 m ball fits through a 1 m cell (corner distance √0.5 m), so it cannot rest on
// the net and loaded_sag / ball_rest_z cannot be computed. runner.hpp: EngineResult::notes holds
// "metrics that could not be computed, and why", and `tramp run` prints each note on stderr; the
// missing metric must be explained, not silently dropped.
TEST_F(CliRun, UncomputableLoadedSagIsExplained) {
    tables(kScenes, kCases);
    const Outcome o = run();
    ASSERT_EQ(o.status, 0) << "stderr: " << o.err;
    const std::string metrics = read_text(out_ / "metrics.csv");
    ASSERT_EQ(metrics.find(",loaded_sag,"), std::string::npos) << "the ball cannot rest on the net: " << metrics;
    for (const std::string engine : {"model", "exact"}) {
        bool noted = false;
        for (const auto& line : lines_of(o.err))
            noted |=
                line.find("tiny_drop " + engine) != std::string::npos && line.find("loaded_sag") != std::string::npos;
        EXPECT_TRUE(noted) << "no note on " << engine << "'s missing loaded_sag; stderr: \"" << o.err << "\"";
    }
}

// --frames K: every K-th step of each dynamic run as VTK, frames numbered in order, and the
// .series files giving each frame its time (k·K·dt), so ParaView plays them at the right pace.
TEST_F(CliRun, FramesWritesEveryKthStepWithItsTime) {
    tables(kScenes, kCases);
    const Outcome o = run("--engine model --frames 10");
    ASSERT_EQ(o.status, 0) << "stderr: " << o.err;
    const fs::path frames = out_ / "tiny_drop" / "model" / "frames";
    // 50 steps of 1 ms: steps 0, 10, 20, 30, 40, 50.
    const std::string series = read_text(frames / "nets.vtk.series");
    for (int k = 0; k < 6; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "nets_%06d.vtk", k);
        EXPECT_TRUE(fs::exists(frames / name)) << name;
        EXPECT_NE(series.find(std::string("\"") + name + "\""), std::string::npos) << series;
    }
    EXPECT_FALSE(fs::exists(frames / "nets_000006.vtk"));
    EXPECT_NE(series.find("\"time\": 0.03"), std::string::npos) << series;
    // A 3×3 net: 9 points and 2·3·2 = 12 links; the ball one point with its radius.
    const std::string net = read_text(frames / "nets_000003.vtk");
    EXPECT_NE(net.find("POINTS 9 double"), std::string::npos) << net;
    EXPECT_NE(net.find("LINES 12 36"), std::string::npos) << net;
    const std::string ball = read_text(frames / "ball_000003.vtk");
    EXPECT_NE(ball.find("SCALARS radius double 1"), std::string::npos) << ball;
    EXPECT_TRUE(no_temp_files());
}

// ------------------------------------------------------------------------------------------------
// Bad tables: status 2, one line naming file:line:column, nothing written.

struct BadTable {
    std::string name;
    std::string scenes, cases;
    std::string file;  // scenes.csv or cases.csv
    std::string location;  // ":line:column:" (or ": " for a file that cannot be read)
    std::string what;  // another piece the message must contain
};

void PrintTo(const BadTable& b, std::ostream* os) { *os << b.name; }

const std::string kCaseHead = "case,scene,duration,";

const std::vector<BadTable> kBadTables = {
    {"unknown_column", "scene,n,colour\ntiny,3,red\n", kCases, "scenes.csv", ":1:9:", "colour"},
    {"missing_scene_column", "n\n3\n", kCases, "scenes.csv", ":1:", "scene"},
    {"missing_case_column", kScenes, "scene,duration\ntiny,0.05\n", "cases.csv", ":1:", "case"},
    {"non_numeric", kScenes, kCaseHead + "dt\ntiny_drop,tiny,0.05,fast\n", "cases.csv", ":2:21:", "fast"},
    {"nan_text", kScenes, kCaseHead + "dt\ntiny_drop,tiny,0.05,nan\n", "cases.csv", ":2:21:", "dt"},
    {"inf_text", "scene,n,stiffness\ntiny,3,inf\n", kCases, "scenes.csv", ":2:8:", "stiffness"},
    {"duplicate_case", kScenes, "case,scene,duration\ntiny_drop,tiny,0.05\ntiny_drop,tiny,0.05\n", "cases.csv",
     ":3:1:", "tiny_drop"},
    {"unknown_scene", kScenes, "case,scene,duration\ntiny_drop,huge,0.05\n", "cases.csv", ":2:11:", "huge"},
    {"negative_ball_mass", kScenes, kCaseHead + "ball_mass\ntiny_drop,tiny,0.05,-1\n", "cases.csv",
     ":2:21:", "ball_mass"},
    {"node_mass_zero", "scene,n,node_mass\ntiny,3,0\n", kCases, "scenes.csv", ":2:8:", "node_mass"},
    {"node_mass_negative", "scene,n,node_mass\ntiny,3,-0.1\n", kCases, "scenes.csv", ":2:8:", "node_mass"},
    {"n_below_three", "scene,n\ntiny,2\n", kCases, "scenes.csv", ":2:6:", "n"},
    {"n_not_whole", "scene,n\ntiny,3.5\n", kCases, "scenes.csv", ":2:6:", "n"},
    {"dt_zero", kScenes, kCaseHead + "dt\ntiny_drop,tiny,0.05,0\n", "cases.csv", ":2:21:", "dt"},
    {"dt_negative", kScenes, kCaseHead + "dt\ntiny_drop,tiny,0.05,-1e-3\n", "cases.csv", ":2:21:", "dt"},
    {"duration_zero", kScenes, "case,scene,duration\ntiny_drop,tiny,0\n", "cases.csv", ":2:16:", "duration"},
    {"unknown_engine", kScenes, kCaseHead + "engines\ntiny_drop,tiny,0.05,model;warp\n", "cases.csv", ":2:21:", "warp"},
    {"unknown_integrator", kScenes, kCaseHead + "integrator\ntiny_drop,tiny,0.05,rk99\n", "cases.csv",
     ":2:21:", "rk99"},
    {"empty_case_cell", kScenes, "case,scene,duration\n,tiny,0.05\n", "cases.csv", ":2:1:", "case"},
    {"empty_scene_cell", kScenes, "case,scene,duration\ntiny_drop,,0.05\n", "cases.csv", ":2:11:", "scene"},
    {"missing_scenes_file", "", kCases, "scenes.csv", ": ", "cannot open"},
    {"missing_cases_file", kScenes, "", "cases.csv", ": ", "cannot open"},
};

class CliBadTable : public CliTest, public ::testing::WithParamInterface<BadTable> {};

TEST_P(CliBadTable, ExitsTwoWithOneLineAndWritesNothing) {
    const BadTable& b = GetParam();
    // An empty text stands for "no such file".
    if (!b.scenes.empty()) write(dir_ / "cases" / "scenes.csv", b.scenes);
    if (!b.cases.empty()) write(dir_ / "cases" / "cases.csv", b.cases);
    const Outcome o = run();
    EXPECT_TRUE(bad_input(o, {cases_file(b.file) + b.location, b.what}));
    EXPECT_TRUE(out_is_clean());
}

INSTANTIATE_TEST_SUITE_P(Classes, CliBadTable, ::testing::ValuesIn(kBadTables),
                         [](const ::testing::TestParamInfo<BadTable>& info) { return info.param.name; });

// ------------------------------------------------------------------------------------------------
// Bad parameters and usage.

class CliUsage : public CliTest {};

// contact_stiffness 1e6 on 0.1 kg nodes: ω ≈ √((8·500 + 2·1e6)/0.1) ≈ 4.5e3 rad/s, so symplectic
// Euler needs dt below ≈ 4.5e-4 s; the table's 1e-4 is fine, --set dt=2e-3 is not.
TEST_F(CliUsage, UnstableDtIsRefusedWithTheEstimateAndASuggestion) {
    // The ball pressed into the net: a ball that cannot reach it within the run would not count.
    tables(kScenes,
           "case,scene,ball_radius,ball_z,contact_stiffness,dt,duration,engines\nstiff,tiny,0.5,0.45,1e6,1e-4,0.01,"
           "model\n");
    const Outcome o = run("--set dt=2e-3");
    EXPECT_TRUE(bad_input(o, {"stability estimate"}));
    EXPECT_TRUE(out_is_clean());

    // The suggestion is a dt the same case accepts.
    std::smatch match;
    ASSERT_TRUE(std::regex_search(o.err, match, std::regex(R"(dt\s*<=?\s*([0-9.eE+-]+))"))) << o.err;
    const std::string suggested = match[1];
    const double value = std::stod(suggested);
    EXPECT_GT(value, 0);
    EXPECT_LT(value, 2e-3);
    const Outcome retry = run("--set dt=" + suggested);
    EXPECT_EQ(retry.status, 0) << "suggested dt " << suggested << " refused: " << retry.err;
}

TEST_F(CliUsage, UnknownSetKey) {
    tables(kScenes, kCases);
    EXPECT_TRUE(bad_input(run("--set colour=red"), {"--set colour=red", "colour"}));
    EXPECT_TRUE(out_is_clean());
}

// A defect planted in one engine (--set ENGINE:KEY*=FACTOR) fails the check that compares it with
// another; the same change unscoped moves both engines and the check still passes. The rest sag
// of the seed net is 5.1e-3 m, so 1% stiffer links move it by about 5e-5 m, far outside the
// check's 1e-8 m (relaxation stops at 1e-9 m/s: cases/README.md).
TEST_F(CliValidate, AnEnginesPlantedDefectFailsOnlyWhenScoped) {
    tables("scene\nseed\n", "case,scene,ball_mass,engines\nrest,seed,0,model;exact\n");
    write(dir_ / "cases" / "checks.csv",
          "case,metric,reference,candidate,tolerance,kind\n"
          "rest,rest_sag,exact,model,1e-8,abs\n");
    const std::string validate = "validate --cases '" + cases_dir() + "' --out '" + out_.string() + "' ";
    for (const std::string planted : {"model:stiffness*=1.01", "exact:stiffness*=1.01"}) {
        const Outcome o = tramp(validate + "--set " + planted);
        EXPECT_EQ(o.status, 1) << planted << "\n" << o.out << o.err;
        EXPECT_NE(o.out.find("FAIL  rest  rest_sag  exact -> model"), std::string::npos) << o.out;
        EXPECT_NE(read_text(out_ / "run_info.csv").find("overrides," + planted), std::string::npos);
    }
    const Outcome both = tramp(validate + "--set stiffness*=1.01");
    EXPECT_EQ(both.status, 0) << both.out << both.err;
}

TEST_F(CliUsage, UnknownEngineInSet) {
    tables(kScenes, kCases);
    EXPECT_TRUE(bad_input(run("--set converged:dt=1e-4"), {"--set converged:dt=1e-4", "unknown engine"}));
    EXPECT_TRUE(bad_input(run("--set bullet:dt=1e-4"), {"--set bullet:dt=1e-4", "no selected case runs engine"}));
    EXPECT_TRUE(out_is_clean());
}

TEST_F(CliUsage, MalformedSet) {
    tables(kScenes, kCases);
    EXPECT_TRUE(bad_input(run("--set dt"), {"--set dt"}));
    EXPECT_TRUE(out_is_clean());
}

TEST_F(CliUsage, BadSetValueNamesTheParameter) {
    tables(kScenes, kCases);
    EXPECT_TRUE(bad_input(run("--set dt=fast"), {"--set dt=fast"}));
    EXPECT_TRUE(out_is_clean());
}

TEST_F(CliUsage, UnknownCase) {
    tables(kScenes, kCases);
    EXPECT_TRUE(bad_input(run("--case nosuch"), {"nosuch"}));
    EXPECT_TRUE(out_is_clean());
}

// CLI11 reports this as "A subcommand is required"; only the status and the one line are contract.
TEST_F(CliUsage, UnknownSubcommand) { EXPECT_TRUE(bad_input(tramp("frobnicate"), {})); }

TEST_F(CliUsage, NoSubcommand) { EXPECT_TRUE(bad_input(tramp(""), {})); }

TEST_F(CliUsage, UnknownOption) {
    tables(kScenes, kCases);
    EXPECT_TRUE(bad_input(run("--frobnicate"), {"--frobnicate"}));
    EXPECT_TRUE(out_is_clean());
}

TEST_F(CliUsage, UnknownEngineOption) {
    tables(kScenes, kCases);
    EXPECT_TRUE(bad_input(run("--engine warp"), {"warp"}));
    EXPECT_TRUE(out_is_clean());
}

// --out inside a regular file: nothing can be created there.
TEST_F(CliUsage, UnwritableOutFolder) {
    tables(kScenes, kCases);
    const fs::path blocker = dir_ / "blocker";
    write(blocker, "a regular file\n");
    const Outcome o =
        tramp("run --cases '" + (dir_ / "cases").string() + "' --out '" + (blocker / "out").string() + "'");
    EXPECT_TRUE(bad_input(o, {(blocker / "out").string()}));
    EXPECT_TRUE(fs::is_regular_file(blocker));
    EXPECT_EQ(read_text(blocker), "a regular file\n");
}

}  // namespace
