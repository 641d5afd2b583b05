// coverage.csv (tables/coverage_table.hpp) and the rule of who judges an engine in a check
// (tables/engine_judge.hpp): rows read back as written, a file without `engine` holds the model's
// rows, a damaged file is an InputError naming its file, line and column, and only a source of
// another lineage or a stated figure judges an engine.
#include "tables/coverage_table.hpp"

#include "core/input_error.hpp"
#include "tables/case_table.hpp"
#include "tables/engine_judge.hpp"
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
        {"model",
         "n_not_7",
         {"hard_fine", "seed_big"},
         {"seed_big/apex_1/bullet/model", "seed_big/rest_sag/exact/model"},
         {}},
        {"mujoco", "n_not_7", {"seed_big"}, {"seed_big/apex_1/bullet/mujoco", "seed_big/apex_1/converged/mujoco"}, {}},
        {"model", "release_time", {"hard_release"}, {}, {"only checks against baseline/converged"}},
        {"bullet", "fast_path", {}, {}, {std::string(kNotApplicable) + "the row sweep is the model's own"}},
        {"model",
         "two_threads",
         {},
         {},
         {"its checks against mujoco were SKIPPED: too big; the largest n is 300, say", "no case has this feature"}},
    };
    write_coverage(path, rows);
    EXPECT_EQ(read_text(path).substr(0, read_text(path).find('\n')), "engine,feature,cases,judged_by,reason");
    EXPECT_NE(read_text(path).find("\nmodel,n_not_7,hard_fine;seed_big,seed_big/apex_1/bullet/model;"),
              std::string::npos);
    const auto back = read_coverage(path);
    ASSERT_EQ(back.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(back[i].engine, rows[i].engine);
        EXPECT_EQ(back[i].feature, rows[i].feature);
        EXPECT_EQ(back[i].applies(), rows[i].applies());
        EXPECT_EQ(back[i].cases, rows[i].cases);
        EXPECT_EQ(back[i].judged_by, rows[i].judged_by);
        EXPECT_EQ(back[i].reasons, rows[i].reasons);
    }
}

TEST(CoverageTable, AFileWithoutEnginesHoldsTheModelsRows) {
    const TempFolder folder;
    const auto path = folder.path() / "coverage.csv";
    write_text(path, "feature,cases,judged_by,reason\ngravity,a,a/apex_1/exact/model,\n");
    const auto back = read_coverage(path);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].engine, "model");
    EXPECT_EQ(back[0].judged_by, std::vector<std::string>{"a/apex_1/exact/model"});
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
    write_text(path, "engine,feature,cases,judged_by,reason\nbullit,gravity,a,,why\n");
    EXPECT_NE(error_of(path).find(path.string() + ":2:1: column 'engine': 'bullit' is not"), std::string::npos)
        << error_of(path);
    // "bullet,gravity,a," is 17 bytes: the judged_by cell starts at column 18.
    write_text(path, "engine,feature,cases,judged_by,reason\nbullet,gravity,a,a/apex_1/exact/model,\n");
    EXPECT_NE(error_of(path).find(path.string() + ":2:18: column 'judged_by'"), std::string::npos)
        << "a check of the model does not judge bullet: " << error_of(path);
}

TEST(EngineJudge, ExactBulletMujocoAndAStatedFigureJudgeTheModel) {
    EXPECT_EQ(engine_judge("model", "exact", "model"), "exact");
    EXPECT_EQ(engine_judge("model", "bullet", "model"), "bullet");
    EXPECT_EQ(engine_judge("model", "model", "mujoco"), "mujoco") << "the model may be the reference";
    EXPECT_EQ(engine_judge("model", "1", "model"), kStatedJudge);
    EXPECT_EQ(engine_judge("model", "-0.25", "model"), kStatedJudge);
    EXPECT_EQ(engine_judge("model", "0", "model"), kStatedJudge);
}

TEST(EngineJudge, ConvergedBaselineBulletNativeAndChecksWithoutTheModelDoNot) {
    for (const char* reference : {"converged", "baseline", "bullet_native", "model"})
        EXPECT_FALSE(engine_judge("model", reference, "model")) << reference;
    EXPECT_FALSE(engine_judge("model", "model", "bullet_native"));
    EXPECT_FALSE(engine_judge("model", "exact", "bullet")) << "Bullet judged, not the model";
    EXPECT_FALSE(engine_judge("model", "1", "bullet"));
}

// Bullet's and MuJoCo's code is neither the model's nor each other's: the model and the converged
// truth judge them; a study and a figure the engine is the reference of do not.
TEST(EngineJudge, TheModelAndTheTruthJudgeTheDynamicJudges) {
    EXPECT_EQ(engine_judge("bullet", "converged", "bullet"), "converged");
    EXPECT_EQ(engine_judge("bullet", "model", "bullet"), "model");
    EXPECT_EQ(engine_judge("mujoco", "bullet", "mujoco"), "bullet");
    EXPECT_EQ(engine_judge("mujoco", "mujoco", "exact"), "exact");
    EXPECT_EQ(engine_judge("mujoco", "0.5", "mujoco"), kStatedJudge);
    EXPECT_FALSE(engine_judge("bullet", "bullet_native", "bullet"));
    EXPECT_FALSE(engine_judge("bullet", "baseline", "bullet"));
    EXPECT_FALSE(engine_judge("mujoco", "mujoco", "mujoco"));
    EXPECT_FALSE(engine_judge("mujoco", "exact", "model"));
}

TEST(EngineJudge, FromACheckId) {
    EXPECT_EQ(engine_judge_of_id("model", "seed_drop/rest_sag/exact/model"), "exact");
    EXPECT_EQ(engine_judge_of_id("model", "hard_pass/passed_through/1/model"), kStatedJudge);
    EXPECT_EQ(engine_judge_of_id("model", "seed_drop/apex_1/model/bullet"), "bullet");
    EXPECT_EQ(engine_judge_of_id("bullet", "seed_drop/apex_1/model/bullet"), "model");
    EXPECT_FALSE(engine_judge_of_id("model", "seed_drop/apex_1/converged/model"));
    EXPECT_FALSE(engine_judge_of_id("model", "exact/model"));
    EXPECT_FALSE(engine_judge_of_id("model", "model"));
    EXPECT_FALSE(engine_judge_of_id("model", ""));
}

}  // namespace
}  // namespace tramp
