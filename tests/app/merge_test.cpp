// `tramp merge` (docs/cli.md), run as a child process: three shards of a validation merge into
// exactly the unsharded run, junit.xml included, and folders that do not belong together are
// refused with one line naming them and what differs, nothing written.
#include "cli_helpers.hpp"
#include "runs/metrics.hpp"
#include "tests/support/junit_reader.hpp"

#include <algorithm>
#include <map>
#include <regex>

namespace {

using namespace tramp_cli;

// Four drops on a 5×5 net, a second of flight and a bounce each (1.3 s for the whole validation
// and its converged truths on 2 cores): every status a check can have — PASS; FAIL (a tolerance of
// 1e-12 no discretised run meets); UNPREDICTABLE (an apex_3 no converged run has); MISSING
// because the job failed (drop_d's dt is above the stability estimate, a failure at start).
const std::string kMergeScenes = "scene,n\nsmall,5\n";
const std::string kMergeCases =
    "case,scene,ball_radius,ball_z,dt,duration,engines\n"
    "drop_a,small,0.8,2,,1.2,model;exact\n"
    "drop_b,small,0.8,2.5,,1.6,model;exact\n"
    "drop_c,small,0.9,2,,1.2,model;exact\n"
    "drop_d,small,0.8,2,0.02,1.2,model\n";
const std::string kMergeChecks =
    "case,metric,reference,candidate,tolerance,kind\n"
    "drop_a,rest_sag,exact,model,1e-6,abs\n"
    "drop_c,apex_3,converged,model,0.05,rel\n"
    "drop_a,apex_1,converged,model,0.05,rel\n"
    "drop_b,apex_1,converged,model,1e-12,rel\n"
    "drop_b,touch_1,converged,model,1e-12,abs\n"
    "drop_c,contact_duration_1,converged,model,0.05,rel\n"
    "drop_d,apex_1,converged,model,0.05,rel\n";

// The file's lines, the machine costs' values masked (no two runs measure the same; metrics.csv
// rows are case,engine,metric,value).
std::vector<std::string> rows_of(const fs::path& path) {
    auto lines = lines_of(read_text(path));
    for (auto& l : lines) {
        const auto value = l.rfind(',');
        const auto metric = value == std::string::npos ? value : l.rfind(',', value - 1);
        if (metric != std::string::npos && tramp::is_machine_cost(l.substr(metric + 1, value - metric - 1)))
            l = l.substr(0, value) + ",#";
    }
    return lines;
}

// Every file under the case folders and cases/, by path relative to `out`, with its bytes.
std::map<std::string, std::string> case_files(const fs::path& out) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(out)) {
        const std::string relative = entry.path().lexically_relative(out).string();
        if (!entry.is_regular_file() || relative.find('/') == std::string::npos || relative.starts_with("converged/"))
            continue;
        files[relative] = read_text(entry.path());
    }
    return files;
}

int count_status(const fs::path& checks, const std::string& status) {
    int n = 0;
    for (const auto& line : lines_of(read_text(checks))) n += line.find("," + status + ",") != std::string::npos;
    return n;
}

class Merge : public CliTest {
protected:
    void SetUp() override {
        CliTest::SetUp();
        tables(kMergeScenes, kMergeCases);
        write(dir_ / "cases" / "checks.csv", kMergeChecks);
    }
    Outcome validate(const fs::path& out, const std::string& more = "") const {
        return tramp("validate -j 2 --cases '" + cases_dir() + "' --out '" + out.string() + "' " + more);
    }
    Outcome merge(const std::vector<fs::path>& inputs, const fs::path& out) const {
        std::string args = "merge";
        for (const auto& in : inputs) args += " '" + in.string() + "'";
        return tramp(args + " --out '" + out.string() + "'");
    }
    // A cheap `tramp run` of one tiny case (cli_helpers.hpp's 3×3 drop) into `out`.
    Outcome run_tiny(const fs::path& out, const std::string& case_name, const std::string& more = "") const {
        return tramp("run --cases '" + (dir_ / "tiny").string() + "' --case " + case_name + " --out '" + out.string() +
                     "' " + more);
    }
    void tiny_tables() const {
        write(dir_ / "tiny" / "scenes.csv", kScenes);
        write(dir_ / "tiny" / "cases.csv",
              "case,scene,ball_radius,duration,engines\n"
              "tiny_drop,tiny,0.5,0.05,model\ntiny_drop_2,tiny,0.5,0.04,model\n");
    }
    // Exit 2, one line naming every piece, and no merged output at all.
    ::testing::AssertionResult refused(const Outcome& o, const std::vector<std::string>& pieces) const {
        if (auto r = bad_input(o, pieces); !r) return r;
        if (fs::exists(dir_ / "merged")) return ::testing::AssertionFailure() << "merge wrote " << dir_ / "merged";
        return ::testing::AssertionSuccess();
    }
    void replace_in(const fs::path& file, const std::string& from, const std::string& to) const {
        std::string text = read_text(file);
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from << " not in " << file;
        write(file, text.replace(at, from.size(), to));
    }
};

TEST_F(Merge, ThreeShardsMergeToTheUnshardedRun) {
    const fs::path whole = dir_ / "whole", merged = dir_ / "merged";
    const Outcome all = validate(whole);
    ASSERT_EQ(all.status, 1) << "a FAIL, an UNPREDICTABLE and a failed job: " << all.out << all.err;
    std::vector<fs::path> shards;
    for (int k = 1; k <= 3; ++k) {
        shards.push_back(dir_ / ("shard" + std::to_string(k)));
        const Outcome o = validate(shards.back(), "--shard " + std::to_string(k) + "/3");
        ASSERT_NE(o.status, 2) << o.err;
    }
    const Outcome o = merge(shards, merged);
    ASSERT_EQ(o.status, 0) << o.out << o.err;
    EXPECT_NE(o.out.find("merged 3 folder(s) into"), std::string::npos) << o.out;

    // Row for row in the same order, so checks.csv (and junit.xml, made of it) is the same file.
    for (const char* table : {"metrics.csv", "checks.csv", "failures.csv", "truth.csv", "diagnosis.csv"})
        EXPECT_EQ(rows_of(merged / table), rows_of(whole / table)) << table;
    EXPECT_NE(read_text(merged / "diagnosis.csv").find("\ndrop_b,"), std::string::npos)
        << "the failing case's diagnosis, from its shard";
    EXPECT_EQ(read_text(merged / "checks.csv"), read_text(whole / "checks.csv"));
    EXPECT_EQ(read_text(merged / "junit.xml"), read_text(whole / "junit.xml"));
    EXPECT_EQ(read_text(merged / "coverage.csv"), read_text(whole / "coverage.csv"));
    EXPECT_NE(read_text(merged / "coverage.csv")
                  .find("\nmodel,n_not_7,drop_a;drop_b;drop_c;drop_d,drop_a/rest_sag/exact/model,\n"),
              std::string::npos)
        << "the shards' cases and checks united";
    const auto files = case_files(merged);
    EXPECT_EQ(files, case_files(whole)) << "trajectories and case tables";
    EXPECT_TRUE(files.count("drop_a/model/ball.csv") && files.count("drop_c/model/snapshots.csv") &&
                files.count("cases/checks.csv"));

    // junit.xml by a real parser: one testcase per check; failures the FAILs and errors the
    // MISSING checks of a failed job (drop_d's), skipped the UNPREDICTABLE ones.
    const tramp::test::JunitDocument doc(read_text(merged / "junit.xml"));
    ASSERT_TRUE(doc.ok()) << doc.error();
    const fs::path checks = merged / "checks.csv";
    EXPECT_EQ(doc.number("count(//testcase)"), static_cast<double>(lines_of(read_text(checks)).size() - 1));
    EXPECT_EQ(doc.number("count(//testsuite)"), 4);
    EXPECT_EQ(doc.number("count(//failure)"), count_status(checks, "FAIL"));
    EXPECT_EQ(doc.number("count(//error)"), count_status(checks, "MISSING"));
    EXPECT_EQ(doc.number("count(//skipped)"), count_status(checks, "UNPREDICTABLE"));
    EXPECT_GE(count_status(checks, "FAIL"), 1);
    EXPECT_GE(count_status(checks, "PASS"), 1);

    const std::string info = read_text(merged / "run_info.csv");
    EXPECT_NE(info.find("command,tramp merge "), std::string::npos) << info;
    EXPECT_NE(info.find("--shard 2/3"), std::string::npos) << "the merged commands: " << info;
    EXPECT_TRUE(no_temp_files(merged));
    // A merged folder is a run's folder: the report renders from it.
    const Outcome report = tramp("report --out '" + merged.string() + "'");
    EXPECT_EQ(report.status, 0) << report.err;
}

// coverage.csv, like every table of a validation, is in every folder merged or in none.
TEST_F(Merge, RefusesAShardWithoutCoverage) {
    const fs::path a = dir_ / "a", b = dir_ / "b";
    ASSERT_NE(validate(a, "--shard 1/2").status, 2);
    ASSERT_NE(validate(b, "--shard 2/2").status, 2);
    fs::remove(b / "coverage.csv");
    EXPECT_TRUE(refused(merge({a, b}, dir_ / "merged"), {"has coverage.csv and", a.string(), b.string(), "has none"}));
}

TEST_F(Merge, RunInfoRecordsTheTablesAndTheOverridesAsTheyAct) {
    tiny_tables();
    const Outcome o = run_tiny(out_, "tiny_drop", "--set ball_z=6 --set duration=0.05 --set ball_z=7");
    ASSERT_EQ(o.status, 0) << o.err;
    const std::string info = read_text(out_ / "run_info.csv");
    EXPECT_NE(info.find("\noverrides,ball_z=7;duration=0.05\n"), std::string::npos) << info;
    EXPECT_TRUE(std::regex_search(info, std::regex("\ncase_tables,[0-9a-f]{16}\n"))) << info;
}

TEST_F(Merge, DisjointRunsMerge) {
    tiny_tables();
    ASSERT_EQ(run_tiny(dir_ / "a", "tiny_drop").status, 0);
    ASSERT_EQ(run_tiny(dir_ / "b", "tiny_drop_2").status, 0);
    const Outcome o = merge({dir_ / "a", dir_ / "b"}, dir_ / "merged");
    ASSERT_EQ(o.status, 0) << o.err;
    const std::string metrics = read_text(dir_ / "merged" / "metrics.csv");
    EXPECT_NE(metrics.find("tiny_drop,model,steps,50"), std::string::npos) << metrics;
    EXPECT_NE(metrics.find("tiny_drop_2,model,steps,40"), std::string::npos) << metrics;
    EXPECT_TRUE(fs::exists(dir_ / "merged" / "tiny_drop_2" / "model" / "ball.csv"));
    EXPECT_FALSE(fs::exists(dir_ / "merged" / "junit.xml")) << "no checks, no junit.xml";
}

TEST_F(Merge, RefusesACasePresentTwice) {
    tiny_tables();
    ASSERT_EQ(run_tiny(dir_ / "a", "tiny_drop").status, 0);
    ASSERT_EQ(run_tiny(dir_ / "b", "tiny_drop").status, 0);
    EXPECT_TRUE(refused(merge({dir_ / "a", dir_ / "b"}, dir_ / "merged"),
                        {"case 'tiny_drop' is in both", (dir_ / "a").string(), (dir_ / "b").string()}));
}

TEST_F(Merge, RefusesDifferentOverrides) {
    tiny_tables();
    ASSERT_EQ(run_tiny(dir_ / "a", "tiny_drop").status, 0);
    ASSERT_EQ(run_tiny(dir_ / "b", "tiny_drop_2", "--set ball_z=6").status, 0);
    EXPECT_TRUE(
        refused(merge({dir_ / "a", dir_ / "b"}, dir_ / "merged"),
                {"differ in overrides", "'' against 'ball_z=6'", (dir_ / "a").string(), (dir_ / "b").string()}));
}

TEST_F(Merge, RefusesDifferentCaseTables) {
    tiny_tables();
    ASSERT_EQ(run_tiny(dir_ / "a", "tiny_drop").status, 0);
    replace_in(dir_ / "tiny" / "cases.csv", "tiny_drop_2,tiny,0.5,0.04", "tiny_drop_2,tiny,0.5,0.03");
    ASSERT_EQ(run_tiny(dir_ / "b", "tiny_drop_2").status, 0);
    EXPECT_TRUE(refused(merge({dir_ / "a", dir_ / "b"}, dir_ / "merged"), {"differ in case_tables"}));
}

TEST_F(Merge, RefusesAnotherCommitOrEngineVersion) {
    tiny_tables();
    ASSERT_EQ(run_tiny(dir_ / "a", "tiny_drop").status, 0);
    ASSERT_EQ(run_tiny(dir_ / "b", "tiny_drop_2").status, 0);
    // What another build would have written.
    const std::string original = read_text(dir_ / "b" / "run_info.csv");
    const std::string commit = lines_of(original)[3];
    ASSERT_TRUE(commit.starts_with("git_commit,")) << original;
    replace_in(dir_ / "b" / "run_info.csv", commit, "git_commit,0123456789ab");
    EXPECT_TRUE(refused(merge({dir_ / "a", dir_ / "b"}, dir_ / "merged"), {"differ in git_commit", "'0123456789ab'"}));
    write(dir_ / "b" / "run_info.csv", original);
    const std::string bullet = lines_of(original)[4];
    ASSERT_TRUE(bullet.starts_with("bullet_version,")) << original;
    replace_in(dir_ / "b" / "run_info.csv", bullet, "bullet_version,Bullet 3.25 (float64)");
    EXPECT_TRUE(refused(merge({dir_ / "a", dir_ / "b"}, dir_ / "merged"), {"differ in bullet_version", "3.25"}));
}

TEST_F(Merge, RefusesWhatIsNotARunOrAMixOfRunAndValidate) {
    tiny_tables();
    ASSERT_EQ(run_tiny(dir_ / "a", "tiny_drop").status, 0);
    fs::create_directories(dir_ / "empty");
    EXPECT_TRUE(refused(merge({dir_ / "a", dir_ / "empty"}, dir_ / "merged"), {"has no run_info.csv", "empty"}));
    EXPECT_TRUE(refused(merge({dir_ / "a", dir_ / "nowhere"}, dir_ / "merged"), {"is not a folder", "nowhere"}));
    // A validate folder beside a run folder: the merge would hold checks of some cases only.
    write(dir_ / "tiny" / "checks.csv",
          "case,metric,reference,candidate,tolerance,kind\ntiny_drop_2,steps,40,model,0,abs\n");
    ASSERT_EQ(run_tiny(dir_ / "a", "tiny_drop").status, 0);  // the same tables as b
    ASSERT_EQ(tramp("validate --cases '" + (dir_ / "tiny").string() + "' --out '" + (dir_ / "b").string() + "'").status,
              0);
    EXPECT_TRUE(refused(merge({dir_ / "a", dir_ / "b"}, dir_ / "merged"), {"has checks.csv and", "has none"}));
}

TEST_F(Merge, RefusesAChecksTableItCannotReport) {
    tiny_tables();
    write(dir_ / "tiny" / "checks.csv",
          "case,metric,reference,candidate,tolerance,kind\n"
          "tiny_drop,steps,50,model,0,abs\ntiny_drop_2,steps,40,model,0,abs\n");
    const std::string validate = "validate --cases '" + (dir_ / "tiny").string() + "' --out '";
    ASSERT_EQ(tramp(validate + (dir_ / "a").string() + "' --shard 1/2").status, 0);
    ASSERT_EQ(tramp(validate + (dir_ / "b").string() + "' --shard 2/2").status, 0);
    replace_in(dir_ / "b" / "checks.csv", ",PASS,", ",PASSED,");
    EXPECT_TRUE(
        refused(merge({dir_ / "a", dir_ / "b"}, dir_ / "merged"),
                {(dir_ / "b" / "checks.csv").string() + ":2:", "column 'status': 'PASSED' is not a check status"}));
}

TEST_F(Merge, RefusesToMergeIntoOneOfItsFolders) {
    tiny_tables();
    ASSERT_EQ(run_tiny(dir_ / "a", "tiny_drop").status, 0);
    ASSERT_EQ(run_tiny(dir_ / "b", "tiny_drop_2").status, 0);
    const std::string before = read_text(dir_ / "a" / "metrics.csv");
    EXPECT_TRUE(bad_input(merge({dir_ / "a", dir_ / "b"}, dir_ / "a" / "."), {"is one of the folders merged"}));
    EXPECT_EQ(read_text(dir_ / "a" / "metrics.csv"), before);
}

TEST_F(Merge, NeedsAFolder) { EXPECT_TRUE(bad_input(tramp("merge --out x"), {"dirs"})); }

}  // namespace
