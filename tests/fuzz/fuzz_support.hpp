// Shared by the fuzz targets: how a finding is reported. A finding aborts, so libFuzzer saves the
// input as a crash-* artifact and tests/fuzz/run fails.
#pragma once

#include <stdlib.h>  // mkdtemp

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace tramp_fuzz {

[[noreturn]] inline void bug(std::string_view what, std::string_view detail = {}) {
    std::fprintf(stderr, "\n==tramp-fuzz== BUG: %.*s\n==tramp-fuzz== detail: %.*s\n", static_cast<int>(what.size()),
                 what.data(), static_cast<int>(detail.size()), detail.data());
    std::fflush(stderr);
    std::abort();
}

// TRAMP_FUZZ_LENIENT=1 turns off the contract checks that are not memory or UB safety (one-line
// messages, the CSV round trip), to keep hunting crashes while a known contract finding is open.
inline bool strict() {
    static const bool value = [] {
        const char* lenient = std::getenv("TRAMP_FUZZ_LENIENT");
        return !(lenient && *lenient && std::string(lenient) != "0");
    }();
    return value;
}

// docs/cli.md: bad input ends with a one-line message on stderr. `tramp` prints what() as it is, so a
// message with a line break (e.g. a quoted cell's newline copied in raw) breaks that contract.
inline void require_one_line(std::string_view message, std::string_view kind) {
    if (message.empty()) bug(std::string(kind) + " with an empty message");
    if (strict() && message.find_first_of("\r\n") != std::string_view::npos)
        bug(std::string(kind) + " message is not one line", message);
}

// A fuzz input as up to `separators` + 1 sections split at NUL bytes (a table may not hold NUL, so
// it is the one byte that can separate tables); the last section keeps any further NULs.
inline std::vector<std::string> split_sections(const std::uint8_t* data, std::size_t size, std::size_t separators) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> sections;
    std::size_t start = 0;
    while (sections.size() < separators) {
        const std::size_t nul = input.find('\0', start);
        if (nul == std::string::npos) break;
        sections.push_back(input.substr(start, nul - start));
        start = nul + 1;
    }
    sections.push_back(input.substr(start));
    return sections;
}

// One scratch folder per fuzzer process, reused for every input and removed at exit; `prefix`
// names it in the temp directory (the first call's counts).
inline const std::filesystem::path& scratch_folder(const char* prefix) {
    static const std::filesystem::path dir = [prefix] {
        std::string pattern = (std::filesystem::temp_directory_path() / (std::string(prefix) + "-XXXXXX")).string();
        if (!::mkdtemp(pattern.data())) bug("cannot create a temp folder");
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(scratch_folder(""), ignored);
        });
        return std::filesystem::path(pattern);
    }();
    return dir;
}

}  // namespace tramp_fuzz
