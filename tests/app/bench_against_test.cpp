// tramp bench --against and --one-repeat as a child process: bad input is one line and exit 2
// with nothing written (the path is quoted as every user text is, cut short past 60 bytes), and
// the binary against itself writes both tables and exits as they say.
#include "cli_helpers.hpp"
#include "tables/bench_tables.hpp"

#include <sys/stat.h>

namespace tramp_cli {
namespace {

// Few pairs of short runs on the 7×7 net: the run takes seconds, the figures are only noise.
const std::string kTinyComparison = " --size 7 --rounds 6 --node-steps 200000";

class BenchAgainstTest : public CliTest {
protected:
    ::testing::AssertionResult nothing_written() const {
        for (const char* name : {"bench_compare.csv", "bench_history.csv"})
            if (fs::exists(out_ / name)) return ::testing::AssertionFailure() << name << " was written";
        return no_temp_files();
    }
    std::string script(const std::string& name, const std::string& text, bool executable) const {
        const auto path = dir_ / name;
        write(path, text);
        chmod(path.c_str(), executable ? 0755 : 0644);
        return path.string();
    }
};

TEST_F(BenchAgainstTest, MissingOtherIsBadInput) {
    const auto missing = (dir_ / "no_tramp").string();
    const Outcome o = tramp("bench --against '" + missing + "' --out '" + out_.string() + "'");
    EXPECT_TRUE(bad_input(o, {"tramp: --against '", "no such file"}));
    EXPECT_TRUE(nothing_written());
}

TEST_F(BenchAgainstTest, OtherNotExecutableIsBadInput) {
    const auto other = script("tramp_copy", "#!/bin/sh\nexit 0\n", false);
    EXPECT_TRUE(bad_input(tramp("bench --against '" + other + "' --out '" + out_.string() + "'"),
                          {"tramp: --against '", "not executable"}));
    EXPECT_TRUE(nothing_written());
}

TEST_F(BenchAgainstTest, OtherWithoutTheModeIsBadInput) {
    // What an older tramp says to an option it does not know.
    const auto other =
        script("old_tramp",
               "#!/bin/sh\necho 'tramp: The following argument was not expected: --one-repeat' >&2\nexit 2\n", true);
    EXPECT_TRUE(bad_input(
        tramp("bench --against '" + other + "' --out '" + out_.string() + "'"),
        {"tramp: --against '", "has no `tramp bench --one-repeat` mode", "exited 2", "not expected: --one-repeat"}));
    EXPECT_TRUE(nothing_written());
}

TEST_F(BenchAgainstTest, OneRepeatNeedsOneSize) {
    EXPECT_TRUE(bad_input(tramp("bench --one-repeat --out '" + out_.string() + "'"),
                          {"--one-repeat: needs exactly one --size"}));
    EXPECT_TRUE(bad_input(tramp("bench --contact 1 --size 7"), {"--contact"}));
}

TEST_F(BenchAgainstTest, OneRepeatPrintsOneFigure) {
    const Outcome o = tramp("bench --one-repeat --size 7 --contact 1 --node-steps 100000");
    ASSERT_EQ(o.status, 0) << o.err;
    const auto lines = lines_of(o.out);
    ASSERT_EQ(lines.size(), 1u) << o.out;
    ASSERT_EQ(lines[0].rfind("node_steps_per_second ", 0), 0u) << lines[0];
    EXPECT_GT(std::stod(lines[0].substr(22)), 0);
}

TEST_F(BenchAgainstTest, AgainstItselfWritesBothTablesAndAppendsTheHistory) {
    // A history from an earlier commit is kept, this run's rows after it.
    fs::create_directories(out_);
    const tramp::BenchHistoryRow earlier{"0123456789ab", "2026-01-01T00:00:00Z", "model", 7, 0, 1, 1e8, "cpu", 0.5};
    tramp::write_bench_history(out_ / "bench_history.csv", {earlier});
    const Outcome o =
        tramp("bench --against '" + std::string(TRAMP_EXE) + "' --out '" + out_.string() + "'" + kTinyComparison);
    ASSERT_LE(o.status, 1) << o.err;
    const auto rows = tramp::read_bench_compare(out_ / "bench_compare.csv");
    ASSERT_EQ(rows.size(), 2u);  // n = 7: contact 0 and 1, one thread
    bool slower = false;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(rows[i].engine, "model");
        EXPECT_EQ(rows[i].n, 7);
        EXPECT_EQ(rows[i].contact, static_cast<int>(i));
        EXPECT_EQ(rows[i].threads, 1);
        EXPECT_LE(rows[i].speed.low, rows[i].speed.ratio);
        EXPECT_LE(rows[i].speed.ratio, rows[i].speed.high);
        EXPECT_GT(rows[i].speed.low, 0);
        slower = slower || rows[i].verdict == tramp::SpeedVerdict::slower;
    }
    // The exit status is what the table says, and the summary names the worst row.
    EXPECT_EQ(o.status, slower ? 1 : 0);
    EXPECT_NE(o.out.find("worst: model n = 7 contact "), std::string::npos) << o.out;
    const auto history = tramp::read_bench_history(out_ / "bench_history.csv");
    ASSERT_EQ(history.size(), 3u);
    EXPECT_EQ(history[0].commit, earlier.commit);
    for (std::size_t i = 1; i < history.size(); ++i) {
        EXPECT_EQ(history[i].n, 7);
        EXPECT_EQ(history[i].contact, static_cast<int>(i - 1));
        EXPECT_GT(history[i].node_steps_per_second, 0);
        EXPECT_FALSE(history[i].commit.empty());
        EXPECT_FALSE(history[i].cpu_model.empty());
    }
    EXPECT_TRUE(no_temp_files());
}

}  // namespace
}  // namespace tramp_cli
