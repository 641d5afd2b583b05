// work_precision.csv (tables/work_precision_table.hpp): rows read back as written; an older file
// without the columns no chart draws reads with 0 there; a damaged file is an InputError naming
// file, line and column.
#include "tables/work_precision_table.hpp"

#include "core/input_error.hpp"
#include "tests/support/table_tests.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace tramp {
namespace {

using namespace test;

TEST(WorkPrecisionTable, RowsReadBackAsWritten) {
    const TempFolder folder;
    const auto path = folder.path() / "work_precision.csv";
    const std::vector<WorkPrecisionRow> rows = {
        {"seed_drop", "model", "rk4", 5e-4, 0.0123, "apex_1", 1.2345, 3.1e-9, 1.2345000038, 1e-12, 0.004, 0},
        {"seed_drop", "bullet", "deformable", 1e-3, 0.5, "trajectory_rms", 0.01,
         std::numeric_limits<double>::infinity(), 0, 0, 0, 0}};
    write_work_precision(path, rows);
    EXPECT_EQ(read_text(path).substr(0, read_text(path).find('\n')),
              "case,engine,integrator,dt,cpu_seconds,metric,error,value,reference,reference_error,observe_seconds,"
              "tolerance");
    EXPECT_NE(
        read_text(path).find("\nseed_drop,model,rk4,5e-04,0.0123,apex_1,3.1e-09,1.2345,1.2345000038,1e-12,0.004,0\n"),
        std::string::npos)
        << read_text(path);
    EXPECT_EQ(read_work_precision(path), rows);
}

TEST(WorkPrecisionTable, AFileWithTheChartsColumnsAloneReads) {
    const TempFolder folder;
    const auto path = folder.path() / "work_precision.csv";
    write_text(path, "case,engine,integrator,dt,cpu_seconds,metric,error\nc,model,rk4,0.001,0.5,apex_1,0.01\n");
    const auto rows = read_work_precision(path);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].error, 0.01);
    EXPECT_EQ(rows[0].value, 0);
    EXPECT_EQ(rows[0].observe_seconds, 0);
}

TEST(WorkPrecisionTable, ADamagedFileNamesItsCell) {
    const TempFolder folder;
    const auto path = folder.path() / "work_precision.csv";
    EXPECT_EQ(read_error(read_work_precision, path, "case,engine,integrator,dt,metric,error\n"),
              path.string() + ":1: missing column 'cpu_seconds'");
    EXPECT_EQ(read_error(read_work_precision, path,
                         "case,engine,integrator,dt,cpu_seconds,metric,error\nc,model,rk4,fine,0.5,apex_1,0.01\n"),
              path.string() + ":2:13: column 'dt': 'fine' is not a number");
}

}  // namespace
}  // namespace tramp
