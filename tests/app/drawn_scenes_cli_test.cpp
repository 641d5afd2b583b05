// What a user who draws a scene meets, through the command line: the resting state found
// away from the seed's parameters, a ball that meets no net, contact_events in its loaded stage,
// memory refused before anything is built, and `tramp --version`.
#include "cli_helpers.hpp"

#include <string>

namespace {

using namespace tramp_cli;

class DrawnScenes : public CliTest {
protected:
    // `tramp run` on the project's cases (TRAMP_DEFAULT_CASES_DIR) into the test's out folder.
    Outcome run_project(const std::string& args, const std::string& before = "") const {
        return ::tramp::test::run_command(before + "'" + TRAMP_EXE + "' run --out '" + out_.string() + "' " + args,
                                          dir_);
    }
    std::string metrics() const { return read_text(out_ / "metrics.csv"); }
};

// Each of these ran its relaxation into a chatter cycle at the case's dt (0.02 m/s for 2e6
// steps, a FAILED job); each settles at half the dt, in every dynamic engine.
TEST_F(DrawnScenes, SeedLoadedSettlesAwayFromTheSeedsParameters) {
    for (const std::string set :
         {"stiffness=505", "stiffness=550", "damping=0", "damping=1", "damping=3", "node_mass=0.12"}) {
        const Outcome o = run_project("--case seed_loaded --engine model --engine bullet --engine mujoco --set " + set);
        EXPECT_EQ(o.status, 0) << set << ": " << o.err;
        const std::string m = metrics();
        for (const std::string engine : {"model", "bullet", "mujoco"})
            EXPECT_NE(m.find("seed_loaded," + engine + ",ball_rest_z,"), std::string::npos) << set << ": " << m;
    }
}

// A ball that falls past every net (four 5 × 5 nets a kilometre away): the loaded problem is the
// ball resting on trampoline 0 whatever the start (docs/metrics.md), and it settles.
TEST_F(DrawnScenes, AFreeFallExitsZeroWithItsLoadedMetrics) {
    tables("scene,n,x,y\nfar,5,1000,0\nfar,5,1000,10\nfar,5,1000,20\nfar,5,1000,30\n",
           "case,scene,ball_z,duration,engines\nfree_fall,far,7,2,model;bullet;mujoco\n");
    const Outcome o = run();
    EXPECT_EQ(o.status, 0) << o.err;
    const std::string m = metrics();
    for (const std::string engine : {"model", "bullet", "mujoco"})
        EXPECT_NE(m.find("free_fall," + engine + ",loaded_sag,"), std::string::npos) << m;
    EXPECT_NE(m.find("free_fall,model,max_contacts,0"), std::string::npos) << "the ball meets no net: " << m;
}

// contact_events at 2e-3 s, half its estimate of 4.4e-3 s: the loaded stage starts with four nodes on
// the ball's surface, whose crossing search once divided 0 by 0.
TEST_F(DrawnScenes, ContactEventsRunsEveryStageAtADtItsEstimateAccepts) {
    const Outcome o = run_project("--case seed_drop --engine model --set integrator=contact_events --set dt=0.002");
    EXPECT_EQ(o.status, 0) << o.err;
    const std::string m = metrics();
    for (const std::string metric : {"rest_sag", "loaded_sag", "ball_rest_z", "apex_1"})
        EXPECT_NE(m.find("seed_drop,model," + metric + ","), std::string::npos) << metric << ": " << m;
}

// Bullet at n = 3001 under a 4 GB address space crashed (exit 139) part-way through building its
// 9e6-node soft body; its estimate (about 15 GB) now refuses it first, naming the largest n.
TEST_F(DrawnScenes, AnEngineThatCannotFitIsRefusedBeforeItIsBuilt) {
    const Outcome o = run_project("--case seed_drop --engine bullet --set n=3001 --set dt=5e-4 --set duration=0.001",
                                  "ulimit -v 4000000; ");
    EXPECT_TRUE(bad_input(
        o, {"engine bullet would need about", "the address-space limit (ulimit -v)", "the largest n that fits is"}));
    EXPECT_TRUE(out_is_clean());
}

// Far above any machine's memory (exact's factorisation of a 10001 × 10001 net, about 1.5 TB):
// validate skips the checks with the same reason.
TEST_F(DrawnScenes, ValidateSkipsAnEngineThatCannotFit) {
    tables("scene,n\nhuge,10001\n", "case,scene,ball_mass,duration,engines\nhuge_rest,huge,0,0.001,exact\n");
    write(dir_ / "cases" / "checks.csv",
          "case,metric,reference,candidate,tolerance,kind\nhuge_rest,rest_sag,-0.01,exact,1,abs\n");
    const Outcome o = tramp("validate --cases '" + cases_dir() + "' --out '" + out_.string() + "'");
    EXPECT_EQ(o.status, 0) << o.out << o.err;
    EXPECT_NE(o.out.find("SKIPPED  huge_rest  rest_sag"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("engine exact would need about"), std::string::npos) << o.out;
    EXPECT_TRUE(bad_input(run(), {"huge_rest", "engine exact would need about", "the largest n that fits is"}));
}

TEST_F(DrawnScenes, VersionNamesEveryComponent) {
    const Outcome o = tramp("--version");
    EXPECT_EQ(o.status, 0) << o.err;
    const auto lines = lines_of(o.out);
    ASSERT_EQ(lines.size(), 4u) << o.out;
    EXPECT_TRUE(lines[0].starts_with("tramp 0.1 (")) << lines[0];
    EXPECT_TRUE(lines[0].ends_with(")")) << lines[0];
    EXPECT_TRUE(lines[1] == "Bullet 3.24 (float64)" || lines[1] == "Bullet none") << lines[1];
    EXPECT_TRUE(lines[2] == "MuJoCo 2.2.2" || lines[2] == "MuJoCo none") << lines[2];
    EXPECT_TRUE(lines[3].starts_with("Boost.Odeint (Boost 1.")) << lines[3] << ": engine independent's library";
    EXPECT_TRUE(o.err.empty()) << o.err;
}

}  // namespace
