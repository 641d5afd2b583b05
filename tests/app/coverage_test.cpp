// `tramp validate` writes OUT/coverage.csv (docs/cli.md): per scene feature in the documented
// order a row per covered engine, the cases that have it, the checks that judge the engine on them
// against another lineage, and why none when none; and cases.csv's `threads` column, bad input when it
// is not a whole number from 1.
#include "cli_helpers.hpp"
#include "validation/coverage_features.hpp"

#include <string>
#include <vector>

namespace {

using namespace tramp_cli;

// Two cases on the 3×3 net: `a` with another gravity, judged by exact and its twin against
// independent; `b` held for 20 ms on two threads (its net too small to be split), with only a check
// against the baseline, which has no row for it (MISSING: the validation exits 1, and the file is
// still written).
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
    const std::size_t engines = tramp::covered_engines().size();
    ASSERT_EQ(lines.size(), tramp::scene_features().size() * engines + 1);
    EXPECT_EQ(lines[0], "engine,feature,cases,judged_by,reason");
    for (std::size_t i = 0; i < tramp::scene_features().size() * engines; ++i)
        EXPECT_TRUE(lines[i + 1].starts_with(std::string(tramp::covered_engines()[i % engines]->name) + "," +
                                             tramp::scene_features()[i / engines].name + ","))
            << lines[i + 1];
    auto row = [&](const std::string& engine_and_feature) {
        for (const auto& l : lines)
            if (l.starts_with(engine_and_feature + ",")) return l;
        return std::string("no row");
    };
    // The check against exact and its twin against independent, made by rule, judge the model.
    EXPECT_EQ(row("model,gravity"), "model,gravity,a,a/rest_sag/exact/model;a/rest_sag/independent/model,");
    EXPECT_EQ(row("model,n_not_7"), "model,n_not_7,a;b,a/rest_sag/exact/model;a/rest_sag/independent/model,");
    EXPECT_EQ(row("model,release_time"), "model,release_time,b,,only checks against baseline");
    EXPECT_EQ(row("model,two_threads"), "model,two_threads,,,no case has this feature")
        << "a 3×3 net runs on one thread";
    EXPECT_EQ(row("bullet,gravity"), "bullet,gravity,a,,bullet does not run its cases");
    EXPECT_TRUE(row("bullet,two_threads").starts_with("bullet,two_threads,,,does not apply: "))
        << row("bullet,two_threads");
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
