// Names of cases, scenes and engines are identifiers: each becomes one folder or file name under
// the output folder (OUT/<case>/<engine>/ball.csv, OUT/converged/<case>/<engine>.csv), so a name
// must be one harmless path component on every file system the outputs may be copied to.
//
// The rule (cases/README.md states the same):
//   - 1 to 64 characters;
//   - only ASCII letters (A-Z, a-z), digits (0-9), '_', '-' and '.';
//     so no '/', '\', space, control character or non-ASCII byte;
//   - not starting with '.' (rules out ".", "..", hidden files) and not ending with '.'
//     (Windows drops a trailing dot, so "a." would be the folder "a");
//   - not a Windows device name, in any letter case and with or without an extension: CON, PRN,
//     AUX, NUL, COM0-COM9, LPT0-LPT9 ("con", "NUL.csv" and "com1.tar.gz" are all refused);
//   - unique ignoring letter case among the names of its kind (two cases "Drop" and "drop" would
//     share one folder on a case-insensitive file system); identifier_fold() gives the key.
// The case-table loader (suite/case_table.cpp) applies the rule to every case and scene name and
// the known engines are identifiers; suite/names.hpp applies it to names read from other tables
// or made by a generator, and suite/output_paths.hpp refuses any path part that breaks it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace tramp {

inline constexpr std::size_t kIdentifierMaxLength = 64;

// Why `name` is not an identifier, as a phrase to follow "... is not a valid name: " (e.g. "it
// starts with '.'", "'/' at character 3 is not allowed (...)"), one line, naming the first problem
// from the left; nullopt when it is one. Uniqueness is the caller's to check.
std::optional<std::string> identifier_problem(std::string_view name);

inline bool is_identifier(std::string_view name) { return !identifier_problem(name); }

// The key two identifiers share when they differ only in letter case: ASCII lower case.
std::string identifier_fold(std::string_view name);

}  // namespace tramp
