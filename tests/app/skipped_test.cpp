// A judge that cannot represent a scene: MuJoCo 2.2.2 refuses a 75×75 net before it
// builds anything (its mjData buffer would pass the 2 GB limit, tests/mujoco pins the trap).
// `validate` then reports that engine's checks as SKIPPED with MuJoCo's reason — neither passed
// nor failed, exit 0 when nothing else failed — and `run`, where the user asked for that engine
// on that case, refuses it as bad input before anything runs.
#include "cli_helpers.hpp"

#include <string>

namespace {

using namespace tramp_cli;

const std::string kBigScene = "scene,n\nbig,75\n";
const std::string kBigCase = "case,scene,duration,engines\nbig_drop,big,0.01,mujoco\n";

class Skipped : public CliTest {};

TEST_F(Skipped, ValidateSkipsTheChecksOfAnEngineThatCannotBuildTheScene) {
    tables(kBigScene, kBigCase);
    write(dir_ / "cases" / "checks.csv",
          "case,metric,reference,candidate,tolerance,kind\nbig_drop,max_energy_gain,0,mujoco,0.2,max\n");
    const Outcome o = tramp("validate --cases '" + cases_dir() + "' --out '" + out_.string() + "'");
    EXPECT_EQ(o.status, 0) << o.out << o.err;
    EXPECT_NE(o.out.find("SKIPPED  big_drop  max_energy_gain  0 -> mujoco"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("validation: 0 passed, 0 failed, 1 skipped"), std::string::npos) << o.out;

    const auto checks = lines_of(read_text(out_ / "checks.csv"));
    ASSERT_EQ(checks.size(), 2u);
    EXPECT_NE(checks[1].find(",SKIPPED,\"mujoco cannot run this case: MuJoCo 2.2.2 cannot build this scene"),
              std::string::npos)
        << checks[1];
    EXPECT_NE(checks[1].find("2 GB"), std::string::npos) << checks[1];
    // Not a failure of anything judged: failures.csv has its header only.
    EXPECT_EQ(lines_of(read_text(out_ / "failures.csv")).size(), 1u) << read_text(out_ / "failures.csv");
    EXPECT_TRUE(no_temp_files());
}

// MuJoCo has no counterpart of implicit_euler (docs/engines.md): the same verdict, with that reason.
TEST_F(Skipped, ValidateSkipsTheChecksOfAnEngineWithoutTheCasesIntegrator) {
    tables(kScenes,
           "case,scene,ball_radius,duration,integrator,engines\nimplicit_drop,tiny,0.5,0.05,implicit_euler,model;"
           "mujoco\n");
    write(dir_ / "cases" / "checks.csv",
          "case,metric,reference,candidate,tolerance,kind\nimplicit_drop,max_energy_gain,0,mujoco,0.2,max\n"
          "implicit_drop,max_energy_gain,0,model,0.2,max\n");
    const Outcome o = tramp("validate --cases '" + cases_dir() + "' --out '" + out_.string() + "'");
    EXPECT_EQ(o.status, 0) << o.out << o.err;
    EXPECT_NE(o.out.find("validation: 1 passed, 0 failed, 1 skipped"), std::string::npos) << o.out;
    const std::string checks = read_text(out_ / "checks.csv");
    const auto lines = lines_of(checks);
    ASSERT_EQ(lines.size(), 3u) << checks;
    EXPECT_NE(lines[1].find(",SKIPPED,"), std::string::npos) << lines[1];
    EXPECT_NE(lines[1].find("mujoco cannot run this case: engine 'mujoco' has no integrator 'implicit_euler'"),
              std::string::npos)
        << lines[1];
    EXPECT_NE(lines[2].find(",PASS,"), std::string::npos) << "the model still runs it: " << lines[2];
}

TEST_F(Skipped, RunRefusesTheEngineOnThatSceneAsBadInput) {
    tables(kBigScene, kBigCase);
    EXPECT_TRUE(bad_input(run(), {"big_drop", "mujoco", "2 GB"}));
    EXPECT_TRUE(out_is_clean());
}

}  // namespace
