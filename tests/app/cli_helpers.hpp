// Shared by the tests that run the `tramp` command line as a child process (cli_test.cpp,
// bad_input_test.cpp): a fresh folder per test, running tramp with captured output, and the
// checks for docs/cli.md's bad-input contract (exit 2, one line on stderr, nothing half-written).
#pragma once

#include "tests/support/process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#ifndef TRAMP_EXE
#error "TRAMP_EXE must name the tramp executable"
#endif

namespace tramp_cli {

namespace fs = std::filesystem;

inline std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

using tramp::test::Outcome;
using tramp::test::read_text;

// A fresh folder per test: DIR/cases holds the tables, DIR/out is where runs write.
class CliTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = folder_.path();
        fs::create_directories(dir_ / "cases");
        out_ = dir_ / "out";
    }

    void tables(const std::string& scenes, const std::string& cases) {
        write(dir_ / "cases" / "scenes.csv", scenes);
        write(dir_ / "cases" / "cases.csv", cases);
    }
    static void write(const fs::path& path, const std::string& text) { ::tramp::test::write_text(path, text); }
    std::string cases_dir() const { return (dir_ / "cases").string(); }
    std::string cases_file(const std::string& name) const { return (dir_ / "cases" / name).string(); }

    // Runs `tramp <args>` with stdout and stderr captured in files of the test folder.
    Outcome tramp(const std::string& args) const {
        return ::tramp::test::run_command(std::string("'") + TRAMP_EXE + "' " + args, dir_);
    }
    // `tramp run` on the test's cases into the test's out folder.
    Outcome run(const std::string& more = "") const {
        return tramp("run --cases '" + cases_dir() + "' --out '" + out_.string() + "' " + more);
    }

    // Nothing half-written: no metrics.csv, no checks.csv and no temp file anywhere under `out`.
    ::testing::AssertionResult out_is_clean(const fs::path& out) const {
        for (const char* name : {"metrics.csv", "checks.csv"})
            if (fs::exists(out / name)) return ::testing::AssertionFailure() << name << " was written in " << out;
        return no_temp_files(out);
    }
    ::testing::AssertionResult out_is_clean() const { return out_is_clean(out_); }
    ::testing::AssertionResult no_temp_files(const fs::path& out) const {
        if (!fs::is_directory(out)) return ::testing::AssertionSuccess();
        for (const auto& entry : fs::recursive_directory_iterator(out))
            if (entry.path().filename().string().find(".tmp-") != std::string::npos)
                return ::testing::AssertionFailure() << "temp file left: " << entry.path();
        return ::testing::AssertionSuccess();
    }
    ::testing::AssertionResult no_temp_files() const { return no_temp_files(out_); }

    ::tramp::test::TempFolder folder_;  // removed with the fixture
    fs::path dir_, out_;
};

// Exit status 2 with exactly one line on stderr containing every piece of `expected`.
inline ::testing::AssertionResult bad_input(const Outcome& o, const std::vector<std::string>& expected) {
    if (o.status != 2) return ::testing::AssertionFailure() << "exit status " << o.status << ", stderr: " << o.err;
    const auto lines = lines_of(o.err);
    if (lines.size() != 1 || o.err.back() != '\n')
        return ::testing::AssertionFailure() << "stderr is not exactly one line: \"" << o.err << "\"";
    for (const auto& piece : expected)
        if (o.err.find(piece) == std::string::npos)
            return ::testing::AssertionFailure() << "stderr lacks \"" << piece << "\": " << o.err;
    return ::testing::AssertionSuccess();
}

// A 3×3 net and a ball 7 m up: 0.05 s of flight, 50 steps, fast enough for a unit test. The ball
// radius is 0.5 m: with the default 2 m the ball's static rest state on a 3×3 net touches the fixed
// border and relaxation runs its whole 2e6-step budget (≈1 s) before giving up with a note.
inline const std::string kScenes = "scene,n\ntiny,3\n";
inline const std::string kCases = "case,scene,ball_radius,duration,engines\ntiny_drop,tiny,0.5,0.05,model;exact\n";

}  // namespace tramp_cli
