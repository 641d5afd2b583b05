#include "tables/case_table.hpp"

#include "core/engine_names.hpp"
#include "core/input_error.hpp"
#include "core/integrator_names.hpp"
#include "tables/csv.hpp"
#include "tables/names.hpp"
#include "tables/output_paths.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <string_view>

namespace tramp {

namespace {

// A column: its name, the default for an empty cell ("" = required), and how it fills the case.
template <typename Target>
struct Column {
    std::string name;
    std::string fallback;
    std::function<void(Target&, const std::string& text, const std::function<double()>& number)> apply;
    // A physical quantity of the scene, in SI units: what `tramp detect` probes. Not the net's
    // size n, nor how a case is stepped (dt, duration), nor release_time, which acts only at a
    // step boundary.
    bool physical = false;
};

// Where a value came from, for messages: a cell of a file, or an override.
struct Source {
    std::string text;
    std::string where;  // "file:line:column" or "--set key=value"
    csv::Cell cell;
    std::string file;
    std::string column;
    bool from_override = false;
};

double to_number(const Source& s) {
    if (!s.from_override) return csv::parse_number(s.cell, s.file, s.column);
    try {
        return csv::parse_number(s.cell, s.file, s.column);
    } catch (const csv::Error&) {
        throw InputError(s.where + ": " + csv::quoted_for_message(s.text) + " is not a number");
    }
}

[[noreturn]] void fail_at(const Source& s, const std::string& what) { throw InputError(s.where + ": " + what); }

std::vector<std::string> split_list(const std::string& text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find(';', start), text.size());
        if (end > start) items.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return items;
}

const std::vector<Column<TrampolineSpec>>& scene_columns() {
    using T = TrampolineSpec;
    using Num = std::function<double()>;
    static const std::vector<Column<T>> columns = {
        {"n", "7", [](T& t, const std::string&, const Num& v) { t.n = static_cast<int>(v()); }},
        {"spacing", "1", [](T& t, const std::string&, const Num& v) { t.spacing = v(); }, true},
        {"node_mass", "0.1", [](T& t, const std::string&, const Num& v) { t.node_mass = v(); }, true},
        {"stiffness", "500", [](T& t, const std::string&, const Num& v) { t.stiffness = v(); }, true},
        {"damping", "10", [](T& t, const std::string&, const Num& v) { t.damping = v(); }, true},
        {"rest_length", "0", [](T& t, const std::string&, const Num& v) { t.rest_length = v(); }, true},
        {"theta_x", "0", [](T& t, const std::string&, const Num& v) { t.theta_x = v(); }, true},
        {"x", "0", [](T& t, const std::string&, const Num& v) { t.translation.x() = v(); }, true},
        {"y", "0", [](T& t, const std::string&, const Num& v) { t.translation.y() = v(); }, true},
        {"z", "0", [](T& t, const std::string&, const Num& v) { t.translation.z() = v(); }, true},
    };
    return columns;
}

// A case being assembled: the ball is kept even with mass 0 until the row is complete.
struct CaseDraft {
    CaseSpec spec;
    BallSpec ball;
};

const std::vector<Column<CaseDraft>>& case_columns() {
    using C = CaseDraft;
    using Num = std::function<double()>;
    static const std::vector<Column<C>> columns = {
        {"ball_mass", "1", [](C& c, const std::string&, const Num& v) { c.ball.mass = v(); }, true},
        {"ball_radius", "2", [](C& c, const std::string&, const Num& v) { c.ball.radius = v(); }, true},
        {"ball_x", "0", [](C& c, const std::string&, const Num& v) { c.ball.position.x() = v(); }, true},
        {"ball_y", "0", [](C& c, const std::string&, const Num& v) { c.ball.position.y() = v(); }, true},
        {"ball_z", "7", [](C& c, const std::string&, const Num& v) { c.ball.position.z() = v(); }, true},
        {"ball_vx", "0", [](C& c, const std::string&, const Num& v) { c.ball.velocity.x() = v(); }, true},
        {"ball_vy", "0", [](C& c, const std::string&, const Num& v) { c.ball.velocity.y() = v(); }, true},
        {"ball_vz", "0", [](C& c, const std::string&, const Num& v) { c.ball.velocity.z() = v(); }, true},
        {"release_time", "0", [](C& c, const std::string&, const Num& v) { c.ball.release_time = v(); }},
        {"contact_stiffness", "1e5", [](C& c, const std::string&, const Num& v) { c.ball.contact_stiffness = v(); },
         true},
        {"gravity", "9.8", [](C& c, const std::string&, const Num& v) { c.spec.scene.gravity = v(); }, true},
        {"dt", "0.001", [](C& c, const std::string&, const Num& v) { c.spec.run.dt = v(); }},
        {"duration", "3", [](C& c, const std::string&, const Num& v) { c.spec.run.duration = v(); }},
        {"integrator", "symplectic_euler", [](C& c, const std::string& s, const Num&) { c.spec.run.integrator = s; }},
        {"tolerance", "1e-6", [](C& c, const std::string&, const Num& v) { c.spec.run.tolerance = v(); }},
        {"threads", "1", [](C& c, const std::string&, const Num& v) { c.spec.run.threads = static_cast<int>(v()); }},
        {"engines", "model", [](C& c, const std::string& s, const Num&) { c.spec.engines = split_list(s); }},
        {"tags", "", [](C& c, const std::string& s, const Num&) { c.spec.tags = split_list(s); }},
        {"description", "", [](C& c, const std::string& s, const Num&) { c.spec.description = s; }},
    };
    return columns;
}

template <typename Target>
const Column<Target>* find_column(const std::vector<Column<Target>>& columns, const std::string& name) {
    for (const auto& c : columns)
        if (c.name == name) return &c;
    return nullptr;
}

// Checks the header: known columns only, the key column present.
template <typename Target>
void check_header(const csv::Table& table, const std::vector<Column<Target>>& columns,
                  const std::vector<std::string>& keys) {
    for (const auto& cell : table.header) {
        const bool is_key = std::find(keys.begin(), keys.end(), cell.text) != keys.end();
        if (!is_key && !find_column(columns, cell.text)) {
            std::string known;
            for (const auto& k : keys) known += k + ", ";
            for (const auto& c : columns) known += c.name + (&c == &columns.back() ? "" : ", ");
            throw InputError(table.file + ":" + std::to_string(cell.line) + ":" + std::to_string(cell.column) +
                             ": unknown column " + csv::quoted_for_message(cell.text) + " (known: " + known + ")");
        }
    }
    for (const auto& key : keys)
        if (table.column(key) < 0)
            throw InputError(table.file + ":" + std::to_string(table.header.front().line) +
                             ":1: missing required column " + csv::quoted_for_message(key) + "");
}

std::string position(const std::string& file, const csv::Cell& cell) {
    return file + ":" + std::to_string(cell.line) + ":" + std::to_string(cell.column);
}

// Where the value of `column` for `row` came from: the override that set it, the cell when the
// table has that column, else just the row's line.
std::string cell_position(const csv::Table& table, const csv::Row& row, const std::string& column,
                          const std::vector<Override>& overrides) {
    for (auto o = overrides.rbegin(); o != overrides.rend(); ++o)
        if (o->key == column) return "--set " + o->text();
    const int index = table.column(column);
    return index >= 0 ? position(table.file, row.cells[index]) : table.file + ":" + std::to_string(row.line);
}

const csv::Cell& key_cell(const csv::Table& table, const csv::Row& row, const std::string& key) {
    const csv::Cell& cell = row.cells[table.column(key)];
    if (cell.text.empty())
        throw InputError(position(table.file, cell) + ": column " + csv::quoted_for_message(key) + " is required");
    return cell;
}

double override_amount(const Override& o) {
    try {
        return csv::parse_number({o.value, 0, 0}, "", "factor");
    } catch (const csv::Error&) {
        throw InputError("--set " + o.text() + ": " + csv::quoted_for_message(o.value) + " is not a number");
    }
}

// An override on the value so far (the cell, an earlier override, or else the default): a set
// replaces it, a scale or a probe works on its number, so "--set model:integrator*=2" is an error
// naming the flag.
void apply_override(const Override& o, const std::string& fallback, Source& source) {
    source.where = "--set " + o.text();
    source.from_override = true;
    if (o.op == OverrideOp::set) {
        source.cell.text = o.value;
        return;
    }
    if (source.cell.text.empty()) source.cell.text = fallback;
    source.text = source.cell.text;
    const double value = to_number(source);
    const double amount = override_amount(o);
    // A probe leaves a case without a ball without one: ball_mass 0 means no ball, not a small one.
    if (o.op == OverrideOp::relative_change && value == 0 && source.column == "ball_mass") return;
    const double changed = o.op == OverrideOp::scale ? value * amount : value != 0 ? value * (1 + amount) : amount;
    source.cell.text = csv::format_number(changed);
}

// The columns that become an int, with their range. `threads` is bounded by far more threads than
// any machine has cores: past that a net only oversubscribes, and the bound keeps the int defined.
struct WholeColumn {
    std::string_view name;
    int low, high;
};
constexpr WholeColumn kWholeColumns[] = {{"n", 3, 10001}, {"threads", 1, 1024}};

// Fills `target` from one row: overrides first, then the cell, then the default.
template <typename Target>
void fill(Target& target, const csv::Table& table, const csv::Row& row, const std::vector<Column<Target>>& columns,
          const std::vector<Override>& overrides) {
    for (const auto& column : columns) {
        Source source;
        source.file = table.file;
        source.column = column.name;
        const int index = table.column(column.name);
        source.cell = index >= 0 ? row.cells[index] : csv::Cell{"", row.line, 1};
        source.where = position(table.file, source.cell);
        for (const auto& o : overrides)
            if (o.key == column.name) apply_override(o, column.fallback, source);
        if (source.cell.text.empty()) {
            source.cell.text = column.fallback;
            if (column.fallback.empty()) continue;
        }
        source.text = source.cell.text;
        for (const WholeColumn& whole : kWholeColumns)
            if (column.name == whole.name) {
                // Checked before the conversion to int, which would overflow far outside the range.
                const double v = to_number(source);
                if (v != std::floor(v) || v < whole.low || v > whole.high)
                    fail_at(source,
                            "column '" + column.name + "': " + csv::quoted_for_message(source.text) +
                                " must be a whole number from " + std::to_string(whole.low) + " to " +
                                std::to_string(whole.high));
            }
        column.apply(target, source.text, [&] { return to_number(source); });
    }
}

std::map<std::string, std::vector<std::pair<TrampolineSpec, csv::Row>>> read_scenes(
    const std::filesystem::path& path, const std::vector<Override>& overrides) {
    const csv::Table table = csv::read_file(path);
    check_header(table, scene_columns(), {"scene"});
    std::map<std::string, std::vector<std::pair<TrampolineSpec, csv::Row>>> scenes;
    UniqueNames names("scene", /*repeats_allowed=*/true);  // one row per trampoline
    for (const auto& row : table.rows) {
        const csv::Cell& name = key_cell(table, row, "scene");
        require_name(name, table.file, "scene");
        names.add(name, table.file);
        TrampolineSpec t;
        fill(t, table, row, scene_columns(), overrides);
        // Domain checks with the row's position: validate_scene would only name the trampoline.
        Scene one;
        one.trampolines = {t};
        try {
            validate_scene(one);
        } catch (const InvalidParameter& e) {
            throw InputError(cell_position(table, row, e.parameter(), overrides) + ": scene " +
                             csv::quoted_for_message(name.text) + ": " + e.rule());
        }
        scenes[name.text].push_back({t, row});
    }
    return scenes;
}

// A case name becomes OUT/<case>/: an identifier, not one of the names at the top of OUT, and
// unique ignoring letter case (core/identifier.hpp).
void check_case_name(const csv::Table& table, const csv::Cell& name, UniqueNames& names) {
    require_name(name, table.file, "case");
    if (is_reserved_output_name(name.text))
        throw InputError(position(table.file, name) + ": case " + csv::quoted_for_message(name.text) +
                         " is not a valid name: tramp writes a file or folder of that name at the top of the output "
                         "folder");
    names.add(name, table.file);
}

}  // namespace

bool CaseSpec::has_tag(const std::string& tag) const { return std::find(tags.begin(), tags.end(), tag) != tags.end(); }

std::vector<std::string> physical_parameters() {
    std::vector<std::string> names;
    for (const auto& c : scene_columns())
        if (c.physical) names.push_back(c.name);
    for (const auto& c : case_columns())
        if (c.physical) names.push_back(c.name);
    return names;
}

std::vector<std::string> known_engines() {
    std::vector<std::string> names;
    for (const EngineTraits& e : kEngines) names.emplace_back(e.name);
    return names;
}

CaseSpec CaseSpec::as_run_by(const std::string& engine) const {
    CaseSpec run_as = *this;
    run_as.variants.clear();
    for (const auto& v : variants)
        if (v.engine == engine) {
            run_as.scene = v.scene;
            run_as.run = v.run;
        }
    return run_as;
}

std::string Override::text() const {
    const char* op_text = op == OverrideOp::set ? "=" : op == OverrideOp::scale ? "*=" : "~=";
    return (engine.empty() ? "" : engine + ":") + key + op_text + value;
}

Override parse_override(const std::string& text) {
    Override o;
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq + 1 == text.size())
        throw InputError("--set " + text + ": expected KEY=VALUE, KEY*=FACTOR, ENGINE:KEY=VALUE or ENGINE:KEY*=FACTOR");
    std::string target = text.substr(0, eq);
    o.value = text.substr(eq + 1);
    if (!target.empty() && target.back() == '*') {
        o.op = OverrideOp::scale;
        target.pop_back();
    }
    if (const auto colon = target.find(':'); colon != std::string::npos) {
        o.engine = target.substr(0, colon);
        target = target.substr(colon + 1);
        if (!is_engine(o.engine))
            throw InputError("--set " + text + ": unknown engine " + csv::quoted_for_message(o.engine) +
                             " (known: " + engine_list() + "; the converged truth and the baseline keep the scene)");
    }
    o.key = target;
    if (o.key.empty())
        throw InputError("--set " + text + ": expected KEY=VALUE, KEY*=FACTOR, ENGINE:KEY=VALUE or ENGINE:KEY*=FACTOR");
    if (o.op == OverrideOp::scale) override_amount(o);  // a factor must be a number before anything runs
    return o;
}

const CaseSpec& CaseLibrary::find(const std::string& name) const {
    for (const auto& c : cases)
        if (c.name == name) return c;
    throw InputError("unknown case " + csv::quoted_for_message(name) + " in " + (folder / "cases.csv").string());
}

namespace {

struct SplitOverrides {
    std::vector<Override> scene, case_row;
};

// `--set` keys go to the table that has the column; a key neither has is bad input naming the flag.
SplitOverrides split_overrides(const std::vector<Override>& overrides) {
    SplitOverrides split;
    for (const auto& o : overrides) {
        if (find_column(scene_columns(), o.key))
            split.scene.push_back(o);
        else if (find_column(case_columns(), o.key))
            split.case_row.push_back(o);
        else
            throw InputError("--set " + o.text() + ": unknown key " + csv::quoted_for_message(o.key));
    }
    return split;
}

// One row of cases.csv on its scene's trampolines, every column checked: an InputError names the
// cell (or the --set flag) that is wrong.
CaseSpec case_of_row(const csv::Table& table, const csv::Row& row, const csv::Cell& name, const csv::Cell& scene_cell,
                     const std::vector<std::pair<TrampolineSpec, csv::Row>>& scene_rows,
                     const std::vector<Override>& case_overrides) {
    CaseDraft draft;
    draft.spec.name = name.text;
    draft.spec.scene_name = scene_cell.text;
    for (const auto& [trampoline, scene_row] : scene_rows) draft.spec.scene.trampolines.push_back(trampoline);
    fill(draft, table, row, case_columns(), case_overrides);
    auto fail = [&](const std::string& column, const std::string& what) {
        throw InputError(cell_position(table, row, column, case_overrides) + ": case " +
                         csv::quoted_for_message(name.text) + ": " + what);
    };
    if (draft.ball.mass < 0) fail("ball_mass", "ball_mass must be >= 0 (0 means no ball)");
    if (draft.ball.mass > 0) draft.spec.scene.ball = draft.ball;
    for (const auto& engine : draft.spec.engines) {
        if (!is_engine(engine))
            fail("engines", "unknown engine " + csv::quoted_for_message(engine) + " (known: " + engine_list() + ")");
    }
    // Each engine writes OUT/<case>/<engine>/: one run of it per case.
    for (auto e = draft.spec.engines.begin(); e != draft.spec.engines.end(); ++e)
        if (std::find(draft.spec.engines.begin(), e, *e) != e)
            fail("engines", "engine " + csv::quoted_for_message(*e) + " is listed twice");
    const RunSettings& run = draft.spec.run;
    if (!(run.dt > 0)) fail("dt", "dt must be > 0");
    if (!(run.duration > 0)) fail("duration", "duration must be > 0");
    if (!(run.tolerance > 0 && run.tolerance <= kLoosestTolerance))
        fail("tolerance", "tolerance must be > 0 and <= " + csv::format_number(kLoosestTolerance));
    const auto integrators = integrator_names();
    if (std::find(integrators.begin(), integrators.end(), run.integrator) == integrators.end()) {
        std::string known;
        for (const auto& i : integrators) known += (known.empty() ? "" : ", ") + i;
        fail("integrator", "unknown integrator " + csv::quoted_for_message(run.integrator) + " (known: " + known + ")");
    }
    try {
        validate_scene(draft.spec.scene);
    } catch (const InvalidParameter& e) {
        fail(e.parameter(), e.what());
    }
    return std::move(draft.spec);
}

}  // namespace

namespace {

// What one engine's run of a case sees: the unscoped overrides, then (for an engine) its own.
std::vector<Override> overrides_seen_by(const std::vector<Override>& overrides, const std::string& engine) {
    std::vector<Override> seen;
    for (const auto& o : overrides)
        if (o.engine.empty()) seen.push_back(o);
    if (engine.empty()) return seen;
    for (const auto& o : overrides)
        if (o.engine == engine) {
            if (o.key == "engines" || o.key == "tags" || o.key == "description")
                throw InputError("--set " + o.text() + ": an engine's --set changes its scene, not " +
                                 csv::quoted_for_message(o.key));
            seen.push_back(o);
        }
    return seen;
}

// The engines a scoped --set names, in the order first named.
std::vector<std::string> scoped_engines(const std::vector<Override>& overrides) {
    std::vector<std::string> engines;
    for (const auto& o : overrides)
        if (!o.engine.empty() && std::find(engines.begin(), engines.end(), o.engine) == engines.end())
            engines.push_back(o.engine);
    return engines;
}

// The cases of cases.csv that `selected` asks for (empty: all), every row's name checked.
struct CaseRow {
    const csv::Row* row;
    const csv::Cell* name;
    const csv::Cell* scene;
};

std::vector<CaseRow> selected_rows(const csv::Table& table, const std::vector<std::string>& selected) {
    std::vector<CaseRow> rows;
    std::set<std::string> seen;
    UniqueNames case_names("case");
    for (const auto& row : table.rows) {
        const csv::Cell& name = key_cell(table, row, "case");
        check_case_name(table, name, case_names);
        seen.insert(name.text);
        const csv::Cell& scene_cell = key_cell(table, row, "scene");
        if (selected.empty() || std::find(selected.begin(), selected.end(), name.text) != selected.end())
            rows.push_back({&row, &name, &scene_cell});
    }
    for (const auto& name : selected)
        if (!seen.count(name)) throw InputError("unknown case " + csv::quoted_for_message(name) + " in " + table.file);
    return rows;
}

// Every selected case as `overrides` leave it.
std::vector<CaseSpec> cases_under(const std::filesystem::path& folder, const csv::Table& table,
                                  const std::vector<CaseRow>& rows, const std::vector<Override>& overrides) {
    const SplitOverrides split = split_overrides(overrides);
    const auto scenes = read_scenes(folder / "scenes.csv", split.scene);
    std::vector<CaseSpec> cases;
    for (const auto& r : rows) {
        const auto scene = scenes.find(r.scene->text);
        if (scene == scenes.end())
            throw InputError(position(table.file, *r.scene) + ": unknown scene " +
                             csv::quoted_for_message(r.scene->text) + "");
        cases.push_back(case_of_row(table, *r.row, *r.name, *r.scene, scene->second, split.case_row));
    }
    return cases;
}

}  // namespace

CaseLibrary load_cases(const std::filesystem::path& folder, const std::vector<Override>& overrides,
                       const std::vector<std::string>& selected) {
    const csv::Table table = csv::read_file(folder / "cases.csv");
    check_header(table, case_columns(), {"case", "scene"});
    const std::vector<CaseRow> rows = selected_rows(table, selected);
    CaseLibrary library;
    library.folder = folder;
    library.cases = cases_under(folder, table, rows, overrides_seen_by(overrides, ""));
    // An engine's --set plants a defect in that engine's run alone: a variant of each case it runs.
    for (const auto& engine : scoped_engines(overrides)) {
        const std::vector<CaseSpec> planted = cases_under(folder, table, rows, overrides_seen_by(overrides, engine));
        bool runs_it = false;
        for (std::size_t i = 0; i < planted.size(); ++i) {
            CaseSpec& c = library.cases[i];
            if (std::find(c.engines.begin(), c.engines.end(), engine) == c.engines.end()) continue;
            c.variants.push_back({engine, planted[i].scene, planted[i].run});
            runs_it = true;
        }
        if (!runs_it) {
            const auto first =
                std::find_if(overrides.begin(), overrides.end(), [&](const Override& o) { return o.engine == engine; });
            throw InputError("--set " + first->text() + ": no selected case runs engine " +
                             csv::quoted_for_message(engine));
        }
    }
    return library;
}

}  // namespace tramp
