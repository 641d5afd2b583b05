// output_path (tables/output_paths.hpp): the one function that builds paths under OUT.
// Every class of part that could leave OUT, or name something else than a plain file or folder, is
// refused with std::invalid_argument and a one-line message; everything it returns is inside OUT.
#include "tables/output_paths.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace tramp {
namespace {

namespace fs = std::filesystem;

// The message of output_path(out, {parts}), or "" when it returned a path.
std::string refusal(const fs::path& out, std::initializer_list<std::string_view> parts) {
    try {
        output_path(out, parts);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

// Refused as the only part, as the case under a good part, and below it: wherever it stands.
::testing::AssertionResult refused_everywhere(const std::string& part, const std::string& why) {
    for (const std::string& message :
         {refusal("out", {part}), refusal("out", {"drop", part}), refusal("/tmp/out", {part, "model", "ball.csv"})}) {
        if (message.empty()) return ::testing::AssertionFailure() << "accepted part '" << part << "'";
        if (message.find("is not a valid name: " + why) == std::string::npos)
            return ::testing::AssertionFailure() << "message lacks \"" << why << "\": " << message;
        if (message.find_first_of("\r\n") != std::string::npos)
            return ::testing::AssertionFailure() << "message spans lines: " << message;
    }
    return ::testing::AssertionSuccess();
}

TEST(OutputPath, JoinsOutWithItsParts) {
    EXPECT_EQ(output_path("out", {"metrics.csv"}), fs::path("out/metrics.csv"));
    EXPECT_EQ(output_path("out", {"seed_drop", "model", "ball.csv"}), fs::path("out/seed_drop/model/ball.csv"));
    EXPECT_EQ(output_path("/tmp/x/out/inner", {"converged", "seed_drop", "bullet_z.csv"}),
              fs::path("/tmp/x/out/inner/converged/seed_drop/bullet_z.csv"));
    EXPECT_EQ(output_path("out", {".tramp-write-probe"}), fs::path("out/.tramp-write-probe"));
    EXPECT_EQ(output_path("out", {std::string(64, 'c')}), fs::path("out/" + std::string(64, 'c')));
}

TEST(OutputPath, NormalisesWhateverFolderTheUserGave) {
    EXPECT_EQ(output_path("out/", {"metrics.csv"}), fs::path("out/metrics.csv"));
    EXPECT_EQ(output_path("./out/./", {"metrics.csv"}), fs::path("out/metrics.csv"));
    EXPECT_EQ(output_path(".", {"metrics.csv"}), fs::path("metrics.csv"));
    EXPECT_EQ(output_path("..", {"metrics.csv"}), fs::path("../metrics.csv"));
    EXPECT_EQ(output_path("a/../b", {"metrics.csv"}), fs::path("b/metrics.csv"));
    EXPECT_EQ(output_path("/", {"metrics.csv"}), fs::path("/metrics.csv"));
}

TEST(OutputPath, RefusesParentAndCurrentFolder) {
    EXPECT_TRUE(refused_everywhere("..", "it starts with '.'"));
    EXPECT_TRUE(refused_everywhere(".", "it starts with '.'"));
    EXPECT_TRUE(refused_everywhere("../../escape", "it starts with '.'"));
    EXPECT_TRUE(refused_everywhere("a/../../b", "'/' at character 2"));
}

TEST(OutputPath, RefusesAbsolutePaths) {
    EXPECT_TRUE(refused_everywhere("/abs/path", "'/' at character 1"));
    EXPECT_TRUE(refused_everywhere("/", "'/' at character 1"));
    EXPECT_TRUE(refused_everywhere("//server/share", "'/' at character 1"));
    EXPECT_TRUE(refused_everywhere("C:\\Windows", "':' at character 2"));
    EXPECT_TRUE(refused_everywhere("\\abs", "'\\' at character 1"));
}

TEST(OutputPath, RefusesEmptyNames) {
    EXPECT_TRUE(refused_everywhere("", "it is empty"));
    EXPECT_NE(refusal("out", {}), "");
    EXPECT_NE(refusal("", {"metrics.csv"}), "") << "an empty output folder would write into the working folder";
}

TEST(OutputPath, RefusesControlCharacters) {
    EXPECT_TRUE(
        refused_everywhere("a b\x01"
                           "c",
                           "a space at character 2"));
    EXPECT_TRUE(
        refused_everywhere("a\x01"
                           "c",
                           "byte 0x01 at character 2"));
    EXPECT_TRUE(refused_everywhere(std::string("a\0c", 3), "byte 0x00 at character 2"));
    EXPECT_TRUE(refused_everywhere("a\nb", "byte 0x0A at character 2"));
    EXPECT_TRUE(refused_everywhere("a\tb", "byte 0x09 at character 2"));
    EXPECT_TRUE(refused_everywhere("a\x7f", "byte 0x7F at character 2"));
}

TEST(OutputPath, RefusesVeryLongNames) {
    EXPECT_TRUE(refused_everywhere(std::string(65, 'a'), "it has 65 characters, at most 64 are allowed"));
    EXPECT_TRUE(refused_everywhere(std::string(5000, 'a'), "it has 5000 characters, at most 64 are allowed"));
}

TEST(OutputPath, RefusesWindowsDeviceNames) {
    for (const std::string device : {"CON", "NUL", "COM1", "LPT1", "AUX", "PRN"}) {
        std::string first_lower = device;
        first_lower[0] = static_cast<char>(first_lower[0] - 'A' + 'a');
        for (const std::string& name : {device, first_lower})
            EXPECT_TRUE(refused_everywhere(name, "it names the Windows device " + device));
    }
    for (const std::string name :
         {"con", "Con", "con.txt", "CON.csv", "nul.tar.gz", "com1.vtk", "Lpt1.series", "aux.md", "prn.html"})
        EXPECT_TRUE(refused_everywhere(name, "it names the Windows device"));
}

TEST(OutputPath, TheMessageNamesTheFolderAndThePart) {
    EXPECT_EQ(refusal("out", {"../x"}), "output path under 'out': part '../x' is not a valid name: it starts with '.'");
    // The part is quoted for a message: control characters escaped, so the message stays one line.
    EXPECT_EQ(refusal("out", {"a\nb"}).find('\n'), std::string::npos);
}

// What it returns is inside OUT, whatever OUT is, for every good part.
TEST(OutputPath, EveryResultIsInsideOut) {
    for (const fs::path out : {"out", "out/", "./out", "/tmp/x/out/inner", ".", "..", "/", "a/../b"}) {
        const fs::path result = output_path(out, {"seed_drop", "model", "ball.csv"});
        const fs::path relative = result.lexically_relative(out.lexically_normal());
        EXPECT_EQ(relative, fs::path("seed_drop/model/ball.csv")) << out << " gave " << result;
    }
}

TEST(OutputPath, ReservedNamesAreTheTopOfOutIgnoringCase) {
    for (const std::string name : {"metrics.csv", "checks.csv", "run_info.csv", "work_precision.csv", "bench.csv",
                                   "stability_map.csv", "report.html", "report.md", "cases", "converged", "Cases",
                                   "METRICS.CSV", "failures.csv", "junit.xml", "coverage.csv", "Coverage.CSV"})
        EXPECT_TRUE(is_reserved_output_name(name)) << name;
    for (const std::string name : {"seed_drop", "metrics", "ball.csv", "model", "frames", "case"})
        EXPECT_FALSE(is_reserved_output_name(name)) << name;
}

}  // namespace
}  // namespace tramp
