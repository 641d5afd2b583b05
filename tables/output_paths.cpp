#include "tables/output_paths.hpp"

#include "core/identifier.hpp"
#include "tables/csv.hpp"

#include <array>
#include <stdexcept>

namespace tramp {

namespace fs = std::filesystem;

namespace {

// Names tramp writes that are deliberately not identifiers (hidden, so no case can clash).
constexpr std::array<std::string_view, 1> kFixedNames = {".tramp-write-probe"};

// What tramp writes at the top of OUT (output_paths.hpp's layout).
constexpr std::array<std::string_view, 19> kTopLevelNames = {
    "metrics.csv",        "checks.csv",         "run_info.csv",
    "work_precision.csv", "bench.csv",          "stability_map.csv",
    "report.html",        "report.md",          "cases",
    "converged",          ".tramp-write-probe", "truth.csv",
    "failures.csv",       "junit.xml",          "bench_compare.csv",
    "bench_history.csv",  "detectability.csv",  "coverage.csv",
    "diagnosis.csv"};

bool is_fixed_name(std::string_view part) {
    for (const auto name : kFixedNames)
        if (part == name) return true;
    return false;
}

[[noreturn]] void refuse(const fs::path& out, const std::string& what) {
    throw std::invalid_argument("output path under " + csv::quoted_for_message(out.string()) + ": " + what);
}

}  // namespace

fs::path output_path(const fs::path& out, std::initializer_list<std::string_view> parts) {
    if (out.empty()) throw std::invalid_argument("output path: the output folder is empty");
    if (parts.size() == 0) refuse(out, "no part below the output folder");
    fs::path joined = out;
    fs::path expected;  // the parts alone, which is what the result must be relative to OUT
    for (const auto part : parts) {
        if (!is_fixed_name(part))
            if (const auto problem = identifier_problem(part))
                refuse(out, "part " + csv::quoted_for_message(part) + " is not a valid name: " + *problem);
        joined /= fs::path(part);
        expected /= fs::path(part);
    }
    // A part is one component without separators or dots of its own, so under the name rule this
    // cannot fail; it is the guarantee itself, so that an exception to the name rule cannot break it.
    const fs::path base = out.lexically_normal();
    const fs::path result = joined.lexically_normal();
    const fs::path relative = result.lexically_relative(base);
    if (relative.empty() || relative.is_absolute() || relative != expected || *relative.begin() == "..")
        refuse(out, csv::quoted_for_message(result.string()) + " is not inside the output folder");
    return result;
}

bool is_reserved_output_name(std::string_view name) {
    const std::string key = identifier_fold(name);
    for (const auto reserved : kTopLevelNames)
        if (key == reserved) return true;
    return false;
}

}  // namespace tramp
