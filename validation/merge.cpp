#include "validation/merge.hpp"

#include "core/engine_names.hpp"
#include "core/input_error.hpp"
#include "runs/run_info.hpp"
#include "runs/runner.hpp"
#include "tables/case_table.hpp"
#include "tables/check_table.hpp"
#include "tables/csv.hpp"
#include "tables/diagnosis_table.hpp"
#include "tables/failure_table.hpp"
#include "tables/metric_table.hpp"
#include "tables/output_paths.hpp"
#include "tables/truth_table.hpp"
#include "validation/coverage.hpp"
#include "validation/junit.hpp"

#include <algorithm>
#include <climits>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

namespace tramp {

namespace fs = std::filesystem;

namespace {

// The tables at the top of a folder that hold rows of cases, each read and written through its
// one reader and writer (tables/): a row that does not read is bad input before anything is
// written, and csv::format_number's text reads back as the same double, so the merged tables hold
// their parts' rows byte for byte. metrics.csv is what makes a folder a run's; the others are
// there or not depending on the command. A case's diagnosis reads that case's checks and runs
// alone, so its rows merge like any other. In name order, the order a folder's cases are gathered in.
constexpr const char* kRowTables[] = {"checks.csv", "diagnosis.csv", "failures.csv", "metrics.csv", "truth.csv"};

// A folder in a message, whole: what tells shard folders apart is often their tail, which
// csv::quoted_for_message would cut. Control characters still may not break the line.
std::string quoted(const fs::path& p) {
    std::string text = "'";
    for (const char c : p.string()) text += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
    return text + "'";
}

std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in && !in.eof()) throw InputError(path.string() + ": cannot read");
    return text.str();
}

struct Folder {
    fs::path dir;
    std::map<std::string, std::string> info;  // run_info.csv
    std::map<std::string, std::vector<std::string>> headers;  // the columns of those of kRowTables present
    std::vector<MetricRow> metrics;
    std::vector<FailureRow> failures;
    std::vector<CheckRow> checks;
    std::vector<TruthRow> truth;
    std::vector<DiagnosisRow> diagnosis;
    std::optional<std::vector<CoverageRow>> coverage;  // coverage.csv, written by validate
    std::vector<std::string> cases;  // every case any of its tables names, first seen first
};

std::vector<std::string> header_of(const fs::path& path) {
    std::vector<std::string> names;
    try {
        for (const auto& cell : csv::read_file(path).header) names.push_back(cell.text);
    } catch (const csv::Error& e) {
        throw InputError(e.what());
    }
    return names;
}

void read_info(Folder& f) {
    try {
        const csv::Table info = csv::read_file(f.dir / "run_info.csv");
        const int key = info.column("key"), value = info.column("value");
        if (key < 0 || value < 0)
            throw InputError((f.dir / "run_info.csv").string() + ":1:1: expected columns key,value");
        for (const auto& row : info.rows) f.info[row.cells[key].text] = row.cells[value].text;
    } catch (const csv::Error& e) {
        throw InputError(e.what());
    }
    for (const char* key : kMergeKeys)
        if (!f.info.count(key))
            throw InputError("merge: " + quoted(f.dir / "run_info.csv") + " has no " + key +
                             " (written by an older tramp: rerun it)");
}

// Reads the row table `name` of `f` into `rows` when the folder has it, its cases into f.cases.
template <typename Row, typename Read>
void read_rows(Folder& f, const char* name, std::vector<Row>& rows, Read read) {
    const fs::path path = f.dir / name;
    if (!fs::exists(path)) return;
    f.headers.emplace(name, header_of(path));
    rows = read(path);
    for (const auto& row : rows)
        if (std::find(f.cases.begin(), f.cases.end(), row.case_name) == f.cases.end()) f.cases.push_back(row.case_name);
}

Folder read_folder(const fs::path& dir) {
    if (!fs::is_directory(dir)) throw InputError("merge: " + quoted(dir) + " is not a folder");
    Folder f{dir, {}, {}, {}, {}, {}, {}, {}, {}, {}};
    for (const char* required : {"run_info.csv", "metrics.csv"})
        if (!fs::exists(dir / required))
            throw InputError("merge: " + quoted(dir) + " has no " + required +
                             " (not the output of tramp run or validate)");
    read_info(f);
    read_rows(f, "checks.csv", f.checks, read_check_rows);
    read_rows(f, "diagnosis.csv", f.diagnosis, load_diagnosis);
    read_rows(f, "failures.csv", f.failures, read_failures);
    read_rows(f, "metrics.csv", f.metrics, read_metrics);
    read_rows(f, "truth.csv", f.truth, read_truth);
    if (fs::exists(dir / "coverage.csv")) f.coverage = read_coverage(dir / "coverage.csv");
    return f;
}

// Everything that makes folders not belong together, found before anything is written.
void refuse_mismatches(const std::vector<Folder>& folders, const fs::path& out) {
    std::error_code ec;
    const fs::path target = fs::weakly_canonical(out, ec);
    for (const auto& f : folders)
        if (!ec && fs::weakly_canonical(f.dir, ec) == target)
            throw InputError("merge: --out " + quoted(out) + " is one of the folders merged");
    const Folder& first = folders.front();
    std::map<std::string, const Folder*> owner;
    for (const auto& f : folders) {
        for (const char* key : kMergeKeys)
            if (f.info.at(key) != first.info.at(key))
                throw InputError("merge: " + quoted(first.dir) + " and " + quoted(f.dir) + " differ in " + key + " (" +
                                 csv::quoted_for_message(first.info.at(key)) + " against " +
                                 csv::quoted_for_message(f.info.at(key)) + ")");
        for (const char* name : kRowTables) {
            const bool here = f.headers.count(name), there = first.headers.count(name);
            if (here != there)
                throw InputError("merge: " + quoted((here ? f : first).dir) + " has " + name + " and " +
                                 quoted((here ? first : f).dir) + " has none");
            if (here && f.headers.at(name) != first.headers.at(name))
                throw InputError("merge: " + quoted(f.dir / name) + " and " + quoted(first.dir / name) +
                                 " have different columns");
        }
        if (f.coverage.has_value() != first.coverage.has_value())
            throw InputError("merge: " + quoted((f.coverage ? f : first).dir) + " has coverage.csv and " +
                             quoted((f.coverage ? first : f).dir) + " has none");
        for (const auto& c : f.cases) {
            const auto [it, fresh] = owner.emplace(c, &f);
            if (!fresh)
                throw InputError("merge: case " + csv::quoted_for_message(c) + " is in both " +
                                 quoted(it->second->dir) + " and " + quoted(f.dir));
        }
    }
}

// Where a row goes in the merged table: the order one run over all the cases writes. Rows of a
// case follow its row in cases.csv (the tables are the same in every folder); metrics.csv's
// `converged` rows (validate appends the truths after the jobs) come after all others; checks.csv
// rows follow their check's row in cases/checks.csv (the order validate judges them in), and the
// checks validate makes by rule follow them, a case's together.
class RowOrder {
public:
    explicit RowOrder(const fs::path& tables) {
        for (const auto& row : rows_of(tables / "cases.csv", {"case"}))
            cases_.emplace(row[0], static_cast<int>(cases_.size()));
        for (const auto& row : rows_of(tables / "checks.csv", {"case", "metric", "reference", "candidate"}))
            checks_.emplace(row, static_cast<int>(checks_.size()));
    }

    using Key = std::tuple<int, int, std::string>;  // (group, place, case): smaller first

    Key of(const MetricRow& m) const {
        return {source_id(m.engine) == SourceId::converged ? 1 : 0, case_place(m.case_name), m.case_name};
    }
    // A check validate made by rule (docs/metrics.md#the-independent-truth) comes after every row
    // of checks.csv, with its case's in cases.csv order.
    Key of(const CheckRow& c) const {
        const auto it = checks_.find({c.case_name, c.metric, c.reference, c.candidate});
        return it == checks_.end() ? Key{1, case_place(c.case_name), c.case_name} : Key{0, it->second, c.case_name};
    }
    template <typename Row>
    Key of(const Row& row) const {
        return {0, case_place(row.case_name), row.case_name};
    }

private:
    static std::string cell(const csv::Table& t, const csv::Row& row, std::string_view column) {
        const int i = t.column(column);
        return i < 0 ? std::string() : row.cells[static_cast<std::size_t>(i)].text;
    }
    // The named columns of every row of a table, none when the file or a column is not there.
    static std::vector<std::vector<std::string>> rows_of(const fs::path& path,
                                                         const std::vector<std::string>& columns) {
        std::vector<std::vector<std::string>> rows;
        if (!fs::exists(path)) return rows;
        try {
            const csv::Table t = csv::read_file(path);
            for (const auto& c : columns)
                if (t.column(c) < 0) return rows;
            for (const auto& row : t.rows) {
                std::vector<std::string> cells;
                for (const auto& c : columns) cells.push_back(cell(t, row, c));
                rows.push_back(std::move(cells));
            }
        } catch (const csv::Error& e) {
            throw InputError(e.what());
        }
        return rows;
    }

    int case_place(const std::string& case_name) const {
        const auto it = cases_.find(case_name);
        return it == cases_.end() ? INT_MAX : it->second;
    }

    std::map<std::string, int> cases_;
    std::map<std::vector<std::string>, int> checks_;
};

// All rows of one table, every folder's, in RowOrder; rows with the same key keep their folder's order.
template <typename Row>
std::vector<Row> merged(const std::vector<Folder>& folders, std::vector<Row> Folder::*table, const RowOrder& order) {
    std::vector<std::pair<RowOrder::Key, const Row*>> keyed;
    for (const auto& f : folders)
        for (const auto& row : f.*table) keyed.emplace_back(order.of(row), &row);
    std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Row> rows;
    for (const auto& [key, row] : keyed) rows.push_back(*row);
    return rows;
}

// OUT/<case>/... from one folder: ball.csv, snapshots.csv, frames/, whatever the run wrote there.
void copy_case_files(const fs::path& from, const fs::path& out, const std::string& case_name) {
    const fs::path source = from / case_name;
    if (!fs::is_directory(source)) return;
    for (const auto& entry : fs::recursive_directory_iterator(source)) {
        if (!entry.is_regular_file()) continue;
        if (entry.path().filename().string().find(".tmp-") != std::string::npos) continue;  // another run's leftover
        fs::path target = output_path(out, {case_name});
        for (const auto& part : entry.path().lexically_relative(source)) target = output_path(target, {part.string()});
        fs::create_directories(target.parent_path());
        csv::write_text_atomic(target, read_bytes(entry.path()));
    }
}

}  // namespace

void merge_outputs(const std::vector<fs::path>& inputs, const fs::path& out, const std::string& command) {
    if (inputs.empty()) throw InputError("merge: no folder to merge");
    std::vector<Folder> folders;
    for (const auto& dir : inputs) folders.push_back(read_folder(dir));
    refuse_mismatches(folders, out);
    const Folder& first = folders.front();
    const RowOrder order(first.dir / "cases");

    prepare_output_folder(out);
    for (const auto& f : folders)
        for (const auto& c : f.cases) copy_case_files(f.dir, out, c);
    fs::create_directories(output_path(out, {"cases"}));
    for (const char* table : kCaseTableFiles)
        if (fs::exists(first.dir / "cases" / table))
            csv::write_text_atomic(output_path(out, {"cases", table}), read_bytes(first.dir / "cases" / table));
    const auto has = [&](const char* table) { return first.headers.count(table) > 0; };
    const std::vector<CheckRow> checks = merged(folders, &Folder::checks, order);
    const std::vector<FailureRow> failures = merged(folders, &Folder::failures, order);
    write_metrics(output_path(out, {"metrics.csv"}), merged(folders, &Folder::metrics, order));
    if (has("failures.csv")) write_failures(output_path(out, {"failures.csv"}), failures);
    if (has("checks.csv")) write_check_rows(output_path(out, {"checks.csv"}), checks);
    if (has("truth.csv")) write_truth(output_path(out, {"truth.csv"}), merged(folders, &Folder::truth, order));
    if (has("diagnosis.csv"))
        write_diagnosis(output_path(out, {"diagnosis.csv"}), merged(folders, &Folder::diagnosis, order));
    if (first.coverage) {
        std::vector<CoverageRow> coverage;
        for (const auto& f : folders) coverage = united(coverage, *f.coverage);
        write_coverage(output_path(out, {"coverage.csv"}), coverage);
    }

    // run_info: the fields every folder shares, this command, and the latest date (the results
    // are as old as their newest part).
    std::map<std::string, std::string> info = first.info;
    info["command"] = command;
    for (const auto& f : folders)
        if (f.info.count("date_utc") && f.info.at("date_utc") > info["date_utc"])
            info["date_utc"] = f.info.at("date_utc");
    std::string parts;
    for (const auto& f : folders)
        parts += (parts.empty() ? "" : " | ") + (f.info.count("command") ? f.info.at("command") : "");
    info["merged_commands"] = parts;
    std::vector<std::vector<std::string>> rows;
    for (const char* key : {"command", "date_utc", "git_commit", "bullet_version", "mujoco_version", "case_tables",
                            "overrides", "merged_commands"})
        if (info.count(key)) rows.push_back({key, info.at(key)});
    for (const auto& [key, value] : info)
        if (std::none_of(rows.begin(), rows.end(), [&](const auto& r) { return r[0] == key; }))
            rows.push_back({key, value});
    csv::write_file_atomic(output_path(out, {"run_info.csv"}), {"key", "value"}, rows);

    if (has("checks.csv")) write_junit(out, checks, failures);
}

}  // namespace tramp
