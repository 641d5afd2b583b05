// truth.csv (tables/truth_table.hpp): rows read back as written, absent values as empty cells and
// an older file without the four runs' columns read with none; a damaged file is an InputError
// naming file, line and column.
#include "tables/truth_table.hpp"

#include "core/input_error.hpp"
#include "tests/support/table_tests.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tramp {
namespace {

using namespace test;

const std::string kHeader =
    "case,metric,value,error_estimate,observed_order,predictable,reason,phase_begin,horizon,value_h,value_h2,"
    "value_h4,value_nudged,independent,independent_error\n";

TEST(TruthTable, RowsReadBackAsWritten) {
    const TempFolder folder;
    const auto path = folder.path() / "truth.csv";
    const std::vector<TruthRow> rows = {{"seed_drop",
                                         "apex_1",
                                         1.23,
                                         1e-7,
                                         2.01,
                                         true,
                                         "Richardson over h..h/4",
                                         0.5,
                                         3.0,
                                         {{1.2, 1.22, 1.229, 1.2291}},
                                         1.2300001,
                                         2e-9},
                                        {"seed_drop",
                                         "apex_3",
                                         0.9,
                                         0.2,
                                         std::nullopt,
                                         false,
                                         "chaotic, the runs disagree",
                                         std::nullopt,
                                         3.0,
                                         {{0.8, std::nullopt, 1.0, std::nullopt}},
                                         std::nullopt,
                                         std::nullopt}};
    write_truth(path, rows);
    EXPECT_EQ(
        read_text(path),
        kHeader +
            "seed_drop,apex_1,1.23,1e-07,2.01,1,Richardson over h..h/4,0.5,3,1.2,1.22,1.229,1.2291,1.2300001,2e-09\n"
            "seed_drop,apex_3,0.9,0.2,,0,\"chaotic, the runs disagree\",,3,0.8,,1,,,\n");
    EXPECT_EQ(read_truth(path), rows);
}

TEST(TruthTable, NonFiniteValuesRewriteToTheSameBytes) {
    const TempFolder folder;
    const auto path = folder.path() / "truth.csv";
    const double inf = std::numeric_limits<double>::infinity();
    write_truth(path, {{"a", "apex_1", std::nan(""), inf, -inf, false, "", std::nullopt, 2, {}, {}, {}}});
    const auto back = read_truth(path);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_TRUE(std::isnan(back[0].value));
    EXPECT_EQ(back[0].observed_order, -inf);
    EXPECT_EQ(rewritten(path, read_truth, write_truth), read_text(path));
}

TEST(TruthTable, AFileWithoutTheRunsReadsWithNone) {
    const TempFolder folder;
    const auto path = folder.path() / "truth.csv";
    write_text(path,
               "case,metric,value,error_estimate,observed_order,predictable,reason,phase_begin,horizon\n"
               "a,apex_1,1,0.1,,1,why,,2\n");
    const auto rows = read_truth(path);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].runs, (std::array<std::optional<double>, 4>{}));
    EXPECT_TRUE(rows[0].predictable);
    EXPECT_EQ(rows[0].horizon, 2);
}

TEST(TruthTable, ADamagedFileNamesItsCell) {
    const TempFolder folder;
    const auto path = folder.path() / "truth.csv";
    EXPECT_EQ(read_error(read_truth, path,
                         "case,metric,value,error_estimate,observed_order,predictable,reason,phase_begin\n"),
              path.string() + ":1: missing column 'horizon'");
    EXPECT_EQ(read_error(read_truth, path, kHeader + "a,apex_1,1,0.1,,yes,why,,2,,,,,,\n"),
              path.string() + ":2:17: column 'predictable': 'yes' is not an integer");
}

}  // namespace
}  // namespace tramp
