// `tramp validate` writes OUT/coverage.csv (docs/cli.md): one row per scene feature in the
// documented order, the cases that have it, the checks that judge the model on them against
// independent code, and why none when none; and cases.csv's `threads` column, bad input when it
// is not a whole number from 1.
#include "cli_helpers.hpp"
#include "validation/coverage_features.hpp"

#include <string>
#include <vector>

namespace {

using namespace tramp_cli;

// Two cases on the 3×3 net: `a` with another gravity, judged by exact; `b` held for 20 ms on two
// threads (its net too small to be split), with only a check against the baseline, which has no
// row for it (MISSING: the validation exits 1, and the file is still written).
const std::string kCoverageCases =
    "case,scene,ball_radius,release_time,gravity,duration,threads,engines\n"
    "a,tiny,0.5,,9.81,0.05,,model;exact\n"
    "b,tiny,0.5,0.02,,0.05,2,model\n";
const std::string kCoverageChecks =
    "case,metric,reference,candidate,tolerance,kind\n"
    "a,rest_sag,exact,model,1e-6,abs\n"
    "b,steps,baseline,model,0,abs\n";

class Coverage : public CliTest {
protected:
    Outcome validate(const std::string& cases) {
        tables(kScenes, cases);
        write(dir_ / "cases" / "checks.csv", kCoverageChecks);
        return tramp("validate --cases '" + cases_dir() + "' --out '" + out_.string() + "'");
    }
};

TEST_F(Coverage, ValidateWritesOneRowPerFeature) {
    const Outcome o = validate(kCoverageCases);
    ASSERT_EQ(o.status, 1) << "b's baseline check is MISSING: " << o.out << o.err;
    const auto lines = lines_of(read_text(out_ / "coverage.csv"));
    ASSERT_EQ(lines.size(), tramp::scene_features().size() + 1);
    EXPECT_EQ(lines[0], "feature,cases,judged_by,reason");
    for (std::size_t i = 0; i < tramp::scene_features().size(); ++i)
        EXPECT_TRUE(lines[i + 1].starts_with(tramp::scene_features()[i].name + ",")) << lines[i + 1];
    auto row = [&](const std::string& feature) {
        for (const auto& l : lines)
            if (l.starts_with(feature + ",")) return l;
        return std::string("no row");
    };
    EXPECT_EQ(row("gravity"), "gravity,a,a/rest_sag/exact/model,");
    EXPECT_EQ(row("n_not_7"), "n_not_7,a;b,a/rest_sag/exact/model,");
    EXPECT_EQ(row("release_time"), "release_time,b,,only checks against baseline");
    EXPECT_EQ(row("two_threads"), "two_threads,,,no case has this feature") << "a 3×3 net runs on one thread";
    EXPECT_TRUE(no_temp_files());
}

TEST_F(Coverage, ThreadsThatAreNotAWholeNumberFromOneAreBadInput) {
    for (const std::string threads : {"0", "1.5"}) {
        SCOPED_TRACE("threads " + threads);
        std::string cases = kCoverageCases;
        cases.replace(cases.find(",2,model"), 3, "," + threads + ",");
        // "b,tiny,0.5,0.02,,0.05," is 22 bytes: the threads cell starts at column 23.
        EXPECT_TRUE(bad_input(validate(cases), {cases_file("cases.csv") + ":3:23:", "'threads'"}));
        EXPECT_TRUE(out_is_clean());
        EXPECT_FALSE(fs::exists(out_ / "coverage.csv"));
    }
}

}  // namespace
