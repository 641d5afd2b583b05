// Names of cases, scenes and engines are identifiers: each becomes one folder or file name under
// the output folder (OUT/<case>/<engine>/ball.csv, OUT/converged/<case>/<engine>.csv), so a name
// must be one harmless path component on every file system the outputs may be copied to.
//
// The rule (docs/tables.md, Names, is the statement; this is its summary for the code):
//   - 1 to 64 characters;
//   - only ASCII letters (A-Z, a-z), digits (0-9), '_', '-' and '.';
//     so no '/', '\', space, control character or non-ASCII byte;
//   - not starting with '.' (rules out ".", "..", hidden files) and not ending with '.'
//     (Windows drops a trailing dot, so "a." would be the folder "a");
//   - not a Windows device name, in any letter case and with or without an extension: CON, PRN,
//     AUX, NUL, COM0-COM9, LPT0-LPT9 ("con", "NUL.csv" and "com1.tar.gz" are all refused);
//   - unique ignoring letter case among the names of its kind (two cases "Drop" and "drop" would
//     share one folder on a case-insensitive file system); identifier_fold() gives the key.
// Besides, a case name must not be one of the names written at the top of OUT (metrics.csv,
// cases, converged, ...: is_reserved_output_name in tables/output_paths.hpp), and a case lists
// each engine once.
// The case-table loader (tables/case_table.cpp) applies the rule to every case and scene name, and
// the known engines are identifiers; tables/names.hpp applies it to names read from other tables
// (a report, `tramp merge`) or made by a generator (`--random`), and tables/output_paths.hpp
// refuses any path part that breaks it. identifier_problem() below checks everything but
// uniqueness.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace tramp {

inline constexpr std::size_t kIdentifierMaxLength = 64;

// Why `name` is not an identifier, as a phrase to follow "... is not a valid name: ", one line;
// nullopt when it is one. The checks, in order: empty ("it is empty"), a leading dot ("it starts
// with '.'"), the first character not allowed ("'/' at character 1 is not allowed (only ASCII
// letters, digits, '_', '-' and '.')", "byte 0x01 at character 2 ...", "a space at ..."), a
// trailing dot, the length ("it has 65 characters, at most 64 are allowed"), a device name ("it
// names the Windows device CON (in any letter case, with any extension)"). Uniqueness is the
// caller's to check.
std::optional<std::string> identifier_problem(std::string_view name);

inline bool is_identifier(std::string_view name) { return !identifier_problem(name); }

// The key two identifiers share when they differ only in letter case: ASCII lower case.
std::string identifier_fold(std::string_view name);

}  // namespace tramp
