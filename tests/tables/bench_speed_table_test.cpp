// bench.csv (tables/bench_speed_table.hpp): rows read back as written, node-steps per second
// written from the exact seconds; a damaged file is an InputError naming file, line and column.
#include "tables/bench_speed_table.hpp"

#include "core/input_error.hpp"
#include "tests/support/table_tests.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

using namespace test;

TEST(BenchSpeedTable, RowsReadBackAsWritten) {
    const TempFolder folder;
    const auto path = folder.path() / "bench.csv";
    const std::vector<BenchRow> rows = {{"model", "symplectic_euler", 101, 2, 1, 9803, 0.4321},
                                        {"bullet", "deformable", 7, 1, 0, 61224, 0}};
    write_bench(path, rows);
    // 101² × 9803 / 0.4321 node-steps per second; a row never timed (0 s) has none.
    EXPECT_EQ(read_text(path),
              "engine,integrator,n,threads,contact,steps,seconds,node_steps_per_second\n"
              "model,symplectic_euler,101,2,1,9803,0.4321,231428842.860449\n"
              "bullet,deformable,7,1,0,61224,0,0\n");
    EXPECT_EQ(read_bench(path), rows);
    EXPECT_EQ(read_bench(path)[0].node_steps_per_second(), rows[0].node_steps_per_second());
}

TEST(BenchSpeedTable, ADamagedFileNamesItsCell) {
    const TempFolder folder;
    const auto path = folder.path() / "bench.csv";
    EXPECT_EQ(read_error(read_bench, path, "engine,integrator,n,threads,contact,steps,seconds\n"),
              path.string() + ":1: missing column 'node_steps_per_second'");
    EXPECT_EQ(read_error(read_bench, path,
                         "engine,integrator,n,threads,contact,steps,seconds,node_steps_per_second\n"
                         "model,rk4,7.5,1,0,10,1,1\n"),
              path.string() + ":2:11: column 'n': '7.5' is not an integer");
}

}  // namespace
}  // namespace tramp
