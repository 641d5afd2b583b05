// Failures are results: a job whose dt the estimate refuses, or whose relaxation does
// not settle, leaves its metrics missing with the reason in OUT/failures.csv and in every check
// that needed them; the other jobs still run, every table and the report are written, and the
// exit status is 1 (2 stays for bad input found before anything runs).
#include "cli_helpers.hpp"

#include <string>
#include <vector>

namespace {

using namespace tramp_cli;

// tiny_drop runs; stiff presses its ball into the net with contact_stiffness 1e6 at dt = 2e-3 s,
// 3.7× the estimate (bad_input_test.cpp works the figure out).
const std::string kTwoCases =
    "case,scene,ball_radius,ball_z,contact_stiffness,dt,duration,engines\n"
    "tiny_drop,tiny,0.5,7,1e5,1e-3,0.05,model;exact\n"
    "stiff,tiny,0.5,0.45,1e6,2e-3,0.01,model;exact\n";
const std::string kChecksHead = "case,metric,reference,candidate,tolerance,kind\n";

class Failures : public CliTest {
protected:
    Outcome validate(const std::string& checks, const std::string& more = "") {
        tables(kScenes, kTwoCases);
        write(dir_ / "cases" / "checks.csv", checks);
        return tramp("validate --cases '" + cases_dir() + "' --out '" + out_.string() + "' " + more);
    }
    std::string file(const std::string& name) const { return read_text(out_ / name); }
};

TEST_F(Failures, ARefusedJobFailsItsChecksWithTheReasonAndTheOthersStillRun) {
    const Outcome o =
        validate(kChecksHead + "tiny_drop,rest_sag,exact,model,1e-8,abs\nstiff,rest_sag,exact,model,1e-8,abs\n");
    EXPECT_EQ(o.status, 1) << o.out << o.err;
    EXPECT_NE(o.out.find("FAILED  stiff model start"), std::string::npos) << o.out;

    const auto failures = lines_of(file("failures.csv"));
    ASSERT_EQ(failures.size(), 2u) << file("failures.csv");
    EXPECT_EQ(failures[0], "case,engine,stage,time,message");
    EXPECT_TRUE(failures[1].starts_with("stiff,model,start,0,")) << failures[1];
    EXPECT_NE(failures[1].find("exceeds the stability estimate"), std::string::npos) << failures[1];

    const std::string checks = file("checks.csv");
    bool tiny_passed = false, stiff_missing = false;
    for (const auto& line : lines_of(checks)) {
        tiny_passed |= line.starts_with("tiny_drop,rest_sag,exact,model,") && line.find(",PASS") != std::string::npos;
        stiff_missing |= line.starts_with("stiff,rest_sag,exact,model,") &&
            line.find(",MISSING,") != std::string::npos &&
            line.find("exceeds the stability estimate") != std::string::npos;
    }
    EXPECT_TRUE(tiny_passed) << checks;
    EXPECT_TRUE(stiff_missing) << checks;
    // The other jobs' metrics, and the refusal as the stiff model's only one.
    const std::string metrics = file("metrics.csv");
    EXPECT_NE(metrics.find("tiny_drop,model,rest_sag,"), std::string::npos) << metrics;
    EXPECT_NE(metrics.find("stiff,exact,rest_sag,"), std::string::npos) << metrics;
    EXPECT_NE(metrics.find("stiff,model,refused,1"), std::string::npos) << metrics;
    EXPECT_EQ(metrics.find("stiff,model,rest_sag"), std::string::npos) << metrics;
    EXPECT_TRUE(no_temp_files());

    // The report names the failure before anything else.
    const Outcome report = tramp("report --out '" + out_.string() + "'");
    ASSERT_EQ(report.status, 0) << report.err;
    const auto md = lines_of(file("report.md"));
    ASSERT_GE(md.size(), 5u);
    EXPECT_NE(md[2].find("1 job stage failed"), std::string::npos) << md[2];
    EXPECT_NE(md[4].find("stiff model, refused before the first step"), std::string::npos) << md[4];
    const std::string html = file("report.html");
    const auto named = html.find("stiff model, refused before the first step");
    ASSERT_NE(named, std::string::npos);
    EXPECT_LT(named, html.find("passed, ")) << "the failure comes before the verdict";
}

TEST_F(Failures, ARefusalACheckExpectsIsItsResultNotAFailure) {
    const Outcome o = validate(kChecksHead + "tiny_drop,rest_sag,exact,model,1e-8,abs\nstiff,refused,1,model,0,abs\n");
    EXPECT_EQ(o.status, 0) << o.out << o.err;
    EXPECT_EQ(lines_of(file("failures.csv")).size(), 1u) << file("failures.csv");
    EXPECT_NE(o.out.find("PASS  stiff  refused  1 -> model"), std::string::npos) << o.out;
}

TEST_F(Failures, AFailedJobIsNotBlessedIntoTheBaseline) {
    const Outcome o = validate(kChecksHead + "stiff,rest_sag,baseline,model,1e-9,rel\n", "--update-baseline");
    EXPECT_EQ(o.status, 1) << o.out << o.err;
    EXPECT_NE(o.out.find("not updating"), std::string::npos) << o.out;
    EXPECT_FALSE(fs::exists(dir_ / "cases" / "baseline.csv"));
}

TEST_F(Failures, RunRecordsARelaxationThatDoesNotSettleAndExitsOne) {
    // A 101 × 101 net whose links are at their rest length: no pretension, so its slowest mode is
    // far slower than the settling time n·√(m/k) the budget allows for (runs/relaxation.hpp), and
    // it is still swinging (4e-5 m/s) after 5e8 node-steps (49 014 steps, 0.98 s): the rest stage
    // fails; the 10-step dynamic run still gives metrics.
    tables("scene,n,spacing,node_mass,stiffness,damping,rest_length\nfine,101,0.03,9e-5,500,0.3,0.03\n",
           "case,scene,ball_mass,dt,duration,engines\nfine_rest,fine,0,2e-5,2e-4,model\n");
    const Outcome o = run();
    EXPECT_EQ(o.status, 1) << o.err;
    EXPECT_NE(o.err.find("FAILED fine_rest model rest"), std::string::npos) << o.err;
    const auto failures = lines_of(file("failures.csv"));
    ASSERT_EQ(failures.size(), 2u) << file("failures.csv");
    EXPECT_TRUE(failures[1].starts_with("fine_rest,model,rest,")) << failures[1];
    EXPECT_NE(failures[1].find("ran out of its budget of 49014 steps"), std::string::npos) << failures[1];
    const std::string metrics = file("metrics.csv");
    EXPECT_NE(metrics.find("fine_rest,model,steps,10"), std::string::npos) << metrics;
    EXPECT_EQ(metrics.find("rest_sag"), std::string::npos) << metrics;
}

TEST_F(Failures, ARefusedDtIsStillBadInputForRun) {
    tables(kScenes, kTwoCases);
    EXPECT_TRUE(bad_input(run("--case stiff"), {"stiff", "exceeds the stability estimate", "use dt <="}));
    EXPECT_TRUE(out_is_clean());
}

}  // namespace
