// The optional study tables: work_precision.csv (tramp sweep), bench.csv (tramp bench) and
// stability_map.csv. Only the columns the charts use are required.
#include "reports/run_data.hpp"
#include "tables/table_reader.hpp"
#include "tables/case_table.hpp"

namespace tramp::reports {

std::vector<WorkPrecisionPoint> load_work_precision(const std::filesystem::path& path) {
    const TableReader t(path, {"case", "engine", "integrator", "dt", "cpu_seconds", "metric", "error"});
    std::vector<WorkPrecisionPoint> points;
    for (std::size_t i = 0; i < t.size(); ++i)
        points.push_back({t.text(i, "case"), t.text(i, "engine"), t.text(i, "integrator"), t.text(i, "metric"),
                          t.number(i, "dt"), t.number(i, "cpu_seconds"), t.number(i, "error")});
    return points;
}

std::vector<BenchPoint> load_bench(const std::filesystem::path& path) {
    const TableReader t(
        path, {"engine", "integrator", "n", "threads", "contact", "steps", "seconds", "node_steps_per_second"});
    std::vector<BenchPoint> points;
    for (std::size_t i = 0; i < t.size(); ++i)
        points.push_back({t.text(i, "engine"), t.text(i, "integrator"), t.integer(i, "n"), t.integer(i, "threads"),
                          t.integer(i, "contact"), t.integer(i, "steps"), t.number(i, "seconds"),
                          t.number(i, "node_steps_per_second")});
    return points;
}

std::vector<StabilityPoint> load_stability(const std::filesystem::path& path) {
    const TableReader t(path, {"case", "integrator", "contact_stiffness", "dt_estimate", "dt_largest_stable"});
    std::vector<StabilityPoint> points;
    const bool with_dt = t.table().column("dt") >= 0, with_capped = t.table().column("capped") >= 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        StabilityPoint p{t.text(i, "case"), t.text(i, "integrator"), t.number(i, "contact_stiffness"),
                         t.number(i, "dt_estimate"), t.number(i, "dt_largest_stable")};
        if (with_dt) p.dt = t.number(i, "dt");
        if (with_capped) {
            const csv::Cell& capped = t.table().rows[i].cells[static_cast<std::size_t>(t.table().column("capped"))];
            if (capped.text != "0" && capped.text != "1")
                throw InputError(t.table().file + ":" + std::to_string(capped.line) + ":" +
                                 std::to_string(capped.column) +
                                 ": column 'capped': " + csv::quoted_for_message(capped.text) + " is not 0 or 1");
            p.capped = capped.text == "1";
        }
        points.push_back(p);
    }
    return points;
}

}  // namespace tramp::reports
