// Helpers of the tests of the output tables (tests/tables/): what a reader says of a file, and
// what its rows are written as when they are read and written again.
#pragma once

#include "core/input_error.hpp"
#include "tables/case_table.hpp"
#include "tests/support/test_folder.hpp"

#include <filesystem>
#include <string>

namespace tramp::test {

// `text` written to `path` and read by `read`: its InputError's message, or "no error".
template <typename Read>
std::string read_error(Read read, const std::filesystem::path& path, const std::string& text) {
    write_text(path, text);
    try {
        (void)read(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

// The rows of `path` read by `read` and written by `write` beside it: the text of that file,
// which a table whose numbers round-trip (csv::format_number) makes the bytes of `path`, as
// `tramp merge` relies on.
template <typename Read, typename Write>
std::string rewritten(const std::filesystem::path& path, Read read, Write write) {
    const std::filesystem::path again = path.parent_path() / ("again-" + path.filename().string());
    write(again, read(path));
    return read_text(again);
}

}  // namespace tramp::test
