#include "tables/diagnosis_table.hpp"

#include "core/engine_names.hpp"
#include "tables/csv.hpp"
#include "tables/table_reader.hpp"

#include <algorithm>
#include <cstdio>

namespace tramp {

namespace {

const std::vector<std::string> kColumns = {"case",      "suspect", "agrees",    "disagrees",
                                           "parameter", "factor",  "explained", "unbacked"};

// A ';'-joined list of sources (engines, converged, baseline), or none when one is not a source.
std::optional<std::vector<std::string>> parse_sources(std::string_view text) {
    std::vector<std::string> names;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = std::min(text.find(';', start), text.size());
        const std::string name(text.substr(start, end - start));
        if (!lineage_of(name)) return std::nullopt;
        names.push_back(name);
        start = end + 1;
    }
    return names;
}

// The ';'-joined lines of `unbacked`, none for an empty cell.
std::vector<std::string> unbacked_list(const std::string& cell) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < cell.size()) {
        const std::size_t end = std::min(cell.find(';', start), cell.size());
        lines.push_back(cell.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

std::string optional_text(const std::optional<double>& value) {
    return value ? csv::format_number(*value) : std::string();
}

// Five significant digits: a factor of 1.0099 must not read as 1.01.
std::string short_number(double value, const char* format = "%.5g") {
    char text[32];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

// What no factor backs, as the row lists it.
std::string unbacked_text(const DiagnosisRow& r) {
    std::string text;
    for (const auto& u : r.unbacked) text += (text.empty() ? "" : ", ") + u;
    return text;
}

std::string explanation(const DiagnosisRow& r) {
    if (r.parameter.empty() && !r.unbacked.empty()) return "no factor backed — " + unbacked_text(r);
    if (r.parameter.empty())
        return r.suspect.empty()
            ? ""
            : "not attributed (no failed validation check with a derivative, steady at the case's dt)";
    const std::string rest = r.unbacked.empty() ? "" : "; set apart: " + unbacked_text(r);
    const std::string candidate = r.parameter + " ×" + short_number(r.factor.value_or(1)) + " (explains " +
        short_number(100 * r.explained.value_or(0), "%.3g") + "%)";
    return (r.explains() ? candidate
                         : "no parameter explains it — a defect in a law or in the code (closest: " + candidate + ")") +
        rest;
}

std::string who(const std::vector<std::string>& suspect) {
    const Lineage* first = lineage_of(suspect.front());
    const bool shared = std::all_of(suspect.begin(), suspect.end(),
                                    [&](const std::string& s) { return lineage_of(s)->code == first->code; });
    if (suspect.size() == 1) return suspect.front() + " (" + std::string(first->code) + ")";
    if (shared) return spoken_list(suspect) + ", which share " + std::string(first->code) + ",";
    return spoken_list(suspect);
}

// A suspect that observes its runs itself, against sources that all read the shared observation:
// either it is wrong or that observation is, and the consensus cannot tell which (a defect there
// moves all of them alike, docs/engines.md#lineage).
std::string shared_observation(const std::vector<std::string>& suspect) {
    const bool own = std::any_of(suspect.begin(), suspect.end(),
                                 [](const std::string& s) { return lineage_of(s)->own_observation; });
    return own ? " — or the observation all of these share (runs/metrics, runs/static_problem, core/observables) is "
                 "wrong, which only a source observing for itself sees"
               : "";
}

// The names of every row's `disagrees`, each once, in the order first named.
std::vector<std::string> all_disagreeing(const std::vector<const DiagnosisRow*>& rows) {
    std::vector<std::string> names;
    for (const auto* r : rows)
        for (const auto& n : r->disagrees)
            if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    return names;
}

}  // namespace

std::string diagnosis_paragraph(const std::vector<const DiagnosisRow*>& rows) {
    std::vector<std::string> cases;
    for (const auto* r : rows) cases.push_back(r->case_name + ": " + explanation(*r));
    const std::string count = std::to_string(rows.size()) + (rows.size() == 1 ? " case" : " cases");
    std::string text;
    if (rows.front()->suspect.empty()) {
        text = "No consensus in " + count + ": " + spoken_list(all_disagreeing(rows)) + " disagree among themselves";
        for (const auto* r : rows) text += "; " + r->case_name;
        return text + ".";
    }
    // A suspect no source voted against failed a figure known by hand alone (consensus.hpp's
    // against_stated): it is named as failing that figure, not as disagreeing with nobody.
    const std::string verb_s = rows.front()->suspect.size() == 1 ? "s" : "";
    const std::vector<std::string> against = all_disagreeing(rows);
    text = who(rows.front()->suspect) +
        (against.empty() ? " fail" + verb_s + " a value stated by hand"
                         : " disagree" + verb_s + " with " + spoken_list(against)) +
        " in " + count + (against.empty() ? "" : shared_observation(rows.front()->suspect));
    for (const auto& c : cases) text += "; " + c;
    return text + ".";
}

std::string spoken_list(const std::vector<std::string>& names) {
    std::string text;
    for (std::size_t i = 0; i < names.size(); ++i)
        text += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
    return text;
}

void write_diagnosis(const std::filesystem::path& path, const std::vector<DiagnosisRow>& rows) {
    std::vector<std::vector<std::string>> cells;
    for (const auto& r : rows)
        cells.push_back({r.case_name, csv::joined(r.suspect, ";"), csv::joined(r.agrees, ";"),
                         csv::joined(r.disagrees, ";"), r.parameter, optional_text(r.factor),
                         optional_text(r.explained), csv::joined(r.unbacked, ";")});
    csv::write_file_atomic(path, kColumns, cells);
}

std::vector<DiagnosisRow> load_diagnosis(const std::filesystem::path& path) {
    const TableReader reader(path, kColumns);
    std::vector<DiagnosisRow> rows;
    for (std::size_t i = 0; i < reader.size(); ++i) {
        DiagnosisRow r;
        r.case_name = reader.name(i, "case", "case");
        r.suspect = reader.word(i, "suspect", parse_sources, "list of engines");
        r.agrees = reader.word(i, "agrees", parse_sources, "list of engines");
        r.disagrees = reader.word(i, "disagrees", parse_sources, "list of engines");
        r.parameter = reader.text(i, "parameter");
        r.factor = reader.optional_number(i, "factor");
        r.explained = reader.optional_number(i, "explained");
        r.unbacked = unbacked_list(reader.text(i, "unbacked"));
        rows.push_back(std::move(r));
    }
    return rows;
}

std::vector<std::vector<const DiagnosisRow*>> rows_by_suspect(const std::vector<DiagnosisRow>& rows) {
    std::vector<std::vector<const DiagnosisRow*>> groups;
    std::vector<const DiagnosisRow*> no_consensus;
    for (const auto& r : rows) {
        if (r.suspect.empty()) {
            no_consensus.push_back(&r);
            continue;
        }
        auto group =
            std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.front()->suspect == r.suspect; });
        if (group == groups.end())
            groups.push_back({&r});
        else
            group->push_back(&r);
    }
    if (!no_consensus.empty()) groups.push_back(no_consensus);
    return groups;
}

std::vector<std::string> diagnosis_paragraphs(const std::vector<DiagnosisRow>& rows) {
    std::vector<std::string> paragraphs;
    for (const auto& group : rows_by_suspect(rows)) paragraphs.push_back(diagnosis_paragraph(group));
    return paragraphs;
}

}  // namespace tramp
