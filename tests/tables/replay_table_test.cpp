// replay.csv and snapshots.csv (tables/replay_table.hpp): rows read back as written, the shortest
// decimal text included, so a file read and written again is the same bytes (what `tramp merge`
// relies on); a damaged file is an InputError naming file, line and column.
#include "tables/replay_table.hpp"

#include "core/input_error.hpp"
#include "tests/support/table_tests.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

using namespace test;

TEST(ReplayTable, RowsReadBackAsWritten) {
    const TempFolder folder;
    const auto path = folder.path() / "replay.csv";
    const std::vector<ReplayRow> rows = {{0, 0, Vec3(-1, -1, 0), Vec3(0, 0, 2)},
                                         {0, 48, Vec3(1, 1, -0.0), Vec3(0, 0, 2)},
                                         {0.125, 24, Vec3(0.1, 0.2, -0.30000000000000004), Vec3(1e-300, 0, 0.5)}};
    write_replay(path, rows);
    EXPECT_EQ(read_text(path),
              "t,node,x,y,z,ball_x,ball_y,ball_z\n0,0,-1,-1,0,0,0,2\n0,48,1,1,-0,0,0,2\n"
              "0.125,24,0.1,0.2,-0.30000000000000004,1e-300,0,0.5\n");
    EXPECT_EQ(read_replay(path), rows);
    EXPECT_EQ(rewritten(path, read_replay, write_replay), read_text(path));
}

TEST(ReplayTable, ADamagedFileNamesItsCell) {
    const TempFolder folder;
    const auto path = folder.path() / "replay.csv";
    const std::string header = "t,node,x,y,z,ball_x,ball_y,ball_z\n";
    EXPECT_EQ(read_error(read_replay, path, "t,node,x,y,z,ball_x,ball_y\n0,0,0,0,0,0,0\n"),
              path.string() + ":1: missing column 'ball_z'");
    EXPECT_EQ(read_error(read_replay, path, header + "0,-1,0,0,0,0,0,0\n"),
              path.string() + ":2:3: column 'node': '-1' is not a node index");
    // 10^8 nodes and more: past any net, and a reader must not size a frame by it.
    EXPECT_EQ(read_error(read_replay, path, header + "0,100000000,0,0,0,0,0,0\n"),
              path.string() + ":2:3: column 'node': '100000000' is not a node index");
    EXPECT_EQ(read_error(read_replay, path, header + "0,2,0,zero,0,0,0,0\n"),
              path.string() + ":2:7: column 'y': 'zero' is not a number");
    EXPECT_EQ(read_error(read_replay, path, header + "0,99999999,0,0,0,0,0,0\n"), "no error");
}

}  // namespace
}  // namespace tramp
