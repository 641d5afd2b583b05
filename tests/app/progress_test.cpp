// Progress of a long command (app/progress.cpp, docs/cli.md): off a terminal one plain line per
// finished job on stderr; on a terminal one line redrawn in place; stdout the same either way.
#include "cli_helpers.hpp"

#include <regex>

namespace {

using namespace tramp_cli;

// One case with a check against the converged truth: 2 jobs (model, exact) and 4 truth runs.
class Progress : public CliTest {
protected:
    void SetUp() override {
        CliTest::SetUp();
        tables("scene,n\nsmall,5\n",
               "case,scene,ball_radius,ball_z,duration,engines\ndrop,small,0.8,2,1.2,model;exact\n");
        write(dir_ / "cases" / "checks.csv",
              "case,metric,reference,candidate,tolerance,kind\n"
              "drop,rest_sag,exact,model,1e-6,abs\ndrop,apex_1,converged,model,0.05,rel\n");
    }
    std::string validate_args(const fs::path& out) const {
        return "validate --cases '" + cases_dir() + "' --out '" + out.string() + "'";
    }
};

TEST_F(Progress, OffATerminalEachFinishedJobIsOneLine) {
    const Outcome o = tramp(validate_args(out_));
    ASSERT_EQ(o.status, 0) << o.out << o.err;
    const std::regex line(
        R"(tramp: \[(\d+)/(\d+)\] \d+\.\d s (drop model|drop exact|drop independent|drop truth (h|h/2|h/4|the nudged run)))");
    int jobs = 0;
    for (const auto& l : lines_of(o.err)) {
        std::smatch m;
        ASSERT_TRUE(std::regex_match(l, m, line)) << "not a progress line: " << l;
        ++jobs;
        EXPECT_EQ(std::stoi(m[1]), jobs) << l;
    }
    EXPECT_EQ(jobs, 7) << o.err;  // model, exact, independent (the twins of the converged check), 4 truth runs
    EXPECT_EQ(o.out.find('['), std::string::npos) << "progress on stdout: " << o.out;
    // Warm: the truth is cached, only the three jobs run.
    const Outcome warm = tramp(validate_args(out_));
    EXPECT_EQ(lines_of(warm.err).size(), 3u) << warm.err;
    EXPECT_EQ(warm.out, o.out);
}

TEST_F(Progress, OnATerminalOneLineIsRedrawnAndStdoutIsUnchanged) {
    if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1) to give tramp a terminal";
    const Outcome plain = tramp(validate_args(dir_ / "plain"));
    ASSERT_EQ(plain.status, 0) << plain.err;
    // script(1) runs tramp on a pseudo-terminal; tramp's stdout goes to a file, its stderr to the terminal.
    const fs::path stdout_file = dir_ / "tty_stdout.txt";
    const std::string inner =
        std::string("'") + TRAMP_EXE + "' " + validate_args(out_) + " >'" + stdout_file.string() + "'";
    const Outcome o = ::tramp::test::run_command("script -qec \"" + inner + "\" /dev/null", dir_);
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.out.find("\r\033[K[7/7] "), std::string::npos) << "the last redraw: " << o.out;
    EXPECT_NE(o.out.find("drop truth h/4"), std::string::npos) << "the running job: " << o.out;
    EXPECT_EQ(o.out.find("tramp: ["), std::string::npos) << "plain lines on a terminal: " << o.out;
    // stdout differs from the plain run only in the numbers a second run measures anew.
    const std::regex numbers("[0-9.e+-]+");
    EXPECT_EQ(std::regex_replace(read_text(stdout_file), numbers, "#"), std::regex_replace(plain.out, numbers, "#"));
}

}  // namespace
