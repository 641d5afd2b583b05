#include "tables/truth_table.hpp"

#include "tables/csv.hpp"
#include "tables/table_reader.hpp"

namespace tramp {

namespace {

const std::vector<std::string> kRequired = {"case",        "metric", "value",       "error_estimate", "observed_order",
                                            "predictable", "reason", "phase_begin", "horizon"};
const std::array<std::string, 4> kRunColumns = {"value_h", "value_h2", "value_h4", "value_nudged"};
const std::array<std::string, 2> kIndependentColumns = {"independent", "independent_error"};

std::string number(const std::optional<double>& v) { return v ? csv::format_number(*v) : std::string(); }

}  // namespace

void write_truth(const std::filesystem::path& path, const std::vector<TruthRow>& rows) {
    std::vector<std::string> header = kRequired;
    header.insert(header.end(), kRunColumns.begin(), kRunColumns.end());
    header.insert(header.end(), kIndependentColumns.begin(), kIndependentColumns.end());
    std::vector<std::vector<std::string>> out;
    for (const auto& r : rows)
        out.push_back({r.case_name, r.metric, csv::format_number(r.value), csv::format_number(r.error_estimate),
                       number(r.observed_order), r.predictable ? "1" : "0", r.reason, number(r.phase_begin),
                       csv::format_number(r.horizon), number(r.runs[0]), number(r.runs[1]), number(r.runs[2]),
                       number(r.runs[3]), number(r.independent), number(r.independent_error)});
    csv::write_file_atomic(path, header, out);
}

std::vector<TruthRow> read_truth(const std::filesystem::path& path) {
    const TableReader t(path, kRequired);
    std::vector<TruthRow> rows;
    for (std::size_t i = 0; i < t.size(); ++i) {
        TruthRow r;
        r.case_name = t.name(i, "case", "case");
        r.metric = t.text(i, "metric");
        r.value = t.number(i, "value");
        r.error_estimate = t.number(i, "error_estimate");
        r.observed_order = t.optional_number(i, "observed_order");
        r.predictable = t.integer(i, "predictable") == 1;
        r.reason = t.text(i, "reason");
        r.phase_begin = t.optional_number(i, "phase_begin");
        r.horizon = t.number(i, "horizon");
        for (std::size_t run = 0; run < kRunColumns.size(); ++run)
            if (t.table().column(kRunColumns[run]) >= 0) r.runs[run] = t.optional_number(i, kRunColumns[run]);
        if (t.table().column(kIndependentColumns[0]) >= 0) r.independent = t.optional_number(i, kIndependentColumns[0]);
        if (t.table().column(kIndependentColumns[1]) >= 0)
            r.independent_error = t.optional_number(i, kIndependentColumns[1]);
        rows.push_back(std::move(r));
    }
    return rows;
}

}  // namespace tramp
