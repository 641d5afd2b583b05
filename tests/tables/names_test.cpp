// Names are identifiers: the case-table loader refuses every case and scene name that is
// not, with file:line:column, and names that differ only in letter case; tables/names.hpp gives the
// same rule to other readers (a report, `tramp merge`) and to generated names (`--random`).
#include "tables/names.hpp"

#include "core/identifier.hpp"
#include "core/input_error.hpp"
#include "tables/case_table.hpp"
#include "tables/output_paths.hpp"
#include "tests/support/test_folder.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using tramp::InputError;

class CaseTableNames : public ::testing::Test {
protected:
    void tables(const std::string& scenes, const std::string& cases) {
        tramp::test::write_text(folder_.path() / "scenes.csv", scenes);
        tramp::test::write_text(folder_.path() / "cases.csv", cases);
    }
    std::string at(const std::string& table, int line, int column) const {
        return (folder_.path() / table).string() + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
    }
    // The loader's message, or "" when it loaded.
    std::string refusal(const std::vector<std::string>& selected = {}) const {
        try {
            tramp::load_cases(folder_.path(), {}, selected);
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    }
    tramp::test::TempFolder folder_;
};

const std::string kScenes = "scene,n\ns,3\n";

std::string cases_with_name(const std::string& name) {
    // Quoted, so a name with a comma or a line break is still one cell.
    std::string quoted = "\"";
    for (const char c : name) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return "case,scene\n" + quoted + "\",s\n";
}

TEST_F(CaseTableNames, EachClassOfBadCaseNameIsRefusedAtItsCell) {
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"../../escape", "it starts with '.'"},
        {"..", "it starts with '.'"},
        {"/abs/path", "'/' at character 1 is not allowed"},
        {"a b\x01"
         "c",
         "a space at character 2 is not allowed"},
        {"a\x01"
         "c",
         "byte 0x01 at character 2"},
        {"a\nb", "byte 0x0A at character 2"},
        {std::string(65, 'x'), "65 characters, at most 64 are allowed"},
        {"CON", "Windows device CON"},
        {"nul", "Windows device NUL"},
        {"Com1", "Windows device COM1"},
        {"lpt1", "Windows device LPT1"},
        {"AUX", "Windows device AUX"},
        {"prn", "Windows device PRN"},
        {"con.txt", "Windows device CON"},
        {"drop.", "it ends with '.'"},
        {"a\\b", "'\\' at character 2"},
        {"caf\xC3\xA9", "byte 0xC3 at character 4"},
    };
    for (const auto& [name, why] : bad) {
        SCOPED_TRACE(name);
        tables(kScenes, cases_with_name(name));
        const std::string message = refusal();
        EXPECT_TRUE(message.starts_with(at("cases.csv", 2, 1) + "case '")) << message;
        const auto reason = message.find("is not a valid name: ");
        EXPECT_NE(reason, std::string::npos) << message;
        EXPECT_NE(message.find(why, reason), std::string::npos) << message;
        EXPECT_EQ(message.find_first_of("\r\n"), std::string::npos) << message;
    }
}

TEST_F(CaseTableNames, EmptyCaseNameIsARequiredCell) {
    tables(kScenes, "case,scene\n\"\",s\n");
    EXPECT_EQ(refusal(), at("cases.csv", 2, 1) + "column 'case' is required");
}

TEST_F(CaseTableNames, LongestNameAndEveryAllowedCharacterLoad) {
    const std::string longest = "Az09_-." + std::string(57, 'n');
    ASSERT_EQ(longest.size(), tramp::kIdentifierMaxLength);
    tables("scene,n\nNet-2.b_x,3\n", "case,scene\n" + longest + ",Net-2.b_x\n");
    EXPECT_EQ(refusal(), "");
    EXPECT_EQ(tramp::load_cases(folder_.path()).cases.at(0).name, longest);
}

TEST_F(CaseTableNames, BadNamesAreRefusedEvenInRowsNotSelected) {
    tables(kScenes, "case,scene\na,s\n../x,s\n");
    EXPECT_TRUE(refusal({"a"}).starts_with(at("cases.csv", 3, 1) + "case '../x' is not a valid name"))
        << refusal({"a"});
}

TEST_F(CaseTableNames, CaseNamesAreUniqueIgnoringLetterCase) {
    tables(kScenes, "case,scene\nseed_drop,s\nb,s\nSeed_Drop,s\n");
    EXPECT_EQ(refusal(),
              at("cases.csv", 4, 1) + "case 'Seed_Drop' differs from case 'seed_drop' (at 2:1) only in letter case");
    tables(kScenes, "case,scene\nseed_drop,s\nseed_drop,s\n");
    EXPECT_EQ(refusal(), at("cases.csv", 3, 1) + "duplicate case 'seed_drop' (first at 2:1)");
}

TEST_F(CaseTableNames, CaseNamesMustNotBeTheNamesAtTheTopOfOut) {
    for (const std::string name : {"metrics.csv", "cases", "Converged", "report.html", "checks.csv", "run_info.csv"}) {
        SCOPED_TRACE(name);
        tables(kScenes, cases_with_name(name));
        EXPECT_TRUE(
            refusal().starts_with(at("cases.csv", 2, 1) + "case '" + name + "' is not a valid name: tramp writes"))
            << refusal();
    }
}

TEST_F(CaseTableNames, EachClassOfBadSceneNameIsRefusedAtItsCell) {
    for (const std::string& name :
         std::vector<std::string>{"../net", "/abs", "NUL", ".hidden", "a b", std::string(65, 's')}) {
        SCOPED_TRACE(name);
        tables("scene,n\n\"" + name + "\",3\n", "case,scene\na,s\n");
        const std::string message = refusal();
        EXPECT_TRUE(message.starts_with(at("scenes.csv", 2, 1) + "scene '")) << message;
        EXPECT_NE(message.find("is not a valid name: "), std::string::npos) << message;
    }
}

TEST_F(CaseTableNames, SceneRowsShareTheirNameButNamesDifferingOnlyInCaseAreRefused) {
    tables("scene,n\ns,3\ns,4\n", "case,scene\na,s\n");
    EXPECT_EQ(refusal(), "") << "a scene of two trampolines";
    tables("scene,n\ns,3\nt,3\nS,4\n", "case,scene\na,s\n");
    EXPECT_EQ(refusal(), at("scenes.csv", 4, 1) + "scene 'S' differs from scene 's' (at 2:1) only in letter case");
}

TEST_F(CaseTableNames, AnEngineIsListedOncePerCase) {
    tables(kScenes, "case,scene,engines\na,s,model;exact;model\n");
    EXPECT_EQ(refusal(), at("cases.csv", 2, 5) + "case 'a': engine 'model' is listed twice");
    // A path as an engine is no engine at all.
    tables(kScenes, "case,scene,engines\na,s,model;../../x\n");
    EXPECT_NE(refusal().find("unknown engine '../../x'"), std::string::npos) << refusal();
}

TEST(Names, KnownEnginesAreIdentifiers) {
    for (const auto& engine : tramp::known_engines()) {
        EXPECT_EQ(tramp::identifier_problem(engine), std::nullopt) << engine;
        EXPECT_FALSE(tramp::is_reserved_output_name(engine)) << engine;
    }
}

TEST(Names, RequireNameOnACellNamesFileLineAndColumn) {
    const tramp::csv::Cell cell{"../x", 7, 12};
    try {
        tramp::require_name(cell, "merge/a/metrics.csv", "case");
        FAIL() << "accepted '../x'";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "merge/a/metrics.csv:7:12: case '../x' is not a valid name: it starts with '.'");
    }
    EXPECT_NO_THROW(tramp::require_name(tramp::csv::Cell{"seed_drop", 2, 1}, "metrics.csv", "case"));
}

// For `--random`: a generated name is held to the same rule, the message leading with the generator.
TEST(Names, RequireNameOnAGeneratedName) {
    try {
        tramp::require_name("drop 1", "case", "--random");
        FAIL() << "accepted 'drop 1'";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).substr(0, 58), "--random: case 'drop 1' is not a valid name: a space at ch");
    }
    EXPECT_THROW(tramp::require_name("COM1.csv", "case", "--random"), InputError);
    EXPECT_NO_THROW(tramp::require_name("random_0001", "case", "--random"));
}

// For `tramp merge`: the case names of several output folders, unique across all of them.
TEST(Names, UniqueNamesAcrossFilesNamesTheFirstFile) {
    tramp::UniqueNames names("case");
    names.add({"drop", 2, 1}, "a/metrics.csv");
    names.add({"rest", 3, 1}, "a/metrics.csv");
    try {
        names.add({"DROP", 5, 1}, "b/metrics.csv");
        FAIL() << "accepted 'DROP' after 'drop'";
    } catch (const InputError& e) {
        EXPECT_STREQ(
            e.what(),
            "b/metrics.csv:5:1: case 'DROP' differs from case 'drop' (at a/metrics.csv:2:1) only in letter case");
    }
    EXPECT_THROW(names.add({"rest", 9, 1}, "a/metrics.csv"), InputError);
    tramp::UniqueNames repeats("scene", true);
    repeats.add({"s", 2, 1}, "scenes.csv");
    EXPECT_NO_THROW(repeats.add({"s", 3, 1}, "scenes.csv"));
    EXPECT_THROW(repeats.add({"S", 4, 1}, "scenes.csv"), InputError);
}

}  // namespace
