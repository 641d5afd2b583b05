// Case selection and sharding (validation/selection.hpp), on the project's own case tables.
#include "validation/selection.hpp"

#include "core/input_error.hpp"
#include "runs/runner.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace tramp {
namespace {

const std::filesystem::path kCases = std::filesystem::path(TRAMP_SOURCE_DIR) / "cases";

TEST(EnginesFor, TakesTheForcedListInItsOrderEachEngineOnce) {
    CaseSpec c;
    c.engines = {"model", "bullet"};
    EXPECT_EQ(engines_for(c, {}), c.engines);
    EXPECT_EQ(engines_for(c, {"exact", "model", "exact", "model"}), (std::vector<std::string>{"exact", "model"}));
}

TEST(Shard, ParsesKOverN) {
    const Shard s = parse_shard("2/3");
    EXPECT_EQ(s.index, 2);
    EXPECT_EQ(s.count, 3);
    EXPECT_EQ(parse_shard("").count, 1);
}

TEST(Shard, RefusesAnythingElseNamingTheFlag) {
    for (const char* bad : {"0/3", "4/3", "1/0", "3", "1/3x", "a/b", "/3", "1/", "-1/2", "1//2", " 1/2"}) {
        try {
            parse_shard(bad);
            ADD_FAILURE() << "accepted " << bad;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
        }
    }
}

TEST(Selection, ShardsPartitionTheCasesInTableOrder) {
    const CaseLibrary library = load_cases(kCases, {});
    const auto checks = load_checks(kCases / "checks.csv", library);
    const auto whole = select_cases(library, checks, {}, {});
    ASSERT_GE(whole.size(), 4u);  // enough cases for three non-empty shards
    for (int count : {2, 3}) {
        std::multiset<const CaseSpec*> joined;
        for (int k = 1; k <= count; ++k) {
            const auto slice = select_cases(library, checks, {}, {k, count});
            EXPECT_FALSE(slice.empty());
            for (std::size_t i = 0; i < slice.size(); ++i) {
                EXPECT_EQ(slice[i], whole[(k - 1) + i * count]);  // every count-th from the k-th
                joined.insert(slice[i]);
            }
        }
        EXPECT_EQ(joined, std::multiset<const CaseSpec*>(whole.begin(), whole.end()));  // each once
    }
}

TEST(Selection, NamedCasesComeInTheOrderGivenAndUnknownOnesAreRefused) {
    const CaseLibrary library = load_cases(kCases, {});
    const auto checks = load_checks(kCases / "checks.csv", library);
    const auto named = select_cases(library, checks, {"seed_rest", "seed_drop"}, {});
    ASSERT_EQ(named.size(), 2u);
    EXPECT_EQ(named[0]->name, "seed_rest");
    EXPECT_EQ(named[1]->name, "seed_drop");
    EXPECT_THROW(select_cases(library, checks, {"no_such_case"}, {}), InputError);
}

TEST(Selection, WithoutNamesOnlyCasesWithAChecks) {
    const CaseLibrary library = load_cases(kCases, {});
    const auto checks = load_checks(kCases / "checks.csv", library);
    for (const CaseSpec* c : select_cases(library, checks, {}, {}))
        EXPECT_FALSE(engines_needed(checks, c->name).empty()) << c->name;
}

}  // namespace
}  // namespace tramp
