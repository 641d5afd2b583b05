// The identifier rule of core/identifier.hpp: what a case, scene or engine name may be,
// class by class, and the reason given for each refusal.
#include "core/identifier.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

namespace tramp {
namespace {

// The reason for refusing `name`, or "" when it is accepted.
std::string reason(std::string_view name) { return identifier_problem(name).value_or(""); }

TEST(Identifier, AcceptsLettersDigitsUnderscoreDashAndInnerDots) {
    for (const std::string& name : std::vector<std::string>{"a", "Z", "7", "_", "-", "seed_drop", "seed-drop.v2",
                                                            "A.b.C", "a..b", "-x", "9lives", std::string(64, 'x')}) {
        EXPECT_EQ(reason(name), "") << "'" << name << "'";
        EXPECT_TRUE(is_identifier(name)) << name;
    }
}

TEST(Identifier, RefusesEmpty) { EXPECT_EQ(reason(""), "it is empty"); }

TEST(Identifier, RefusesMoreThanSixtyFourCharacters) {
    EXPECT_EQ(reason(std::string(65, 'a')), "it has 65 characters, at most 64 are allowed");
    EXPECT_NE(reason(std::string(100000, 'a')), "");
    // The first character problem from the left is named before the length: an absolute path that is
    // long is refused for its '/'.
    EXPECT_EQ(reason("/" + std::string(100, 'a')).substr(0, 24), "'/' at character 1 is no");
}

TEST(Identifier, RefusesDotsThatMakeAPathOrAHiddenFile) {
    EXPECT_EQ(reason("."), "it starts with '.'");
    EXPECT_EQ(reason(".."), "it starts with '.'");
    EXPECT_EQ(reason("../../escape"), "it starts with '.'");
    EXPECT_EQ(reason(".hidden"), "it starts with '.'");
    // Windows drops a trailing dot: "drop." would be the folder "drop".
    EXPECT_EQ(reason("drop."), "it ends with '.'");
}

TEST(Identifier, RefusesSeparatorsAndNamesTheFirstBadCharacter) {
    EXPECT_EQ(reason("/abs/path"), "'/' at character 1 is not allowed (only ASCII letters, digits, '_', '-' and '.')");
    EXPECT_EQ(reason("a/b").substr(0, 24), "'/' at character 2 is no");
    EXPECT_EQ(reason("a\\b").substr(0, 25), "'\\' at character 2 is not");
    EXPECT_EQ(reason("C:x").substr(0, 24), "':' at character 2 is no");
    for (const std::string name : {"a*b", "a?b", "a\"b", "a<b", "a>b", "a|b", "a,b", "a;b", "a'b", "a$b", "a%b"})
        EXPECT_NE(reason(name).find("at character 2 is not allowed"), std::string::npos) << name;
}

TEST(Identifier, RefusesSpacesControlCharactersAndNonAscii) {
    EXPECT_EQ(reason("a b\x01"
                     "c")
                  .substr(0, 28),
              "a space at character 2 is no");
    EXPECT_EQ(reason(std::string("a\x01"
                                 "c"))
                  .substr(0, 32),
              "byte 0x01 at character 2 is not ");
    EXPECT_EQ(reason(std::string("a\0c", 3)).substr(0, 32), "byte 0x00 at character 2 is not ");
    for (const std::string name : {"a\tb", "a\nb", "a\rb",
                                   "a\x7f"
                                   "b",
                                   "a\x1b"
                                   "b"})
        EXPECT_NE(reason(name).find("at character 2 is not allowed"), std::string::npos);
    EXPECT_EQ(reason("caf\xC3\xA9").substr(0, 32), "byte 0xC3 at character 4 is not ");
    EXPECT_NE(reason(" a"), "");
    EXPECT_NE(reason("a "), "");
}

TEST(Identifier, RefusesWindowsDeviceNamesInAnyCaseWithOrWithoutExtension) {
    for (const std::string device : {"CON", "PRN", "AUX", "NUL", "COM0", "COM1", "COM9", "LPT0", "LPT1", "LPT9"}) {
        std::string lower = device;
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        const std::string mixed = device.substr(0, 1) + lower.substr(1);
        for (const std::string& name : {device, lower, mixed, lower + ".txt", device + ".csv", mixed + ".tar.gz"})
            EXPECT_EQ(reason(name),
                      "it names the Windows device " + device + " (in any letter case, with any extension)")
                << "'" << name << "'";
    }
    // Only the whole part before the first dot counts.
    for (const std::string name :
         {"console", "con_1", "null", "nul-x", "com10", "lpt", "comx", "auxiliary", "xcon", "a.con"})
        EXPECT_EQ(reason(name), "") << "'" << name << "'";
}

TEST(Identifier, FoldIgnoresLetterCaseOnly) {
    EXPECT_EQ(identifier_fold("Seed_Drop-2.V"), "seed_drop-2.v");
    EXPECT_EQ(identifier_fold("seed_drop"), identifier_fold("SEED_DROP"));
    EXPECT_NE(identifier_fold("seed_drop"), identifier_fold("seed-drop"));
}

}  // namespace
}  // namespace tramp
