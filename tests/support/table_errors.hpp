// What a table reader says of a damaged file: its InputError's message, or "no error".
#pragma once

#include "tables/case_table.hpp"

#include <filesystem>
#include <string>

namespace tramp::test {

template <typename Read>
std::string read_error(Read read, const std::filesystem::path& path) {
    try {
        (void)read(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace tramp::test
