// OUT/checks.csv (tables/check_table.hpp): a judged check as a row, read back as written with its
// empty cells; one id rule for a check and its row; a damaged file an InputError naming file,
// line and column.
#include "tables/check_table.hpp"

#include "core/input_error.hpp"
#include "tests/support/table_tests.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tramp {
namespace {

using namespace test;

const std::string kHeader =
    "case,metric,reference,candidate,reference_value,candidate_value,difference,tolerance,kind,status,reason\n";

CheckResult result(const std::string& reference, CheckStatus status, std::optional<double> reference_value,
                   std::optional<double> candidate_value, double difference, const std::string& reason = "") {
    CheckResult r;
    r.spec.case_name = "seed_drop";
    r.spec.metric = "apex_1";
    r.spec.reference = reference;
    r.spec.candidate = "model";
    r.spec.tolerance = 1e-6;
    r.spec.kind = CheckKind::rel;
    r.reference_value = reference_value;
    r.candidate_value = candidate_value;
    r.difference = difference;
    r.status = status;
    r.reason = reason;
    return r;
}

TEST(CheckTable, AResultsRowsReadBackAsWritten) {
    const TempFolder folder;
    const auto path = folder.path() / "checks.csv";
    // A MISSING and a SKIPPED check have no difference, whatever the result holds.
    const std::vector<CheckRow> rows =
        check_rows({result("converged", CheckStatus::pass, 1.5, 1.5000001, 6.666666666666667e-08),
                    result("exact", CheckStatus::missing, 1.5, std::nullopt, 7, "model dynamic failed: blew up"),
                    result("mujoco", CheckStatus::skipped, std::nullopt, std::nullopt, 7, "too large; n > 300"),
                    result("1.5", CheckStatus::unpredictable, 1.5, 2, 0.5, "past the horizon, at 3 s")});
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[1].difference, std::nullopt);
    EXPECT_EQ(rows[2].difference, std::nullopt);
    EXPECT_EQ(rows[3].difference, 0.5);
    write_check_rows(path, rows);
    EXPECT_EQ(read_text(path),
              kHeader +
                  "seed_drop,apex_1,converged,model,1.5,1.5000001,6.666666666666667e-08,1e-06,rel,PASS,\n"
                  "seed_drop,apex_1,exact,model,1.5,,,1e-06,rel,MISSING,model dynamic failed: blew up\n"
                  "seed_drop,apex_1,mujoco,model,,,,1e-06,rel,SKIPPED,too large; n > 300\n"
                  "seed_drop,apex_1,1.5,model,1.5,2,0.5,1e-06,rel,UNPREDICTABLE,\"past the horizon, "
                  "at 3 s\"\n");
    EXPECT_EQ(read_check_rows(path), rows);
}

TEST(CheckTable, NonFiniteValuesRewriteToTheSameBytes) {
    const TempFolder folder;
    const auto path = folder.path() / "checks.csv";
    const double inf = std::numeric_limits<double>::infinity();
    write_check_rows(path, check_rows({result("converged", CheckStatus::fail, std::nan(""), -inf, inf)}));
    const auto back = read_check_rows(path);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_TRUE(std::isnan(*back[0].reference_value));
    EXPECT_EQ(back[0].candidate_value, -inf);
    EXPECT_EQ(back[0].ratio(), inf);
    EXPECT_EQ(rewritten(path, read_check_rows, write_check_rows), read_text(path));
}

TEST(CheckTable, ACheckAndItsRowHaveOneId) {
    const CheckResult r = result("baseline", CheckStatus::pass, 1, 1, 0);
    EXPECT_EQ(r.spec.id(), "seed_drop/apex_1/baseline/model");
    EXPECT_EQ(check_row(r).id(), r.spec.id());
    EXPECT_TRUE(check_row(r).regression());
    EXPECT_FALSE(check_row(result("converged", CheckStatus::pass, 1, 1, 0)).regression());
}

TEST(CheckTable, TheRatioIsHowFarIntoItsBudget) {
    CheckRow c;
    c.tolerance = 0.5;
    EXPECT_EQ(c.ratio(), std::nullopt) << "no difference, no ratio";
    c.difference = 0.25;
    EXPECT_EQ(c.ratio(), 0.5);
    c.tolerance = 0;
    EXPECT_EQ(c.ratio(), std::numeric_limits<double>::infinity());
    c.difference = 0;
    EXPECT_EQ(c.ratio(), 0);
}

TEST(CheckTable, AFileWithoutReasonsReadsWithNone) {
    const TempFolder folder;
    const auto path = folder.path() / "checks.csv";
    write_text(path,
               "case,metric,reference,candidate,reference_value,candidate_value,difference,tolerance,kind,status\n"
               "a,apex_1,exact,model,1,1,0,0.1,abs,PASS\n");
    const auto rows = read_check_rows(path);
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].reason, "");
    EXPECT_TRUE(rows[0].passed());
}

TEST(CheckTable, ADamagedFileNamesItsCell) {
    const TempFolder folder;
    const auto path = folder.path() / "checks.csv";
    EXPECT_EQ(read_error(read_check_rows, path,
                         "case,metric,reference,candidate,reference_value,candidate_value,tolerance,kind,status\n"),
              path.string() + ":1: missing column 'difference'");
    // "drop,apex_1,converged,model,1,1,0,0.1,abs," is 42 bytes: the status starts at column 43.
    EXPECT_EQ(
        read_error(read_check_rows, path, kHeader + "drop,apex_1,converged,model,1,1,0,0.1,abs,PASSED,\n"),
        path.string() +
            ":2:43: column 'status': 'PASSED' is not a check status (PASS, FAIL, MISSING, UNPREDICTABLE, SKIPPED)");
    EXPECT_EQ(read_error(read_check_rows, path, kHeader + "drop,apex_1,converged,model,1,1,0,0.1,absolute,PASS,\n"),
              path.string() + ":2:39: column 'kind': 'absolute' is not a check kind (abs, rel, max)");
}

}  // namespace
}  // namespace tramp
