// failures.csv and the failure line (tables/failure_table.hpp): rows read back as written, the
// line with its time short or exact and without one when nothing ran, and a damaged file an
// InputError naming file, line and column.
#include "tables/failure_table.hpp"

#include "core/input_error.hpp"
#include "tests/support/table_tests.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

using namespace test;

TEST(FailureTable, RowsReadBackAsWritten) {
    const TempFolder folder;
    const auto path = folder.path() / "failures.csv";
    const std::vector<FailureRow> rows = {{"seed_rest", "model", "dynamic", 1.23456789, "blew up, at last"},
                                          {"big", "mujoco", "start", 0, "scene too large: \"n\" > 300"}};
    write_failures(path, rows);
    EXPECT_EQ(read_text(path),
              "case,engine,stage,time,message\nseed_rest,model,dynamic,1.23456789,\"blew up, at last\"\n"
              "big,mujoco,start,0,\"scene too large: \"\"n\"\" > 300\"\n");
    EXPECT_EQ(read_failures(path), rows);
    write_failures(path, {});
    EXPECT_EQ(read_text(path), "case,engine,stage,time,message\n") << "header only when nothing failed";
    EXPECT_TRUE(read_failures(path).empty());
}

TEST(FailureTable, TheLineSaysWhenOnlyWhenSomethingRan) {
    const FailureRow late{"seed_rest", "model", "dynamic", 1.23456789, "blew up"};
    EXPECT_EQ(format_failure(late), "seed_rest model dynamic at t = 1.23457 s: blew up");
    EXPECT_EQ(format_failure(late, FailureTime::exact), "seed_rest model dynamic at t = 1.23456789 s: blew up");
    const FailureRow at_start{"big", "mujoco", "start", 0, "scene too large"};
    EXPECT_EQ(format_failure(at_start), "big mujoco start: scene too large");
    EXPECT_EQ(format_failure(at_start, FailureTime::exact), "big mujoco start: scene too large");
}

TEST(FailureTable, ADamagedFileNamesItsCell) {
    const TempFolder folder;
    const auto path = folder.path() / "failures.csv";
    EXPECT_EQ(read_error(read_failures, path, "case,engine,stage,message\na,model,start,x\n"),
              path.string() + ":1: missing column 'time'");
    EXPECT_EQ(read_error(read_failures, path, "case,engine,stage,time,message\na,model,dynamic,soon,x\n"),
              path.string() + ":2:17: column 'time': 'soon' is not a number");
    const std::string bad_name =
        read_error(read_failures, path, "case,engine,stage,time,message\na b,model,dynamic,1,x\n");
    EXPECT_NE(bad_name.find(path.string() + ":2:1: case 'a b' is not a valid name"), std::string::npos) << bad_name;
}

}  // namespace
}  // namespace tramp
