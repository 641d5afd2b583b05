// coverage.csv (tables/coverage_table.hpp) and the rule of who judges the model in a check
// (tables/model_judge.hpp): rows read back as written, a damaged file is an InputError naming its
// file, line and column, and only exact, bullet, mujoco and a stated figure judge the model.
#include "tables/coverage_table.hpp"

#include "core/input_error.hpp"
#include "tables/case_table.hpp"
#include "tables/model_judge.hpp"
#include "tests/support/test_folder.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

using test::read_text;
using test::TempFolder;
using test::write_text;

std::string error_of(const std::filesystem::path& path) {
    try {
        read_coverage(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(CoverageTable, RowsReadBackAsWritten) {
    const TempFolder folder;
    const auto path = folder.path() / "coverage.csv";
    // A reason may hold ';' and ',' (a SKIPPED engine's reason does): only " | " separates reasons.
    const std::vector<CoverageRow> rows = {
        {"n_not_7", {"hard_fine", "seed_big"}, {"seed_big/apex_1/bullet/model", "seed_big/rest_sag/exact/model"}, {}},
        {"release_time", {"hard_release"}, {}, {"only checks against baseline/converged"}},
        {"two_threads",
         {},
         {},
         {"its checks against mujoco were SKIPPED: too big; the largest n is 300, say", "no case has this feature"}},
    };
    write_coverage(path, rows);
    EXPECT_EQ(read_text(path).substr(0, read_text(path).find('\n')), "feature,cases,judged_by,reason");
    EXPECT_NE(read_text(path).find("\nn_not_7,hard_fine;seed_big,seed_big/apex_1/bullet/model;"), std::string::npos);
    const auto back = read_coverage(path);
    ASSERT_EQ(back.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(back[i].feature, rows[i].feature);
        EXPECT_EQ(back[i].cases, rows[i].cases);
        EXPECT_EQ(back[i].judged_by, rows[i].judged_by);
        EXPECT_EQ(back[i].reasons, rows[i].reasons);
    }
}

TEST(CoverageTable, ADamagedFileNamesItsCell) {
    const TempFolder folder;
    const auto path = folder.path() / "coverage.csv";
    write_text(path, "feature,cases,reason\ngravity,a,\n");
    EXPECT_EQ(error_of(path), path.string() + ":1: missing column 'judged_by'");
    // "gravity,a;../b," is 15 bytes: the judged_by cell starts at column 16, the cases cell at 9.
    write_text(path, "feature,cases,judged_by,reason\ngravity,a;../b,,why\n");
    EXPECT_NE(error_of(path).find(path.string() + ":2:9: column 'cases': '../b' is not a valid case name"),
              std::string::npos)
        << error_of(path);
    write_text(path, "feature,cases,judged_by,reason\ngravity,a,a/apex_1/converged/model,\n");
    EXPECT_NE(error_of(path).find(path.string() + ":2:11: column 'judged_by': 'a/apex_1/converged/model' is not"),
              std::string::npos)
        << error_of(path);
    write_text(path, "feature,cases,judged_by,reason\n,a,,why\n");
    EXPECT_NE(error_of(path).find(path.string() + ":2:1: "), std::string::npos) << error_of(path);
}

TEST(ModelJudge, ExactBulletMujocoIndependentAndAStatedFigureJudgeTheModel) {
    EXPECT_EQ(model_judge("exact", "model"), "exact");
    EXPECT_EQ(model_judge("independent", "model"), "independent") << "a twin of a check against converged";
    EXPECT_EQ(model_judge("bullet", "model"), "bullet");
    EXPECT_EQ(model_judge("model", "mujoco"), "mujoco") << "the model may be the reference";
    EXPECT_EQ(model_judge("1", "model"), kStatedJudge);
    EXPECT_EQ(model_judge("-0.25", "model"), kStatedJudge);
    EXPECT_EQ(model_judge("0", "model"), kStatedJudge);
}

TEST(ModelJudge, ConvergedBaselineBulletNativeAndChecksWithoutTheModelDoNot) {
    for (const char* reference : {"converged", "baseline", "bullet_native", "model"})
        EXPECT_FALSE(model_judge(reference, "model")) << reference;
    EXPECT_FALSE(model_judge("model", "bullet_native"));
    EXPECT_FALSE(model_judge("exact", "bullet")) << "Bullet judged, not the model";
    EXPECT_FALSE(model_judge("1", "bullet"));
}

TEST(ModelJudge, FromACheckId) {
    EXPECT_EQ(model_judge_of_id("seed_drop/rest_sag/exact/model"), "exact");
    EXPECT_EQ(model_judge_of_id("hard_pass/passed_through/1/model"), kStatedJudge);
    EXPECT_EQ(model_judge_of_id("seed_drop/apex_1/model/bullet"), "bullet");
    EXPECT_FALSE(model_judge_of_id("seed_drop/apex_1/converged/model"));
    EXPECT_FALSE(model_judge_of_id("exact/model"));
    EXPECT_FALSE(model_judge_of_id("model"));
    EXPECT_FALSE(model_judge_of_id(""));
}

}  // namespace
}  // namespace tramp
