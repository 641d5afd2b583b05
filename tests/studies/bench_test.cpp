// tramp bench's measurement loop and its summary against the speed targets.
#include "studies/bench.hpp"

#include "runs/engine_factory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace tramp {
namespace {

bool has_line(const std::vector<std::string>& lines, const std::string& text) {
    return std::any_of(lines.begin(), lines.end(),
                       [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

TEST(Bench, SummaryDividesTheMatchingRows) {
    // Made-up timings chosen so every ratio is a round number.
    auto row = [](const char* engine, int n, int threads, int contact, double seconds) {
        BenchRow r{engine, "x", n, threads, contact, 1000, seconds};
        return r;
    };
    const std::vector<BenchRow> rows = {
        row("model", 101, 1, 0, 1.0),   row("model", 101, 1, 1, 1.25),          row("bullet", 101, 1, 0, 100.0),
        row("bullet", 101, 1, 1, 50.0), row("model", 301, 1, 0, 2.0),           row("model", 301, 2, 0, 1.0),
        row("model", 301, 1, 1, 2.1),   row("bullet_native", 101, 1, 0, 200.0), row("bullet_native", 101, 1, 1, 400.0),
    };
    const auto lines = bench_summary(rows);
    EXPECT_TRUE(has_line(lines, "n = 101 without contact: 1.02e+07 node-steps/s")) << lines[0];
    EXPECT_TRUE(has_line(lines, "n = 101: model/Bullet per node-step 100x without contact"));
    EXPECT_TRUE(has_line(lines, ", 40x in contact"));
    // 101² node-steps × 1000 steps over 100 s and 50 s; bullet_native over 200 s and 400 s.
    EXPECT_TRUE(has_line(lines, "n = 101: bullet 1.02e+05 node-steps/s without contact, 2.04e+05 in contact"));
    EXPECT_TRUE(has_line(lines, "n = 101: bullet_native 5.1e+04 node-steps/s without contact, 2.55e+04 in contact"));
    EXPECT_FALSE(has_line(lines, "n = 301: bullet"));
    EXPECT_TRUE(has_line(lines, "n = 101: a model step in contact costs 1.250x"));
    EXPECT_TRUE(has_line(lines, "n = 301: a model step in contact costs 1.050x"));
    EXPECT_TRUE(has_line(lines, "n = 301, contact 0: 2 threads run 2.00x as fast as 1"));
    EXPECT_FALSE(has_line(lines, "n = 301, contact 1: 2 threads"));  // no such pair of rows
    EXPECT_FALSE(has_line(lines, "n = 301: model/Bullet"));
}

TEST(Bench, MeasuresEveryEngineAndWritesTheTable) {
    BenchOptions options;
    options.sizes = {7};
    options.model_node_steps = 5e4;  // a few ms: this checks the loop, not the speed
    options.reference_node_steps = 5e3;
    options.repeats = 1;
    const auto rows = run_bench(options);
    // model, bullet, bullet_native and mujoco, each without and with contact.
    ASSERT_EQ(rows.size(), 2u + (bullet_available() ? 4u : 0u) + (mujoco_available() ? 2u : 0u));
    for (const auto& r : rows) {
        EXPECT_EQ(r.n, 7);
        EXPECT_GE(r.steps, 10);
        EXPECT_GT(r.node_steps_per_second(), 0.0) << r.engine;
    }
    const auto path = std::filesystem::temp_directory_path() / "tramp_bench_test.csv";
    write_bench(path, rows);
    std::ifstream in(path);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "engine,integrator,n,threads,contact,steps,seconds,node_steps_per_second");
    int lines = 0;
    for (std::string l; std::getline(in, l);) ++lines;
    EXPECT_EQ(lines, static_cast<int>(rows.size()));
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace tramp
