// bench_compare.csv and bench_history.csv: what is written reads back the same, and a damaged
// file is an InputError naming its file, line and column.
#include "tables/bench_tables.hpp"

#include "core/input_error.hpp"
#include "tables/case_table.hpp"
#include "tests/support/test_folder.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

using test::read_text;
using test::TempFolder;
using test::write_text;

std::string error_of(const auto& read) {
    try {
        read();
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(BenchTables, CompareRowsReadBackAsWritten) {
    const TempFolder folder;
    const auto path = folder.path() / "bench_compare.csv";
    const std::vector<BenchCompareRow> rows = {
        {"model", 101, 0, 1, {0.8612345678901234, 0.85, 0.87}, SpeedVerdict::slower},
        {"model", 301, 1, 2, {1.0, 0.97, 1.03}, SpeedVerdict::same},
        {"model", 7, 1, 1, {1.2, 1.1, 1.3}, SpeedVerdict::faster},
    };
    write_bench_compare(path, rows);
    EXPECT_EQ(read_text(path).substr(0, read_text(path).find('\n')), "engine,n,contact,threads,ratio,low,high,verdict");
    const auto back = read_bench_compare(path);
    ASSERT_EQ(back.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(back[i].engine, rows[i].engine);
        EXPECT_EQ(back[i].n, rows[i].n);
        EXPECT_EQ(back[i].contact, rows[i].contact);
        EXPECT_EQ(back[i].threads, rows[i].threads);
        EXPECT_EQ(back[i].speed.ratio, rows[i].speed.ratio);  // format_number writes the shortest exact text
        EXPECT_EQ(back[i].speed.low, rows[i].speed.low);
        EXPECT_EQ(back[i].speed.high, rows[i].speed.high);
        EXPECT_EQ(back[i].verdict, rows[i].verdict);
    }
}

TEST(BenchTables, HistoryRowsReadBackAsWritten) {
    const TempFolder folder;
    const auto path = folder.path() / "bench_history.csv";
    // A CPU name with a comma and quotes is quoted on the way out and unquoted on the way in.
    const std::vector<BenchHistoryRow> rows = {
        {"abc123def456", "2026-12-18T13:40:13Z", "model", 101, 0, 1, 2.3e8, "Intel(R) Xeon(R) \"Gold\", 2.2GHz", 1.5},
        {"abc123def456-dirty", "2026-12-18T13:41:00Z", "model", 1001, 1, 2, 3.1e8, "AMD EPYC 7763", 0.25},
    };
    write_bench_history(path, rows);
    const auto back = read_bench_history(path);
    ASSERT_EQ(back.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(back[i].commit, rows[i].commit);
        EXPECT_EQ(back[i].date, rows[i].date);
        EXPECT_EQ(back[i].engine, rows[i].engine);
        EXPECT_EQ(back[i].n, rows[i].n);
        EXPECT_EQ(back[i].contact, rows[i].contact);
        EXPECT_EQ(back[i].threads, rows[i].threads);
        EXPECT_EQ(back[i].node_steps_per_second, rows[i].node_steps_per_second);
        EXPECT_EQ(back[i].cpu_model, rows[i].cpu_model);
        EXPECT_EQ(back[i].load, rows[i].load);
    }
}

TEST(BenchTables, BadVerdictNamesItsCell) {
    const TempFolder folder;
    const auto path = folder.path() / "bench_compare.csv";
    write_text(path, "engine,n,contact,threads,ratio,low,high,verdict\nmodel,101,0,1,0.9,0.8,1.0,worse\n");
    const std::string e = error_of([&] { read_bench_compare(path); });
    EXPECT_NE(e.find(path.string() + ":2:27: column 'verdict': 'worse' is not a verdict (slower, same or faster)"),
              std::string::npos)
        << e;
}

TEST(BenchTables, BadNumberNamesItsCell) {
    const TempFolder folder;
    const auto path = folder.path() / "bench_history.csv";
    write_text(path,
               "commit,date,engine,n,contact,threads,node_steps_per_second,cpu_model,load\n"
               "abc,2026-12-18T13:40:13Z,model,101,0,1,fast,cpu,0.5\n");
    const std::string e = error_of([&] { read_bench_history(path); });
    EXPECT_NE(e.find(path.string() + ":2:40: column 'node_steps_per_second'"), std::string::npos) << e;
}

TEST(BenchTables, MissingColumnIsNamed) {
    const TempFolder folder;
    const auto path = folder.path() / "bench_history.csv";
    write_text(path, "commit,date,engine,n,contact,threads,node_steps_per_second,cpu_model\n");
    const std::string e = error_of([&] { read_bench_history(path); });
    EXPECT_EQ(e, path.string() + ":1: missing column 'load'");
}

}  // namespace
}  // namespace tramp
