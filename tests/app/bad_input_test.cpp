// Every class of bad input, in one table (docs/tables.md case tables, docs/cli.md command line): each row runs the
// `tramp` binary in a fresh folder and asserts exit status 2, exactly one line on stderr naming
// where the problem is (file:line:column, or the --set parameter, or the folder), and an out
// folder without metrics.csv, checks.csv or *.tmp-* files afterwards.
//
// Some rows overlap cli_test.cpp's CliBadTable on purpose: this is the complete table, that one
// tests the CLI's other behaviour around it. The rows named regression_* reproduce findings of
// tests/fuzz (inputs kept in tests/fuzz/regressions/): user text that a message must quote
// through csv::quoted_for_message to stay one line.
//
// Names that are not identifiers (core/identifier.hpp) are a class of their own: a case name
// becomes a path under OUT, so `../../escape` or an absolute path would write outside it.
// For those rows "nothing written" is checked in full: no file or folder appears anywhere in the
// test folder but the tables (the out folder itself is not created), and the out folder is nested
// two deep, so that the `../../escape` of a regression lands inside the test folder where it is
// seen (and cleaned up). The rows name_parent_escape, name_absolute, name_control_character,
// name_device_with_extension, names_differ_only_in_case and scene_name_parent_escape have their
// inputs for the fuzzer in tests/fuzz/regressions/fuzz_cases/ (case-name-*, case-names-*,
// scene-name-*), where fuzz_cases treats a name that is not an identifier, or a path outside OUT,
// as a crash.
#include "cli_helpers.hpp"
#include "tables/csv.hpp"

#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace tramp_cli;

enum class OutFolder {
    fresh,  // DIR/out, not there yet
    under_file,  // DIR/blocker/out, where DIR/blocker is a regular file: it cannot be created
    is_file,  // DIR/blocker itself, a regular file
    nested,  // DIR/nest/out: OUT/../../x is DIR/x
};

struct BadInputRow {
    std::string name;
    // Table texts may hold "{dir}", the test folder (an absolute path), e.g. for an absolute name.
    std::optional<std::string> scenes = kScenes;  // nullopt: no scenes.csv
    std::optional<std::string> cases = kCases;  // nullopt: no cases.csv
    std::optional<std::string> checks;  // checks.csv, for validate; nullopt: none
    std::string command = "run";
    std::string args;  // more arguments
    OutFolder out = OutFolder::fresh;
    std::string file;  // the table the message names ("" for none)
    std::string at;  // what follows the file's path: ":line:column:", or ": "
    std::vector<std::string> what;  // more pieces of the message; "{out}" is the out folder
};

void PrintTo(const BadInputRow& r, std::ostream* os) { *os << r.name; }

const std::string kHead = "case,scene,duration,";  // then one more column, at byte 21 of line 2
const std::string kChecksHead = "case,metric,reference,candidate,tolerance,kind\n";
const std::string kGoodCheck = "tiny_drop,rest_sag,exact,model,1e-8,abs\n";
// contact_stiffness 1e6 on 0.1 kg nodes, the ball pressed 5 cm into the 3×3 net (a ball that cannot
// reach the net within the run does not count): Ω² = 4·500/0.1 + 1e6·(1/0.1 + 2/1) = 1.2e7 and
// Γ = 4·10/0.1 = 400 1/s, so symplectic Euler needs Ω²dt² + 2Γdt < 4, dt < 5.4e-4 s; 2e-3 s is 3.7×
// above it, far from the boundary.
const std::string kStiffHead = "case,scene,ball_radius,ball_z,contact_stiffness,dt,duration,engines\n";

// cases.csv with one case called `name` (quoted, so its cell starts at 2:1), the tiny case otherwise.
std::string case_named(const std::string& name) {
    return "case,scene,ball_radius,duration,engines\n\"" + name + "\",tiny,0.5,0.05,model\n";
}
// scenes.csv with the scene `name` and cases.csv with a case on it.
std::string scene_named(const std::string& name) { return "scene,n\n\"" + name + "\",3\n"; }
std::string case_on_scene(const std::string& name) {
    return "case,scene,ball_radius,duration\ntiny_drop,\"" + name + "\",0.5,0.05\n";
}
const std::string kNotAName = "is not a valid name: ";

// Rows name only the fields that differ from the defaults above; GCC's -Wextra would flag every
// field a designated initializer leaves to its default member initializer, which is the point here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
// The rows: a table of data, not a function of anything.
const std::vector<BadInputRow> kRows = {
    // Malformed CSV.
    {.name = "unterminated_quote",
     .cases = kHead + "description\ntiny_drop,tiny,0.05,\"never closed\n",
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"never closed"}},
    {.name = "ragged_row_short",
     .cases = "case,scene,duration\ntiny_drop,tiny\n",
     .file = "cases.csv",
     .at = ":2:15:",
     .what = {"2 cells", "header has 3"}},
    {.name = "ragged_row_long",
     .scenes = "scene,n\ntiny,3,4\n",
     .file = "scenes.csv",
     .at = ":2:8:",
     .what = {"3 cells", "header has 2"}},
    {.name = "quote_inside_unquoted_field",
     .cases = "case,scene,duration\ntiny_drop,ti\"ny,0.05\n",
     .file = "cases.csv",
     .at = ":2:13:",
     .what = {"quote"}},
    {.name = "invalid_utf8",
     .cases = "case,scene,duration\ntiny_drop,tiny\xff,0.05\n",
     .file = "cases.csv",
     .at = ":2:15:",
     .what = {"UTF-8"}},
    // Unknown and missing columns.
    {.name = "unknown_column_scenes",
     .scenes = "scene,n,colour\ntiny,3,red\n",
     .file = "scenes.csv",
     .at = ":1:9:",
     .what = {"colour"}},
    {.name = "unknown_column_cases",
     .cases = kHead + "colour\ntiny_drop,tiny,0.05,red\n",
     .file = "cases.csv",
     .at = ":1:21:",
     .what = {"colour"}},
    {.name = "missing_required_column",
     .cases = "scene,duration\ntiny,0.05\n",
     .file = "cases.csv",
     .at = ":1:",
     .what = {"'case'"}},
    // Wrong types.
    {.name = "text_in_number_column",
     .cases = "case,scene,duration\ntiny_drop,tiny,fast\n",
     .file = "cases.csv",
     .at = ":2:16:",
     .what = {"duration", "fast"}},
    {.name = "text_in_scene_number_column",
     .scenes = "scene,n,spacing\ntiny,3,wide\n",
     .file = "scenes.csv",
     .at = ":2:8:",
     .what = {"spacing", "wide"}},
    {.name = "n_not_whole", .scenes = "scene,n\ntiny,3.5\n", .file = "scenes.csv", .at = ":2:6:", .what = {"'n'"}},
    // Non-finite numbers.
    {.name = "nan_cell",
     .cases = kHead + "dt\ntiny_drop,tiny,0.05,nan\n",
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"dt", "nan"}},
    {.name = "infinity_cell",
     .scenes = "scene,n,stiffness\ntiny,3,inf\n",
     .file = "scenes.csv",
     .at = ":2:8:",
     .what = {"stiffness", "inf"}},
    {.name = "minus_infinity_cell",
     .cases = kHead + "ball_z\ntiny_drop,tiny,0.05,-inf\n",
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"ball_z"}},
    {.name = "overflowing_number",
     .cases = kHead + "ball_z\ntiny_drop,tiny,0.05,1e999\n",
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"ball_z", "1e999"}},
    {.name = "nan_by_set", .args = "--set dt=nan", .what = {"--set dt=nan"}},
    // 1e15 s at dt 1e-3: 1e18 ball.csv rows, far past any disk (runs/output_budget.hpp).
    // --allow-slow: the output budget's refusal, not the time estimate's, which comes first.
    {.name = "output_larger_than_the_disk",
     .args = "--set duration=1e15 --allow-slow",
     .what = {"{out}: the runs would write about", "GB free there; shorten duration"}},
    // 1e10 steps of 9 nodes at the model's 6e-9 s a node-step: about 540 s.
    {.name = "run_slower_than_a_minute",
     .args = "--set duration=1e7",
     .what = {"case 'tiny_drop': engine model would take about", "more than the 60 s limit", "--allow-slow"}},
    // Values out of their domain.
    {.name = "node_mass_zero",
     .scenes = "scene,n,node_mass\ntiny,3,0\n",
     .file = "scenes.csv",
     .at = ":2:8:",
     .what = {"node_mass"}},
    {.name = "node_mass_negative",
     .scenes = "scene,n,node_mass\ntiny,3,-0.1\n",
     .file = "scenes.csv",
     .at = ":2:8:",
     .what = {"node_mass"}},
    {.name = "node_mass_zero_by_set", .args = "--set node_mass=0", .what = {"--set node_mass=0", "node_mass"}},
    {.name = "ball_mass_negative",
     .cases = kHead + "ball_mass\ntiny_drop,tiny,0.05,-1\n",
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"ball_mass"}},
    {.name = "ball_mass_negative_by_set", .args = "--set ball_mass=-1", .what = {"--set ball_mass=-1"}},
    {.name = "n_two", .scenes = "scene,n\ntiny,2\n", .file = "scenes.csv", .at = ":2:6:", .what = {"'n'"}},
    {.name = "n_zero", .scenes = "scene,n\ntiny,0\n", .file = "scenes.csv", .at = ":2:6:", .what = {"'n'"}},
    {.name = "n_negative", .scenes = "scene,n\ntiny,-3\n", .file = "scenes.csv", .at = ":2:6:", .what = {"'n'"}},
    {.name = "n_two_by_set", .args = "--set n=2", .what = {"--set n=2"}},
    {.name = "dt_zero",
     .cases = kHead + "dt\ntiny_drop,tiny,0.05,0\n",
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"dt"}},
    {.name = "dt_negative",
     .cases = kHead + "dt\ntiny_drop,tiny,0.05,-1e-3\n",
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"dt"}},
    {.name = "dt_zero_by_set", .args = "--set dt=0", .what = {"--set dt=0", "dt"}},
    {.name = "duration_zero",
     .cases = "case,scene,duration\ntiny_drop,tiny,0\n",
     .file = "cases.csv",
     .at = ":2:16:",
     .what = {"duration"}},
    {.name = "duration_negative",
     .cases = "case,scene,duration\ntiny_drop,tiny,-3\n",
     .file = "cases.csv",
     .at = ":2:16:",
     .what = {"duration"}},
    {.name = "duration_negative_by_set", .args = "--set duration=-1", .what = {"--set duration=-1", "duration"}},
    // Unknown names.
    {.name = "unknown_engine",
     .cases = kHead + "engines\ntiny_drop,tiny,0.05,model;warp\n",
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"warp"}},
    {.name = "unknown_integrator",
     .cases = kHead + "integrator\ntiny_drop,tiny,0.05,rk99\n",
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"rk99"}},
    {.name = "unknown_integrator_by_set", .args = "--set integrator=rk99", .what = {"--set integrator=rk99", "rk99"}},
    {.name = "unknown_scene",
     .cases = "case,scene,duration\ntiny_drop,huge,0.05\n",
     .file = "cases.csv",
     .at = ":2:11:",
     .what = {"huge"}},
    {.name = "duplicate_case",
     .cases = "case,scene,duration\ntiny_drop,tiny,0.05\ntiny_drop,tiny,0.05\n",
     .file = "cases.csv",
     .at = ":3:1:",
     .what = {"duplicate", "tiny_drop"}},
    // Names that are not identifiers: each would become a path under OUT.
    {.name = "name_parent_escape",
     .cases = case_named("../../escape"),
     .out = OutFolder::nested,
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {"case '../../escape' " + kNotAName + "it starts with '.'"}},
    {.name = "name_parent",
     .cases = case_named(".."),
     .out = OutFolder::nested,
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {"case '..' " + kNotAName + "it starts with '.'"}},
    {.name = "name_inner_parent",
     .cases = case_named("a/../../../escape"),
     .out = OutFolder::nested,
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName + "'/' at character 2"}},
    {.name = "name_absolute",
     .cases = case_named("{dir}/escaped"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName + "'/' at character 1"}},
    {.name = "name_backslash",
     .cases = case_named("..\\escape"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName}},
    {.name = "name_empty",
     .cases = case_named(""),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {"column 'case' is required"}},
    {.name = "name_control_character",
     .cases = case_named("a b\x01"
                         "c"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {"case 'a b\\x01c' " + kNotAName + "a space at character 2"}},
    {.name = "name_control_character_only",
     .cases = case_named("ab\x01"
                         "c"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName + "byte 0x01 at character 3"}},
    {.name = "name_line_break",
     .cases = case_named("a\nb"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {"case 'a\\nb' " + kNotAName + "byte 0x0A at character 2"}},
    {.name = "name_too_long",
     .cases = case_named(std::string(65, 'x')),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName + "it has 65 characters, at most 64 are allowed"}},
    {.name = "name_very_long",
     .cases = case_named(std::string(5000, 'x')),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {"...' " + kNotAName + "it has 5000 characters, at most 64 are allowed"}},
    {.name = "name_non_ascii",
     .cases = case_named("caf\xC3\xA9"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName + "byte 0xC3 at character 4"}},
    {.name = "name_trailing_dot",
     .cases = case_named("drop."),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName + "it ends with '.'"}},
    {.name = "name_device_CON",
     .cases = case_named("CON"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName + "it names the Windows device CON"}},
    {.name = "name_device_nul",
     .cases = case_named("nul"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName + "it names the Windows device NUL"}},
    {.name = "name_device_COM1",
     .cases = case_named("COM1"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName + "it names the Windows device COM1"}},
    {.name = "name_device_lpt1",
     .cases = case_named("lpt1"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName + "it names the Windows device LPT1"}},
    {.name = "name_device_Aux",
     .cases = case_named("Aux"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName + "it names the Windows device AUX"}},
    {.name = "name_device_PRN",
     .cases = case_named("PRN"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName + "it names the Windows device PRN"}},
    {.name = "name_device_with_extension",
     .cases = case_named("con.txt"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {"case 'con.txt' " + kNotAName + "it names the Windows device CON"}},
    {.name = "name_of_a_file_at_the_top_of_out",
     .cases = case_named("metrics.csv"),
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {"case 'metrics.csv' " + kNotAName + "tramp writes"}},
    {.name = "names_differ_only_in_case",
     .cases = case_named("tiny_drop") + "Tiny_Drop,tiny,0.5,0.05,model\n",
     .file = "cases.csv",
     .at = ":3:1:",
     .what = {"case 'Tiny_Drop' differs from case 'tiny_drop' (at 2:1) only in letter case"}},
    {.name = "name_parent_escape_validate",
     .cases = case_named("../../escape"),
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .out = OutFolder::nested,
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName}},
    {.name = "name_parent_escape_sweep",
     .cases = case_named("../../escape"),
     .command = "sweep",
     .out = OutFolder::nested,
     .file = "cases.csv",
     .at = ":2:1:",
     .what = {kNotAName}},
    {.name = "scene_name_parent_escape",
     .scenes = scene_named("../net"),
     .cases = case_on_scene("../net"),
     .file = "scenes.csv",
     .at = ":2:1:",
     .what = {"scene '../net' " + kNotAName + "it starts with '.'"}},
    {.name = "scene_name_absolute",
     .scenes = scene_named("/net"),
     .cases = case_on_scene("/net"),
     .file = "scenes.csv",
     .at = ":2:1:",
     .what = {kNotAName + "'/' at character 1"}},
    {.name = "scene_name_device",
     .scenes = scene_named("nul.csv"),
     .cases = case_on_scene("nul.csv"),
     .file = "scenes.csv",
     .at = ":2:1:",
     .what = {kNotAName + "it names the Windows device NUL"}},
    {.name = "scene_names_differ_only_in_case",
     .scenes = "scene,n\ntiny,3\nTiny,3\n",
     .file = "scenes.csv",
     .at = ":3:1:",
     .what = {"scene 'Tiny' differs from scene 'tiny' (at 2:1) only in letter case"}},
    {.name = "engine_listed_twice",
     .cases = kHead + "engines\ntiny_drop,tiny,0.05,model;model\n",
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"engine 'model' is listed twice"}},
    {.name = "engine_path",
     .cases = kHead + "engines\ntiny_drop,tiny,0.05,model;../../x\n",
     .out = OutFolder::nested,
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"unknown engine '../../x'"}},
    // Missing files and an output folder that cannot be written.
    {.name = "missing_scenes_csv", .scenes = std::nullopt, .file = "scenes.csv", .at = ": ", .what = {"cannot open"}},
    {.name = "missing_cases_csv", .cases = std::nullopt, .file = "cases.csv", .at = ": ", .what = {"cannot open"}},
    {.name = "out_folder_under_a_file", .out = OutFolder::under_file, .what = {"{out}"}},
    {.name = "out_folder_is_a_file", .out = OutFolder::is_file, .what = {"{out}"}},
    // A dt above the stability estimate (docs/integrators.md): refused with the estimate and a dt that works.
    {.name = "unstable_dt_by_set",
     .cases = kStiffHead + "stiff,tiny,0.5,0.45,1e6,1e-4,0.01,model\n",
     .args = "--set dt=2e-3",
     .what = {"stiff", "stability estimate", "use dt <="}},
    {.name = "unstable_dt_in_table",
     .cases = kStiffHead + "stiff,tiny,0.5,0.45,1e6,2e-3,0.01,model\n",
     .what = {"stiff", "stability estimate", "use dt <="}},
    // tramp validate with a malformed checks.csv.
    {.name = "checks_unknown_column",
     .checks = "case,metric,reference,candidate,tolerance,kind,colour\ntiny_drop,rest_sag,exact,model,1e-8,abs,red\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":1:48:",
     .what = {"colour"}},
    {.name = "checks_missing_column",
     .checks = "case,metric,reference,candidate,tolerance\ntiny_drop,rest_sag,exact,model,1e-8\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":1:",
     .what = {"'kind'"}},
    {.name = "checks_unknown_case",
     .checks = kChecksHead + "nosuch,rest_sag,exact,model,1e-8,abs\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":2:1:",
     .what = {"nosuch"}},
    {.name = "checks_bad_kind",
     .checks = kChecksHead + "tiny_drop,rest_sag,exact,model,1e-8,sqrt\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":2:37:",
     .what = {"kind", "sqrt"}},
    {.name = "checks_bad_reference",
     .checks = kChecksHead + "tiny_drop,rest_sag,warp,model,1e-8,abs\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":2:20:",
     .what = {"reference", "warp"}},
    {.name = "checks_negative_tolerance",
     .checks = kChecksHead + "tiny_drop,rest_sag,exact,model,-1e-8,abs\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":2:32:",
     .what = {"tolerance"}},
    {.name = "checks_nan_tolerance",
     .checks = kChecksHead + "tiny_drop,rest_sag,exact,model,nan,abs\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":2:32:",
     .what = {"tolerance"}},
    {.name = "checks_missing", .command = "validate", .file = "checks.csv", .at = ": ", .what = {"cannot open"}},
    {.name = "checks_valid_but_tables_bad",
     .cases = "case,scene,duration\ntiny_drop,tiny,0\n",
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .file = "cases.csv",
     .at = ":2:16:",
     .what = {"duration"}},
    // Found by tests/fuzz (fuzz_cases, tests/fuzz/regressions/fuzz_cases/): a quoted cell may hold a
    // line break, and messages that quote the cell copy it in raw, so stderr gets two lines.
    {.name = "regression_line_break_in_unknown_scene",
     .cases = "case,scene,duration\ntiny_drop,\"ti\nny\",0.05\n",
     .file = "cases.csv",
     .at = ":2:11:",
     .what = {"unknown scene"}},
    {.name = "regression_line_break_in_unknown_column",
     .scenes = "scene,n,\"col\nour\"\ntiny,3,1\n",
     .file = "scenes.csv",
     .at = ":1:9:",
     .what = {"unknown column"}},
    {.name = "regression_line_break_in_unknown_engine",
     .cases = kHead + "engines\ntiny_drop,tiny,0.05,\"model;wa\nrp\"\n",
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"unknown engine"}},
    {.name = "regression_line_break_in_checks_unknown_case",
     .checks = kChecksHead + "\"no\nsuch\",rest_sag,exact,model,1e-8,abs\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":2:1:",
     .what = {"unknown case"}},
    // Adversarial --set values: each column's conversion and domain, by the flag.
    {.name = "set_number_with_a_unit", .args = "--set dt=1e-3s", .what = {"--set dt=1e-3s", "not a number"}},
    {.name = "set_hex_float", .args = "--set dt=0x1p-10", .what = {"--set dt=0x1p-10", "not a number"}},
    {.name = "set_empty_value", .args = "--set dt=", .what = {"--set dt=", "KEY=VALUE"}},
    {.name = "set_empty_key", .args = "--set =1e-3", .what = {"--set =1e-3", "KEY=VALUE"}},
    {.name = "set_table_key", .args = "--set case=other", .what = {"--set case=other", "unknown key"}},
    {.name = "set_n_not_whole", .args = "--set n=3.5", .what = {"--set n=3.5", "'n'"}},
    {.name = "set_n_out_of_range", .args = "--set n=1e9", .what = {"--set n=1e9", "'n'"}},
    {.name = "set_negative_spacing", .args = "--set spacing=-1", .what = {"--set spacing=-1", "spacing"}},
    {.name = "set_infinite_contact_stiffness",
     .args = "--set contact_stiffness=inf",
     .what = {"--set contact_stiffness=inf"}},
    {.name = "set_unknown_engine", .args = "--set 'engines=model;warp'", .what = {"--set engines=model;warp", "warp"}},
    {.name = "set_unknown_integrator_on_validate",
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .args = "--set integrator=rk5",
     .what = {"--set integrator=rk5", "rk5"}},
    // --shard K/N: whole numbers, 1 <= K <= N, nothing else.
    {.name = "shard_zero",
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .args = "--shard 0/1",
     .what = {"--shard '0/1'", "K/N"}},
    {.name = "shard_past_the_count",
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .args = "--shard 3/2",
     .what = {"--shard '3/2'", "K/N"}},
    {.name = "shard_count_zero",
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .args = "--shard 1/0",
     .what = {"--shard '1/0'", "K/N"}},
    {.name = "shard_not_numbers",
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .args = "--shard a/b",
     .what = {"--shard 'a/b'", "K/N"}},
    {.name = "shard_three_parts",
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .args = "--shard 1/2/3",
     .what = {"--shard '1/2/3'", "K/N"}},
    {.name = "shard_no_slash",
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .args = "--shard 1",
     .what = {"--shard '1'", "K/N"}},
    {.name = "shard_signed",
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .args = "--shard +1/2",
     .what = {"--shard '+1/2'", "K/N"}},
    {.name = "shard_overflowing",
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .args = "--shard 99999999999/99999999999",
     .what = {"--shard '99999999999/99999999999'", "K/N"}},
    {.name = "shard_with_space",
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .args = "--shard ' 1/2'",
     .what = {"--shard ' 1/2'", "K/N"}},
    // Numeric flags (app/numeric_flag.hpp): the flag and its range in words, whatever is wrong
    // with the text — below the range, past the type, not a whole number, signed.
    {.name = "jobs_zero", .args = "-j 0", .what = {"--jobs", "must be a whole number from 1 to 2147483647", "'0'"}},
    {.name = "jobs_past_int", .args = "-j 99999999999", .what = {"--jobs", "from 1 to 2147483647", "'99999999999'"}},
    {.name = "jobs_not_a_number_on_sweep",
     .command = "sweep",
     .args = "-j two",
     .what = {"--jobs", "from 1 to 2147483647", "'two'"}},
    {.name = "jobs_zero_on_validate",
     .checks = kChecksHead + kGoodCheck,
     .command = "validate",
     .args = "--jobs 0",
     .what = {"--jobs", "from 1 to 2147483647"}},
    {.name = "frames_negative", .args = "--frames -1", .what = {"--frames", "from 0 to 2147483647", "'-1'"}},
    {.name = "frames_in_exponent_form", .args = "--frames 1e3", .what = {"--frames", "a whole number", "'1e3'"}},
    {.name = "random_zero", .command = "validate", .args = "--random 0", .what = {"--random", "from 1 to 2147483647"}},
    {.name = "seed_negative",
     .command = "validate",
     .args = "--random 1 --seed -3",
     .what = {"--seed", "from 0 to 18446744073709551615", "'-3'"}},
    {.name = "seed_past_64_bits",
     .command = "validate",
     .args = "--random 1 --seed 18446744073709551616",
     .what = {"--seed", "from 0 to 18446744073709551615"}},
    // Engine names: the flag's and the column's, exactly (no other case).
    {.name = "engine_flag_unknown", .args = "--engine warp", .what = {"--engine", "warp"}},
    {.name = "engine_flag_other_case", .args = "--engine Model", .what = {"--engine", "Model"}},
    {.name = "engines_column_other_case",
     .cases = kHead + "engines\ntiny_drop,tiny,0.05,Model\n",
     .file = "cases.csv",
     .at = ":2:21:",
     .what = {"unknown engine", "Model"}},
    // checks.csv: a stated figure as reference, kind max.
    {.name = "checks_stated_figure_overflows",
     .checks = kChecksHead + "tiny_drop,rest_sag,1e999,model,1e-8,abs\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":2:20:",
     .what = {"reference", "1e999"}},
    {.name = "checks_stated_figure_with_a_unit",
     .checks = kChecksHead + "tiny_drop,rest_sag,1.5m,model,1e-8,abs\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":2:20:",
     .what = {"reference", "1.5m"}},
    {.name = "checks_stated_figure_infinite",
     .checks = kChecksHead + "tiny_drop,rest_sag,-inf,model,1e-8,abs\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":2:20:",
     .what = {"reference", "-inf"}},
    {.name = "checks_relative_to_a_stated_zero",
     .checks = kChecksHead + "tiny_drop,passed_through,0,model,0.1,rel\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":2:26:",
     .what = {"relative", "0"}},
    {.name = "checks_bound_with_negative_tolerance",
     .checks = kChecksHead + "tiny_drop,max_energy_gain,0,model,-1,max\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":2:35:",
     .what = {"tolerance"}},
    {.name = "checks_kind_min",
     .checks = kChecksHead + "tiny_drop,max_energy_gain,0,model,1,min\n",
     .command = "validate",
     .file = "checks.csv",
     .at = ":2:37:",
     .what = {"kind", "min", "max"}},
};
#pragma GCC diagnostic pop

class BadInput : public CliTest, public ::testing::WithParamInterface<BadInputRow> {
protected:
    // Nothing in the test folder but the tables, the captured output, the blocking file, the
    // nest/ folder and what is under `out`: a run wrote no file or folder anywhere else in it.
    ::testing::AssertionResult nothing_outside(const fs::path& out) const {
        const std::set<fs::path> expected = {dir_ / "cases", dir_ / "stdout.txt", dir_ / "stderr.txt", dir_ / "blocker",
                                             dir_ / "nest"};
        for (auto it = fs::recursive_directory_iterator(dir_); it != fs::recursive_directory_iterator(); ++it) {
            const fs::path& path = it->path();
            const fs::path relative = path.lexically_relative(out);
            const bool inside_out = !relative.empty() && *relative.begin() != "..";
            if (path.parent_path() == dir_ / "cases" || inside_out) continue;
            if (expected.count(path)) {
                if (path != dir_ / "nest") it.disable_recursion_pending();
                continue;
            }
            return ::testing::AssertionFailure() << "written outside the out folder " << out << ": " << path;
        }
        return ::testing::AssertionSuccess();
    }
};

TEST_P(BadInput, ExitsTwoWithOneLineNamingWhereAndWritesNothing) {
    const BadInputRow& r = GetParam();
    auto with_dir = [&](std::string text) {
        for (auto at = text.find("{dir}"); at != std::string::npos; at = text.find("{dir}"))
            text.replace(at, 5, dir_.string());
        return text;
    };
    if (r.scenes) write(dir_ / "cases" / "scenes.csv", with_dir(*r.scenes));
    if (r.cases) write(dir_ / "cases" / "cases.csv", with_dir(*r.cases));
    if (r.checks) write(dir_ / "cases" / "checks.csv", with_dir(*r.checks));
    const fs::path blocker = dir_ / "blocker";
    fs::path out = out_;
    if (r.out == OutFolder::nested) {
        out = dir_ / "nest" / "out";
        fs::create_directories(dir_ / "nest");
    } else if (r.out != OutFolder::fresh) {
        write(blocker, "a regular file\n");
        out = r.out == OutFolder::under_file ? blocker / "out" : blocker;
    }

    const Outcome o = tramp(r.command + " --cases '" + cases_dir() + "' --out '" + out.string() + "' " + r.args);

    std::vector<std::string> expected;
    if (!r.file.empty()) expected.push_back(cases_file(r.file) + r.at);
    for (std::string piece : r.what) {
        if (const auto at = piece.find("{out}"); at != std::string::npos) piece.replace(at, 5, out.string());
        expected.push_back(piece);
    }
    EXPECT_TRUE(bad_input(o, expected));
    EXPECT_TRUE(out_is_clean(out));
    EXPECT_TRUE(nothing_outside(out));
    // A fault in the tables is found before the out folder is made.
    if (!r.file.empty()) {
        EXPECT_FALSE(fs::exists(out)) << out << " was created";
    }
    if (r.out == OutFolder::under_file || r.out == OutFolder::is_file) {
        EXPECT_EQ(read_text(blocker), "a regular file\n") << "the blocking file was changed";
    }
}

INSTANTIATE_TEST_SUITE_P(Classes, BadInput, ::testing::ValuesIn(kRows),
                         [](const ::testing::TestParamInfo<BadInputRow>& info) { return info.param.name; });

// The other side of the name rows: the longest name allowed, with every kind of character the rule
// allows, runs and writes its results where they belong.
class NameBoundary : public CliTest {};

TEST_F(NameBoundary, LongestNameWithEveryAllowedCharacterRuns) {
    const std::string name = "Az09_-." + std::string(57, 'n');
    ASSERT_EQ(name.size(), 64u);
    tables("scene,n\nnet-1.b,3\n", "case,scene,ball_radius,duration,engines\n" + name + ",net-1.b,0.5,0.05,model\n");
    const Outcome o = run();
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_TRUE(fs::exists(out_ / name / "model" / "ball.csv"));
    EXPECT_NE(read_text(out_ / "metrics.csv").find(name + ",model,steps,50"), std::string::npos);
}

// Found by tests/fuzz (fuzz_csv, tests/fuzz/regressions/fuzz_csv/): tables/csv.hpp promises that
// parse() reads back every row format_row() writes; a first field starting with a UTF-8 byte order
// mark must be quoted, or on the first line of a file parse() would drop it as the BOM, so
// format_row quotes such a field.
TEST(BadInputRegression, FirstFieldStartingWithAByteOrderMarkReadsBack) {
    const std::string bom = "\xEF\xBB\xBF";
    const std::string text = tramp::csv::format_row({bom + "case", "scene"}) + tramp::csv::format_row({"a", "b"});
    const tramp::csv::Table table = tramp::csv::parse(text, "round_trip.csv");
    ASSERT_EQ(table.header.size(), 2u);
    EXPECT_EQ(table.header[0].text, bom + "case") << "written as: " << text;
}

}  // namespace
