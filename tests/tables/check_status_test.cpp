// Check statuses and kinds are parsed from and printed to the same words, and only FAIL, MISSING
// and UNPREDICTABLE make a validation fail (docs/metrics.md#checks).
#include "tables/check_status.hpp"

#include <gtest/gtest.h>

namespace tramp {
namespace {

TEST(CheckStatus, EveryStatusReadsBackFromItsName) {
    for (CheckStatus s :
         {CheckStatus::pass, CheckStatus::fail, CheckStatus::missing, CheckStatus::unpredictable, CheckStatus::skipped})
        EXPECT_EQ(parse_check_status(status_name(s)), s) << status_name(s);
    EXPECT_EQ(status_name(CheckStatus::skipped), "SKIPPED");
    EXPECT_FALSE(parse_check_status("pass")) << "the words are upper case, as checks.csv writes them";
    EXPECT_FALSE(parse_check_status(""));
}

TEST(CheckStatus, OnlyFailMissingAndUnpredictableFailAValidation) {
    EXPECT_FALSE(fails_validation(CheckStatus::pass));
    EXPECT_FALSE(fails_validation(CheckStatus::skipped));
    EXPECT_TRUE(fails_validation(CheckStatus::fail));
    EXPECT_TRUE(fails_validation(CheckStatus::missing));
    EXPECT_TRUE(fails_validation(CheckStatus::unpredictable));
}

TEST(CheckKind, EveryKindReadsBackFromItsName) {
    for (CheckKind k : {CheckKind::abs, CheckKind::rel, CheckKind::max}) EXPECT_EQ(parse_check_kind(kind_name(k)), k);
    EXPECT_FALSE(parse_check_kind("ABS"));
    EXPECT_FALSE(parse_check_kind("relative"));
}

}  // namespace
}  // namespace tramp
