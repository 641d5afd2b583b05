// stability_map.csv (tables/stability_map_table.hpp): rows read back as written with their ratio;
// a map without the later columns reads with 0 and not capped; a damaged file is an InputError
// naming file, line and column.
#include "tables/stability_map_table.hpp"

#include "core/input_error.hpp"
#include "tests/support/table_tests.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

using namespace test;

TEST(StabilityMapTable, RowsReadBackAsWritten) {
    const TempFolder folder;
    const auto path = folder.path() / "stability_map.csv";
    const std::vector<StabilityRow> rows = {{"seed_drop", "symplectic_euler", 5e4, 1e-4, 60, 2e-4, 3.1e-4, false},
                                            {"seed_drop", "implicit_euler", 0, 1e-4, 60, 0, 0.05, true}};
    write_stability_map(path, rows);
    EXPECT_EQ(read_text(path),
              "case,integrator,contact_stiffness,dt,duration,dt_estimate,dt_largest_stable,ratio,capped\n"
              "seed_drop,symplectic_euler,50000,1e-04,60,2e-04,0.00031,1.5499999999999998,0\n"
              "seed_drop,implicit_euler,0,1e-04,60,0,0.05,0,1\n")
        << "an estimate of 0 (none) has ratio 0";
    EXPECT_EQ(read_stability_map(path), rows);
}

TEST(StabilityMapTable, AnOlderMapReadsWithoutItsLaterColumns) {
    const TempFolder folder;
    const auto path = folder.path() / "stability_map.csv";
    write_text(path, "case,integrator,contact_stiffness,dt_estimate,dt_largest_stable\nc,rk4,1e4,0.001,0.002\n");
    const auto rows = read_stability_map(path);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].dt, 0);
    EXPECT_EQ(rows[0].duration, 0);
    EXPECT_FALSE(rows[0].capped);
    EXPECT_EQ(rows[0].ratio(), 2);
}

TEST(StabilityMapTable, ADamagedFileNamesItsCell) {
    const TempFolder folder;
    const auto path = folder.path() / "stability_map.csv";
    EXPECT_EQ(read_error(read_stability_map, path, "case,integrator,dt_estimate,dt_largest_stable\n"),
              path.string() + ":1: missing column 'contact_stiffness'");
    EXPECT_EQ(read_error(read_stability_map, path,
                         "case,integrator,contact_stiffness,dt_estimate,dt_largest_stable,capped\nc,rk4,1,1,1,yes\n"),
              path.string() + ":2:13: column 'capped': 'yes' is not 0 or 1");
}

}  // namespace
}  // namespace tramp
