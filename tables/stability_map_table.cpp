#include "tables/stability_map_table.hpp"

#include "core/input_error.hpp"
#include "tables/case_table.hpp"
#include "tables/csv.hpp"
#include "tables/table_reader.hpp"

namespace tramp {

namespace {

const std::vector<std::string> kColumns = {
    "case", "integrator", "contact_stiffness", "dt", "duration", "dt_estimate", "dt_largest_stable", "ratio", "capped"};
const std::vector<std::string> kRequired = {"case", "integrator", "contact_stiffness", "dt_estimate",
                                            "dt_largest_stable"};

// 0 or 1, else InputError "<file>:<line>:<column>: column 'capped': '<text>' is not 0 or 1".
bool capped(const TableReader& t, std::size_t row) {
    const csv::Cell& cell = t.table().rows[row].cells[static_cast<std::size_t>(t.table().column("capped"))];
    if (cell.text != "0" && cell.text != "1")
        throw InputError(t.table().file + ":" + std::to_string(cell.line) + ":" + std::to_string(cell.column) +
                         ": column 'capped': " + csv::quoted_for_message(cell.text) + " is not 0 or 1");
    return cell.text == "1";
}

}  // namespace

void write_stability_map(const std::filesystem::path& path, const std::vector<StabilityRow>& rows) {
    std::vector<std::vector<std::string>> out;
    for (const auto& p : rows)
        out.push_back({p.case_name, p.integrator, csv::format_number(p.contact_stiffness), csv::format_number(p.dt),
                       csv::format_number(p.duration), csv::format_number(p.dt_estimate),
                       csv::format_number(p.dt_largest_stable), csv::format_number(p.ratio()), p.capped ? "1" : "0"});
    csv::write_file_atomic(path, kColumns, out);
}

std::vector<StabilityRow> read_stability_map(const std::filesystem::path& path) {
    const TableReader t(path, kRequired);
    const bool with_dt = t.table().column("dt") >= 0, with_duration = t.table().column("duration") >= 0,
               with_capped = t.table().column("capped") >= 0;
    std::vector<StabilityRow> rows;
    for (std::size_t i = 0; i < t.size(); ++i) {
        StabilityRow p;
        p.case_name = t.text(i, "case");
        p.integrator = t.text(i, "integrator");
        p.contact_stiffness = t.number(i, "contact_stiffness");
        p.dt_estimate = t.number(i, "dt_estimate");
        p.dt_largest_stable = t.number(i, "dt_largest_stable");
        if (with_dt) p.dt = t.number(i, "dt");
        if (with_duration) p.duration = t.number(i, "duration");
        if (with_capped) p.capped = capped(t, i);
        rows.push_back(std::move(p));
    }
    return rows;
}

}  // namespace tramp
