// Case tables (docs/tables.md): defaults, scenes of several trampolines, --set overrides, case selection
// and every class of bad input with the exact file:line:column it must name.
#include "tables/case_table.hpp"

#include "core/input_error.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using tramp::CaseLibrary;
using tramp::InputError;
using tramp::Override;

// Every column of docs/tables.md, in the order of the spec's tables.
const std::vector<std::string> kSceneColumns = {
    "scene", "n", "spacing", "node_mass", "stiffness", "damping", "rest_length", "theta_x", "x", "y", "z"};
const std::vector<std::string> kCaseColumns = {
    "case",    "scene",   "ball_mass",    "ball_radius",       "ball_x",   "ball_y", "ball_z",   "ball_vx",
    "ball_vy", "ball_vz", "release_time", "contact_stiffness", "gravity",  "dt",     "duration", "integrator",
    "engines", "tags",    "description",  "threads",           "tolerance"};

std::string join(const std::vector<std::string>& fields) {
    std::string line;
    for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + fields[i];
    return line + "\n";
}

// A fresh folder per test, removed afterwards; tables are written into it by name.
class CaseTableTest : public ::testing::Test {
protected:
    void SetUp() override {
        static std::atomic<int> counter{0};
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
            ("tramp-case-table-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
    }

    void write(const std::string& name, const std::string& text) {
        std::ofstream out(dir_ / name, std::ios::binary);
        out << text;
        ASSERT_TRUE(out.good()) << "cannot write " << (dir_ / name);
    }
    // The name the loader uses in its messages: the path as given, folder / file.
    std::string file(const std::string& name) const { return (dir_ / name).string(); }
    // Both tables at once; the common case for error tests, where only one of them is wrong.
    void tables(const std::string& scenes, const std::string& cases) {
        write("scenes.csv", scenes);
        write("cases.csv", cases);
    }

    CaseLibrary load(const std::vector<Override>& overrides = {}, const std::vector<std::string>& selected = {}) {
        return tramp::load_cases(dir_, overrides, selected);
    }

    // Loads and expects an error whose one-line message starts with `prefix` and contains `what`.
    // Table errors may surface as InputError or as the CSV reader's error (both runtime_error).
    ::testing::AssertionResult fails(const std::string& prefix, const std::string& what,
                                     const std::vector<Override>& overrides = {},
                                     const std::vector<std::string>& selected = {}) {
        try {
            load(overrides, selected);
        } catch (const std::runtime_error& e) {
            const std::string message = e.what();
            if (!message.starts_with(prefix))
                return ::testing::AssertionFailure() << "message does not start with \"" << prefix << "\": " << message;
            if (message.find(what) == std::string::npos)
                return ::testing::AssertionFailure() << "message lacks \"" << what << "\": " << message;
            if (message.find_first_of("\r\n") != std::string::npos)
                return ::testing::AssertionFailure() << "message spans lines: " << message;
            return ::testing::AssertionSuccess() << message;
        }
        return ::testing::AssertionFailure() << "loaded without error";
    }
    // "<folder>/<name>:<line>:<column>:" — the location prefix of a message about a cell.
    std::string at(const std::string& name, int line, int column) const {
        return file(name) + ":" + std::to_string(line) + ":" + std::to_string(column) + ":";
    }

    fs::path dir_;
};

// Minimal valid tables: one 3×3 scene, one case on it.
const std::string kScenes = "scene,n\ns,3\n";
const std::string kCases = "case,scene\na,s\n";

// ------------------------------------------------------------------------------------------------
// Defaults and structure

class CaseTableDefaults : public CaseTableTest {};

// Every column present and every non-key cell empty: each must take exactly the default of docs/tables.md.
// Exact comparisons: the defaults are decimal literals parsed by from_chars, which rounds exactly
// like the compiler does for the same literal.
TEST_F(CaseTableDefaults, EmptyCellsTakeTheSpecDefaults) {
    std::vector<std::string> scene_row(kSceneColumns.size(), "");
    scene_row[0] = "s";
    std::vector<std::string> case_row(kCaseColumns.size(), "");
    case_row[0] = "a";
    case_row[1] = "s";
    tables(join(kSceneColumns) + join(scene_row), join(kCaseColumns) + join(case_row));

    const CaseLibrary library = load();
    ASSERT_EQ(library.cases.size(), 1u);
    const tramp::CaseSpec& c = library.cases[0];
    EXPECT_EQ(c.name, "a");
    EXPECT_EQ(c.scene_name, "s");
    ASSERT_EQ(c.scene.trampolines.size(), 1u);
    const tramp::TrampolineSpec& t = c.scene.trampolines[0];
    EXPECT_EQ(t.n, 7);
    EXPECT_EQ(t.spacing, 1.0);
    EXPECT_EQ(t.node_mass, 0.1);
    EXPECT_EQ(t.stiffness, 500.0);
    EXPECT_EQ(t.damping, 10.0);
    EXPECT_EQ(t.rest_length, 0.0);
    EXPECT_EQ(t.theta_x, 0.0);
    EXPECT_EQ(t.translation, tramp::Vec3(0, 0, 0));

    ASSERT_TRUE(c.scene.ball.has_value()) << "ball_mass defaults to 1 kg, so the case has a ball";
    const tramp::BallSpec& b = *c.scene.ball;
    EXPECT_EQ(b.mass, 1.0);
    EXPECT_EQ(b.radius, 2.0);
    EXPECT_EQ(b.position, tramp::Vec3(0, 0, 7));
    EXPECT_EQ(b.velocity, tramp::Vec3(0, 0, 0));
    EXPECT_EQ(b.release_time, 0.0);
    EXPECT_EQ(b.contact_stiffness, 1e5);
    EXPECT_EQ(c.scene.gravity, 9.8);
    EXPECT_EQ(c.run.dt, 0.001);
    EXPECT_EQ(c.run.duration, 3.0);
    EXPECT_EQ(c.run.integrator, "symplectic_euler");
    EXPECT_EQ(c.run.threads, 1);
    EXPECT_EQ(c.engines, std::vector<std::string>{"model"});
    EXPECT_TRUE(c.tags.empty());
    EXPECT_EQ(c.description, "");
}

// Columns left out entirely take the same defaults as empty cells.
TEST_F(CaseTableDefaults, AbsentColumnsTakeTheSpecDefaults) {
    tables("scene\ns\n", kCases);
    const CaseLibrary library = load();
    ASSERT_EQ(library.cases.size(), 1u);
    const tramp::CaseSpec& c = library.cases[0];
    ASSERT_EQ(c.scene.trampolines.size(), 1u);
    EXPECT_EQ(c.scene.trampolines[0].n, 7);
    EXPECT_EQ(c.scene.trampolines[0].stiffness, 500.0);
    EXPECT_EQ(c.scene.trampolines[0].damping, 10.0);
    ASSERT_TRUE(c.scene.ball.has_value());
    EXPECT_EQ(c.scene.ball->position, tramp::Vec3(0, 0, 7));
    EXPECT_EQ(c.scene.ball->contact_stiffness, 1e5);
    EXPECT_EQ(c.run.dt, 0.001);
    EXPECT_EQ(c.run.duration, 3.0);
    EXPECT_EQ(c.engines, std::vector<std::string>{"model"});
}

class CaseTableScenes : public CaseTableTest {};

// Four rows of one scene, interleaved with another scene's row, give four trampolines in row order.
TEST_F(CaseTableScenes, FourRowsGiveFourTrampolinesInRowOrder) {
    tables(
        "scene,n,stiffness,theta_x,x,y,z\n"
        "four,3,100,0.1,0,6,0\n"
        "four,4,200,0.2,0,-6,4\n"
        "other,5,999,0,0,0,0\n"
        "# a comment between the rows changes nothing\n"
        "four,5,300,-0.3,1,-6,-15\n"
        "four,6,400,0.4,2,6,-15\n",
        "case,scene\nq,four\nr,other\n");
    const CaseLibrary library = load();
    const tramp::CaseSpec& q = library.find("q");
    ASSERT_EQ(q.scene.trampolines.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        SCOPED_TRACE("trampoline " + std::to_string(i));
        const tramp::TrampolineSpec& t = q.scene.trampolines[i];
        EXPECT_EQ(t.n, 3 + i);
        EXPECT_EQ(t.stiffness, 100.0 * (i + 1));
    }
    EXPECT_EQ(q.scene.trampolines[0].theta_x, 0.1);
    EXPECT_EQ(q.scene.trampolines[2].theta_x, -0.3);
    EXPECT_EQ(q.scene.trampolines[1].translation, tramp::Vec3(0, -6, 4));
    EXPECT_EQ(q.scene.trampolines[3].translation, tramp::Vec3(2, 6, -15));
    ASSERT_EQ(library.find("r").scene.trampolines.size(), 1u);
    EXPECT_EQ(library.find("r").scene.trampolines[0].stiffness, 999.0);
}

TEST_F(CaseTableScenes, BallMassZeroMeansNoBall) {
    tables(kScenes, "case,scene,ball_mass\nrest,s,0\ndrop,s,\n");
    const CaseLibrary library = load();
    EXPECT_FALSE(library.find("rest").scene.ball.has_value());
    EXPECT_TRUE(library.find("drop").scene.ball.has_value());
}

TEST_F(CaseTableScenes, ListsSplitOnSemicolons) {
    tables(kScenes, "case,scene,engines,tags,description\na,s,model;exact,seed;hard,\"One sentence, quoted.\"\n");
    const CaseLibrary library = load();
    const tramp::CaseSpec& c = library.find("a");
    EXPECT_EQ(c.engines, (std::vector<std::string>{"model", "exact"}));
    EXPECT_EQ(c.tags, (std::vector<std::string>{"seed", "hard"}));
    EXPECT_TRUE(c.has_tag("hard"));
    EXPECT_FALSE(c.has_tag("stability"));
    EXPECT_EQ(c.description, "One sentence, quoted.");
}

// ------------------------------------------------------------------------------------------------
// --set overrides

class CaseTableOverrides : public CaseTableTest {};

TEST_F(CaseTableOverrides, ParsesKeyEqualsValue) {
    const Override o = tramp::parse_override("dt=1e-4");
    EXPECT_EQ(o.key, "dt");
    EXPECT_EQ(o.value, "1e-4");
    // Only the first '=' splits: the value keeps the rest (and is then checked like a cell).
    EXPECT_EQ(tramp::parse_override("description=a=b").value, "a=b");
}

TEST_F(CaseTableOverrides, MalformedKeyValueIsInputError) {
    for (const std::string text : {"dt", "=1e-4", "dt=", "", "="}) {
        SCOPED_TRACE("--set '" + text + "'");
        try {
            tramp::parse_override(text);
            ADD_FAILURE() << "accepted";
        } catch (const InputError& e) {
            const std::string message = e.what();
            EXPECT_TRUE(message.starts_with("--set")) << message;
            EXPECT_NE(message.find("KEY=VALUE"), std::string::npos) << message;
        }
    }
}

// A cases.csv column is overridden for the selected cases, over a filled cell and an empty one.
TEST_F(CaseTableOverrides, CasesColumnAppliesToSelectedCases) {
    tables(kScenes, "case,scene,dt,contact_stiffness\na,s,0.001,\nb,s,,2e5\nc,s,0.002,\n");
    {
        const CaseLibrary all = load({{"dt", "1e-4"}});
        ASSERT_EQ(all.cases.size(), 3u);
        for (const auto& c : all.cases) EXPECT_EQ(c.run.dt, 1e-4) << c.name;
        EXPECT_EQ(all.find("b").scene.ball->contact_stiffness, 2e5) << "other columns keep their cells";
    }
    const CaseLibrary some = load({{"dt", "1e-4"}}, {"c", "a"});
    ASSERT_EQ(some.cases.size(), 2u);
    EXPECT_EQ(some.cases[0].name, "a") << "selected cases keep cases.csv order";
    EXPECT_EQ(some.cases[1].name, "c");
    for (const auto& c : some.cases) EXPECT_EQ(c.run.dt, 1e-4) << c.name;
}

// A scenes.csv column is overridden for every trampoline of the scene; other columns stay.
TEST_F(CaseTableOverrides, ScenesColumnAppliesToEveryTrampoline) {
    tables("scene,n,stiffness,z\nfour,3,400,0\nfour,3,,1\nfour,3,600,2\nfour,3,700,3\n", "case,scene\nq,four\n");
    const CaseLibrary library = load({{"stiffness", "525"}});
    const tramp::CaseSpec& q = library.find("q");
    ASSERT_EQ(q.scene.trampolines.size(), 4u);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(q.scene.trampolines[i].stiffness, 525.0) << "trampoline " << i;
        EXPECT_EQ(q.scene.trampolines[i].translation.z(), double(i)) << "trampoline " << i;
    }
}

TEST_F(CaseTableOverrides, LastOverrideOfAKeyWins) {
    tables(kScenes, kCases);
    EXPECT_EQ(load({{"dt", "1e-4"}, {"dt", "2e-4"}}).find("a").run.dt, 2e-4);
}

TEST_F(CaseTableOverrides, UnknownKeyIsInputError) {
    tables(kScenes, kCases);
    // `case` and `scene` are keys, not overridable columns (case_table.hpp).
    for (const std::string key : {"colour", "case", "scene", "DT"}) {
        SCOPED_TRACE("--set " + key + "=1");
        try {
            load({{key, "1"}});
            ADD_FAILURE() << "accepted";
        } catch (const InputError& e) {
            const std::string message = e.what();
            EXPECT_TRUE(message.starts_with("--set " + key + "=1")) << message;
            EXPECT_NE(message.find("'" + key + "'"), std::string::npos) << message;
        }
    }
}

// An override is checked like a cell, but the message must name the parameter, not a cell that
// does not hold the bad value.
TEST_F(CaseTableOverrides, NonNumericOverrideNamesTheParameter) {
    tables(kScenes, "case,scene,dt\na,s,0.001\n");
    EXPECT_TRUE(fails("--set dt=abc", "not a number", {{"dt", "abc"}}));
    EXPECT_TRUE(fails("--set stiffness=nan", "not a number", {{"stiffness", "nan"}}));
    EXPECT_TRUE(fails("--set n=2", "n", {{"n", "2"}}));
}

// docs/cli.md, case_table.hpp: a bad value must be reported against where it came from — "or the
// parameter". A value out of its domain that came from --set must name "--set KEY=VALUE"; the
// cell of cases.csv/scenes.csv holds a valid value (or does not exist), so pointing there misleads.
TEST_F(CaseTableOverrides, OutOfDomainOverrideNamesTheParameter) {
    tables("scene,n,node_mass\ns,3,0.1\n",
           "case,scene,ball_mass,dt,duration,engines,integrator\na,s,1,0.001,3,model,\n");
    const std::vector<Override> bad = {{"dt", "0"},         {"dt", "-1e-3"},     {"duration", "0"},
                                       {"ball_mass", "-1"}, {"engines", "warp"}, {"integrator", "rk99"},
                                       {"node_mass", "0"},  {"stiffness", "-5"}, {"ball_radius", "0"}};
    for (const Override& o : bad) {
        const std::string parameter = "--set " + o.key + "=" + o.value;
        SCOPED_TRACE(parameter);
        EXPECT_TRUE(fails(parameter, o.key, {o}));
    }
}

// ------------------------------------------------------------------------------------------------
// Scaled and engine-scoped --set: a defect planted in one engine

Override parsed(const std::string& text) { return tramp::parse_override(text); }

TEST_F(CaseTableOverrides, ParsesScaleAndEngineScope) {
    const Override scaled = parsed("stiffness*=1.01");
    EXPECT_EQ(scaled.key, "stiffness");
    EXPECT_EQ(scaled.value, "1.01");
    EXPECT_EQ(scaled.op, tramp::OverrideOp::scale);
    EXPECT_EQ(scaled.engine, "");
    const Override scoped = parsed("bullet:ball_mass=2");
    EXPECT_EQ(scoped.engine, "bullet");
    EXPECT_EQ(scoped.key, "ball_mass");
    EXPECT_EQ(scoped.op, tramp::OverrideOp::set);
    for (const std::string text : {"stiffness*=1.01", "model:damping*=0.9", "mujoco:dt=1e-4"})
        EXPECT_EQ(parsed(text).text(), text) << "text() gives back what was typed";
}

// The truth and the baseline are not engines a user can plant a defect in: they keep the scene.
TEST_F(CaseTableOverrides, ScopeMustBeAnEngine) {
    for (const std::string text : {"converged:stiffness=1", "baseline:stiffness*=2", "warp:dt=1", ":dt=1"}) {
        SCOPED_TRACE(text);
        try {
            parsed(text);
            ADD_FAILURE() << "accepted";
        } catch (const InputError& e) {
            EXPECT_TRUE(std::string(e.what()).starts_with("--set " + text + ": unknown engine")) << e.what();
        }
    }
    EXPECT_THROW(parsed("model:stiffness*=abc"), InputError) << "a factor is a number, checked before anything runs";
    EXPECT_THROW(parsed("model:*=2"), InputError);
}

// KEY*=FACTOR multiplies each case's own value: its cell, or the column's default when empty.
TEST_F(CaseTableOverrides, ScaleMultipliesEachCasesOwnValue) {
    tables("scene,n,stiffness\ns,3,400\nt,3,\n", "case,scene,contact_stiffness\na,s,2e5\nb,t,\n");
    const CaseLibrary library = load({parsed("stiffness*=1.5"), parsed("contact_stiffness*=2")});
    EXPECT_EQ(library.find("a").scene.trampolines[0].stiffness, 600.0);
    EXPECT_EQ(library.find("b").scene.trampolines[0].stiffness, 750.0) << "the default, 500 N/m, scaled";
    EXPECT_EQ(library.find("a").scene.ball->contact_stiffness, 4e5);
    EXPECT_EQ(library.find("b").scene.ball->contact_stiffness, 2e5) << "the default, 1e5 N/m, scaled";
}

// ENGINE:… changes the case for that engine alone; the scene as written stays for every other
// engine and for the converged truth, which reads CaseSpec::scene.
TEST_F(CaseTableOverrides, EngineScopeChangesThatEngineAlone) {
    tables("scene,n,stiffness\ns,3,400\n", "case,scene,engines,dt\na,s,model;bullet,0.001\nb,s,bullet,0.001\n");
    const CaseLibrary library = load({parsed("model:stiffness*=1.01"), parsed("model:dt=5e-4")});
    const tramp::CaseSpec& a = library.find("a");
    EXPECT_EQ(a.scene.trampolines[0].stiffness, 400.0);
    EXPECT_EQ(a.run.dt, 0.001);
    EXPECT_EQ(a.as_run_by("model").scene.trampolines[0].stiffness, 400.0 * 1.01);
    EXPECT_EQ(a.as_run_by("model").run.dt, 5e-4);
    EXPECT_EQ(a.as_run_by("bullet").scene.trampolines[0].stiffness, 400.0);
    EXPECT_TRUE(library.find("b").variants.empty()) << "b does not run the model";
}

// Unscoped overrides act first, then an engine's: the scale works on the value the set left.
TEST_F(CaseTableOverrides, EngineScopeActsAfterPlainSet) {
    tables(kScenes, "case,scene,engines\na,s,model;bullet\n");
    const CaseLibrary library = load({parsed("model:stiffness*=2"), parsed("stiffness=100")});
    EXPECT_EQ(library.find("a").as_run_by("model").scene.trampolines[0].stiffness, 200.0);
    EXPECT_EQ(library.find("a").as_run_by("bullet").scene.trampolines[0].stiffness, 100.0);
}

TEST_F(CaseTableOverrides, EngineScopeErrorsNameTheFlag) {
    tables(kScenes, "case,scene,engines\na,s,model\n");
    EXPECT_TRUE(
        fails("--set mujoco:stiffness*=2", "no selected case runs engine 'mujoco'", {parsed("mujoco:stiffness*=2")}));
    EXPECT_TRUE(fails("--set model:engines=exact", "not 'engines'", {parsed("model:engines=exact")}));
    EXPECT_TRUE(
        fails("--set model:integrator*=2", "'symplectic_euler' is not a number", {parsed("model:integrator*=2")}));
    EXPECT_TRUE(fails("--set model:node_mass*=0", "node_mass", {parsed("model:node_mass*=0")}))
        << "a scaled value is checked like a cell";
    EXPECT_TRUE(fails("--set model:colour*=2", "unknown key 'colour'", {parsed("model:colour*=2")}));
}

// tramp detect's probe: a relative change where the value is not 0, a change in the column's unit
// where it is.
TEST_F(CaseTableOverrides, RelativeChangeShiftsAZeroValue) {
    const Override probe{"rest_length", "1e-3", "model", tramp::OverrideOp::relative_change};
    tables("scene,n,rest_length\ns,3,0.5\nt,3,0\n", "case,scene,engines\na,s,model\nb,t,model\n");
    const CaseLibrary library = load({probe});
    EXPECT_EQ(library.find("a").as_run_by("model").scene.trampolines[0].rest_length, 0.5 * (1 + 1e-3));
    EXPECT_EQ(library.find("b").as_run_by("model").scene.trampolines[0].rest_length, 1e-3);
    EXPECT_EQ(probe.text(), "model:rest_length~=1e-3");
}

// ------------------------------------------------------------------------------------------------
// Selection

class CaseTableSelection : public CaseTableTest {};

TEST_F(CaseTableSelection, SelectsByName) {
    tables(kScenes, "case,scene\na,s\nb,s\nc,s\n");
    const CaseLibrary library = load({}, {"b"});
    ASSERT_EQ(library.cases.size(), 1u);
    EXPECT_EQ(library.cases[0].name, "b");
    EXPECT_EQ(load().cases.size(), 3u) << "no selection: every case";
}

TEST_F(CaseTableSelection, UnknownSelectedNameIsInputError) {
    tables(kScenes, "case,scene\na,s\nb,s\n");
    try {
        load({}, {"a", "nosuch"});
        FAIL() << "accepted an unknown case";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("'nosuch'"), std::string::npos) << message;
        EXPECT_NE(message.find(file("cases.csv")), std::string::npos) << message;
    }
    const CaseLibrary library = load();
    EXPECT_THROW(library.find("nosuch"), InputError);
    EXPECT_EQ(library.find("b").name, "b");
}

// ------------------------------------------------------------------------------------------------
// Errors: each names its file, line and column (1-based, physical lines, bytes).

class CaseTableErrors : public CaseTableTest {};

TEST_F(CaseTableErrors, UnknownColumn) {
    // The header sits on line 2 under a comment; "scene,n," is 8 bytes, so 'colour' starts at 9.
    tables("# trampolines\nscene,n,colour\ns,3,red\n", kCases);
    EXPECT_TRUE(fails(at("scenes.csv", 2, 9), "unknown column 'colour'"));
    // "case,scene," is 11 bytes.
    tables(kScenes, "case,scene,speed\na,s,1\n");
    EXPECT_TRUE(fails(at("cases.csv", 1, 12), "unknown column 'speed'"));
}

// No cell to point at: the message names the header line.
TEST_F(CaseTableErrors, MissingRequiredColumn) {
    tables("n,spacing\n3,1\n", kCases);
    EXPECT_TRUE(fails(file("scenes.csv") + ":1:", "'scene'"));
    tables(kScenes, "scene,dt\ns,0.001\n");
    EXPECT_TRUE(fails(file("cases.csv") + ":1:", "'case'"));
    tables(kScenes, "# cases\ncase,dt\na,0.001\n");
    EXPECT_TRUE(fails(file("cases.csv") + ":2:", "'scene'"));
}

TEST_F(CaseTableErrors, EmptyRequiredCell) {
    tables(kScenes, "case,scene\n,s\n");
    EXPECT_TRUE(fails(at("cases.csv", 2, 1), "case"));
    tables(kScenes, "case,scene\na,\n");
    EXPECT_TRUE(fails(at("cases.csv", 2, 3), "scene"));
    tables("scene,n\ns,3\n,3\n", kCases);
    EXPECT_TRUE(fails(at("scenes.csv", 3, 1), "scene"));
}

TEST_F(CaseTableErrors, NonNumericNumber) {
    // "a,s," is 4 bytes: the dt cell starts at column 5.
    for (const std::string text : {"abc", "1.0.0", " 1", "1 ", "0x10", "1,5"}) {
        SCOPED_TRACE("dt cell '" + text + "'");
        const std::string cell = text.find(',') != std::string::npos ? "\"" + text + "\"" : text;
        tables(kScenes, "case,scene,dt\na,s," + cell + "\n");
        EXPECT_TRUE(fails(at("cases.csv", 2, 5), "'dt'"));
    }
    tables("scene,n,stiffness\ns,3,stiff\n", kCases);
    EXPECT_TRUE(fails(at("scenes.csv", 2, 5), "'stiffness'"));
    // n is a number too, checked before it is converted to an integer.
    tables("scene,n\ns,seven\n", kCases);
    EXPECT_TRUE(fails(at("scenes.csv", 2, 3), "'n'"));
}

TEST_F(CaseTableErrors, NanAndInfTextAreNotNumbers) {
    for (const std::string text : {"nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e999"}) {
        SCOPED_TRACE("cell '" + text + "'");
        tables(kScenes, "case,scene,gravity\na,s," + text + "\n");
        EXPECT_TRUE(fails(at("cases.csv", 2, 5), "'gravity'"));
        tables("scene,n,z\ns,3," + text + "\n", kCases);
        EXPECT_TRUE(fails(at("scenes.csv", 2, 5), "'z'"));
    }
}

// Positions are physical: a quoted cell spanning two lines moves the next record's line.
TEST_F(CaseTableErrors, PositionAfterAMultiLineCell) {
    // Line 3 is `lines",abc`: `lines",` is 7 bytes, so the dt cell starts at column 8.
    tables(kScenes, "case,scene,description,dt\na,s,\"two\nlines\",abc\n");
    EXPECT_TRUE(fails(at("cases.csv", 3, 8), "'dt'"));
}

TEST_F(CaseTableErrors, DuplicateCase) {
    tables(kScenes, "case,scene\na,s\nb,s\na,s\n");
    EXPECT_TRUE(fails(at("cases.csv", 4, 1), "duplicate case 'a'"));
    // A duplicate key is a fault of the file, whichever cases are selected.
    EXPECT_TRUE(fails(at("cases.csv", 4, 1), "duplicate case 'a'", {}, {"b"}));
}

TEST_F(CaseTableErrors, UnknownScene) {
    tables(kScenes, "case,scene\na,s\nb,nosuch\n");
    EXPECT_TRUE(fails(at("cases.csv", 3, 3), "unknown scene 'nosuch'"));
}

TEST_F(CaseTableErrors, NegativeBallMass) {
    tables(kScenes, "case,scene,ball_mass\na,s,-1\n");
    EXPECT_TRUE(fails(at("cases.csv", 2, 5), "ball_mass"));
    tables(kScenes, "case,scene,ball_mass\na,s,-1e-300\n");
    EXPECT_TRUE(fails(at("cases.csv", 2, 5), "ball_mass"));
}

TEST_F(CaseTableErrors, NodeMassZeroOrNegative) {
    for (const std::string text : {"0", "-0", "-0.1"}) {
        SCOPED_TRACE("node_mass " + text);
        // "s,3," is 4 bytes.
        tables("scene,n,node_mass\ns,3," + text + "\n", kCases);
        EXPECT_TRUE(fails(at("scenes.csv", 2, 5), "node_mass"));
    }
}

TEST_F(CaseTableErrors, NBelowThreeOrNotAWholeNumber) {
    // n must be named as a word, e.g. "column 'n'" or "n must ...".
    const std::regex names_n(R"(\bn\b)");
    for (const std::string text : {"2", "0", "-3", "3.5", "7.000001", "1e100"}) {
        SCOPED_TRACE("n " + text);
        tables("scene,spacing,n\ns,1," + text + "\n", kCases);  // "s,1," is 4 bytes
        ::testing::AssertionResult result = fails(at("scenes.csv", 2, 5), "");
        EXPECT_TRUE(result);
        EXPECT_TRUE(std::regex_search(std::string(result.message()), names_n)) << result.message();
    }
}

// threads fills RunSettings::threads; like n it is checked whole before it becomes an int, and
// the message names the cell and the column.
TEST_F(CaseTableErrors, ThreadsIsAWholeNumberFromOne) {
    tables(kScenes, "case,scene,threads\na,s,2\nb,s,\n");
    const CaseLibrary library = load();
    EXPECT_EQ(library.find("a").run.threads, 2);
    EXPECT_EQ(library.find("b").run.threads, 1) << "an empty cell takes the default";
    EXPECT_EQ(load({{"threads", "3"}}).find("b").run.threads, 3) << "--set threads=3";
    for (const std::string text : {"0", "-1", "1.5", "1e100", "two"}) {
        SCOPED_TRACE("threads " + text);
        tables(kScenes, "case,scene,threads\na,s," + text + "\n");  // "a,s," is 4 bytes
        EXPECT_TRUE(fails(at("cases.csv", 2, 5), "'threads'"));
    }
    tables(kScenes, "case,scene,threads\na,s,0\n");
    EXPECT_TRUE(fails(at("cases.csv", 2, 5), "column 'threads': '0' must be a whole number from 1 to 1024"));
    EXPECT_TRUE(fails("--set threads=0.5", "'threads'", {{"threads", "0.5"}}));
}

TEST_F(CaseTableErrors, DtZeroOrNegative) {
    for (const std::string text : {"0", "-0", "-1e-3"}) {
        SCOPED_TRACE("dt " + text);
        tables(kScenes, "case,scene,dt\na,s," + text + "\n");
        EXPECT_TRUE(fails(at("cases.csv", 2, 5), "dt"));
    }
}

TEST_F(CaseTableErrors, DurationZeroOrNegative) {
    for (const std::string text : {"0", "-3"}) {
        SCOPED_TRACE("duration " + text);
        tables(kScenes, "case,scene,dt,duration\na,s,0.001," + text + "\n");  // "a,s,0.001," is 10 bytes
        EXPECT_TRUE(fails(at("cases.csv", 2, 11), "duration"));
    }
}

TEST_F(CaseTableErrors, UnknownEngine) {
    tables(kScenes, "case,scene,engines\na,s,model;warp\n");
    EXPECT_TRUE(fails(at("cases.csv", 2, 5), "'warp'"));
}

TEST_F(CaseTableErrors, UnknownIntegrator) {
    tables(kScenes, "case,scene,integrator\na,s,rk99\n");
    EXPECT_TRUE(fails(at("cases.csv", 2, 5), "rk99"));
}

// Other domain errors of the scene check land on their cell too.
TEST_F(CaseTableErrors, OtherOutOfDomainCells) {
    tables(kScenes, "case,scene,ball_radius\na,s,0\n");
    EXPECT_TRUE(fails(at("cases.csv", 2, 5), "ball_radius"));
    tables(kScenes, "case,scene,release_time\na,s,-1\n");
    EXPECT_TRUE(fails(at("cases.csv", 2, 5), "release_time"));
    tables("scene,n,spacing\ns,3,0\n", kCases);
    EXPECT_TRUE(fails(at("scenes.csv", 2, 5), "spacing"));
    tables("scene,n,damping\ns,3,-1\n", kCases);
    EXPECT_TRUE(fails(at("scenes.csv", 2, 5), "damping"));
}

// A file that cannot be read has no line: "<path>: ...".
TEST_F(CaseTableErrors, MissingFiles) {
    write("cases.csv", kCases);
    EXPECT_TRUE(fails(file("scenes.csv") + ": ", "cannot open"));
    fs::remove(dir_ / "cases.csv");
    write("scenes.csv", kScenes);
    EXPECT_TRUE(fails(file("cases.csv") + ": ", "cannot open"));
}

}  // namespace
