// metrics.csv (tables/metric_table.hpp): rows read back as written, non-finite values and the
// shortest decimal text included, so a file read and written again is the same bytes (what
// `tramp merge` relies on); a damaged file is an InputError naming file, line and column.
#include "tables/metric_table.hpp"

#include "core/input_error.hpp"
#include "tests/support/table_tests.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tramp {
namespace {

using namespace test;

TEST(MetricTable, RowsReadBackAsWritten) {
    const TempFolder folder;
    const auto path = folder.path() / "metrics.csv";
    const std::vector<MetricRow> rows = {{"seed_drop", "model", "apex_1", 1.2345678901234567},
                                         {"seed_drop", "converged", "rest_sag", -0.0},
                                         {"seed_rest", "bullet", "max_energy_gain", 5e-324},
                                         {"seed_rest", "bullet", "steps", 1e300}};
    write_metrics(path, rows);
    EXPECT_EQ(read_text(path),
              "case,engine,metric,value\nseed_drop,model,apex_1,1.2345678901234567\nseed_drop,converged,rest_sag,-0\n"
              "seed_rest,bullet,max_energy_gain,5e-324\nseed_rest,bullet,steps,1e+300\n");
    EXPECT_EQ(read_metrics(path), rows);
    EXPECT_TRUE(std::signbit(read_metrics(path)[1].value)) << "-0 stays -0";
}

TEST(MetricTable, NonFiniteValuesReadBackAndRewriteToTheSameBytes) {
    const TempFolder folder;
    const auto path = folder.path() / "metrics.csv";
    const double inf = std::numeric_limits<double>::infinity();
    write_metrics(
        path, {{"a", "model", "apex_1", std::nan("")}, {"a", "model", "apex_2", inf}, {"a", "model", "apex_3", -inf}});
    const auto back = read_metrics(path);
    ASSERT_EQ(back.size(), 3u);
    EXPECT_TRUE(std::isnan(back[0].value));
    EXPECT_EQ(back[1].value, inf);
    EXPECT_EQ(back[2].value, -inf);
    EXPECT_EQ(rewritten(path, read_metrics, write_metrics), read_text(path));
}

TEST(MetricTable, ADamagedFileNamesItsCell) {
    const TempFolder folder;
    const auto path = folder.path() / "metrics.csv";
    EXPECT_EQ(read_error(read_metrics, path, "case,engine,value\na,model,1\n"),
              path.string() + ":1: missing column 'metric'");
    EXPECT_EQ(read_error(read_metrics, path, "case,engine,metric,value\na,model,apex_1,high\n"),
              path.string() + ":2:16: column 'value': 'high' is not a number");
    const std::string bad_name = read_error(read_metrics, path, "case,engine,metric,value\na,../model,apex_1,1\n");
    EXPECT_NE(bad_name.find(path.string() + ":2:3: engine '../model' is not a valid name"), std::string::npos)
        << bad_name;
}

}  // namespace
}  // namespace tramp
