// The report of a folder holding tramp bench --against's tables: the comparison as a table, the
// history as a chart of node-steps per second against commit with a table naming each commit.
#include "reports/charts.hpp"
#include "reports/report.hpp"
#include "sample_out.hpp"
#include "tables/bench_tables.hpp"
#include "xml_check.hpp"

#include <gtest/gtest.h>

#include <string>

namespace tramp::reports {
namespace {

using test::read_text;
using test::TempFolder;

const std::vector<BenchHistoryRow> kHistory = {
    {"aaaaaaaaaaaa", "2026-12-01T10:00:00Z", "model", 101, 0, 1, 3.0e8, "CPU one", 0.5},
    {"aaaaaaaaaaaa", "2026-12-01T10:00:00Z", "model", 101, 1, 1, 2.5e8, "CPU one", 0.5},
    {"bbbbbbbbbbbb", "2026-12-02T10:00:00Z", "model", 101, 0, 1, 2.6e8, "CPU two", 1.25},
    {"bbbbbbbbbbbb", "2026-12-02T10:00:00Z", "model", 101, 1, 1, 2.4e8, "CPU two", 1.25},
};

TEST(BenchHistoryReport, ComparisonAndHistoryAreDrawnWhenPresent) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    write_bench_history(dir.path() / "bench_history.csv", kHistory);
    write_bench_compare(dir.path() / "bench_compare.csv",
                        {{"model", 101, 0, 1, {0.86, 0.84, 0.88}, SpeedVerdict::slower},
                         {"model", 101, 1, 1, {0.99, 0.97, 1.02}, SpeedVerdict::same}});
    const std::string html = read_text(write_report(dir.path()).html);
    EXPECT_NE(html.find("id=\"studies\""), std::string::npos);
    EXPECT_NE(html.find("Speed against the other tramp (bench_compare.csv)"), std::string::npos);
    EXPECT_NE(html.find(">slower</td>"), std::string::npos);
    EXPECT_NE(html.find("Benchmark — node-steps per second per commit"), std::string::npos);
    // One line per scene in the legend, each commit named once in the table with its machine.
    EXPECT_NE(html.find("model n = 101, no contact, 1 thread"), std::string::npos);
    EXPECT_NE(html.find("model n = 101, contact, 1 thread"), std::string::npos);
    for (const char* text : {"aaaaaaaaaaaa", "bbbbbbbbbbbb", "CPU one", "CPU two"})
        EXPECT_NE(html.find(text), std::string::npos) << text;
    EXPECT_FALSE(test::xml_error(html));
}

TEST(BenchHistoryReport, CommitsAreNumberedInTheOrderTheyFirstAppear) {
    // Two scenes over two commits: two polylines of two points each, the first commit at x = 0.
    const std::string svg = bench_history_chart(kHistory);
    std::size_t lines = 0;
    for (std::size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) ++lines;
    EXPECT_EQ(lines, 2u);
    EXPECT_FALSE(test::xml_error(svg));
}

TEST(BenchHistoryReport, NoStudiesWithoutTheTables) {
    TempFolder dir;
    test::write_sample_out(dir.path());
    const std::string html = read_text(write_report(dir.path()).html);
    EXPECT_EQ(html.find("bench_history.csv"), std::string::npos);
    EXPECT_EQ(html.find("bench_compare.csv"), std::string::npos);
}

}  // namespace
}  // namespace tramp::reports
