// Small, strict CSV reader and writer for suite inputs and outputs.
//
// Reading is strict on purpose: a malformed case file should stop the run with a message that
// points at the exact spot, not be half-understood. Writing is atomic so an interrupted run never
// leaves a truncated result file behind.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace tramp::csv {

// A problem in an input file. The message is one line, "<file>:<line>:<column>: <what>", with a
// 1-based line and a 1-based column counted in bytes from the start of the physical line (a
// leading UTF-8 byte order mark is not counted). With line 0 (the file could not be read at all)
// the message is "<file>: <what>".
class Error : public std::runtime_error {
public:
    Error(const std::string& file, int line, int column, const std::string& what);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    int column() const { return column_; }

private:
    std::string file_;
    int line_;
    int column_;
};

// One field, with the position where it starts (for a quoted field: its opening quote).
struct Cell {
    std::string text;
    int line;
    int column;
};

// One data record; `line` is where it starts (a quoted field may carry it over several lines).
struct Row {
    int line;
    std::vector<Cell> cells;
};

struct Table {
    std::string file;  // name used in messages
    std::vector<Cell> header;  // header row cells (with positions)
    std::vector<Row> rows;  // data rows, comments and blank lines removed

    // Index of the header column called `name`, or -1.
    int column(std::string_view name) const;
};

// Reader rules: an optional UTF-8 BOM is dropped; the text must be valid UTF-8; LF and CRLF end
// lines; lines that start with '#' (at the start of a record) are comments and empty lines are
// skipped; RFC 4180 quoting. The first remaining record is the header: its names must be
// non-empty, unique and free of surrounding spaces. Every data row must have exactly as many
// cells as the header. Cells are never trimmed.
Table parse(std::string_view text, const std::string& file_name);  // throws Error

// parse() on the file's contents, with path.string() as the name in messages. A file that cannot
// be opened gives an Error at line 0: "<path>: cannot open: <reason>".
Table read_file(const std::filesystem::path& path);

// One record with RFC 4180 quoting and its LF line end. A field is quoted when it contains a
// comma, quote, CR or LF (inner quotes doubled). So that parse() reads back every row written,
// two more cases are quoted: a first field starting with '#' (would read as a comment) and a row
// made of a single empty field (would read as a blank line).
std::string format_row(const std::vector<std::string>& fields);

// Writes header and rows (each row exactly as wide as the header) via write_text_atomic().
// Throws std::runtime_error naming the path for an empty header or a ragged row.
void write_file_atomic(const std::filesystem::path& path, const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows);

// Writes `text` to "<path>.tmp-<pid>" in the same folder, flushes and checks the stream, then
// renames it over `path`. On any failure the temp file is removed and std::runtime_error naming
// the path is thrown; `path` itself is either untouched or completely replaced.
void write_text_atomic(const std::filesystem::path& path, std::string_view text);

// A list cell: the items joined by `separator` ("a;b;c"); empty for no items.
std::string joined(const std::vector<std::string>& items, std::string_view separator);

// Shortest text that reads back as exactly `value` (std::to_chars); "nan", "inf", "-inf" for
// non-finite values.
std::string format_number(double value);

// User text for an error message: in single quotes, control characters escaped (one line), cut
// short past 60 bytes. Every message that repeats a cell or argument goes through this.
std::string quoted_for_message(std::string_view text);

// The whole cell must be a finite decimal number (std::from_chars syntax: no surrounding spaces,
// no leading '+', no hex, no "nan"/"inf"). Throws Error at the cell, e.g.
// "<file>:<l>:<c>: column 'dt': 'abc' is not a number".
double parse_number(const Cell& cell, const std::string& file, const std::string& column_name);

// Like parse_number() for a whole decimal integer; rejects "7.5", "1e3" and out-of-range values.
long parse_integer(const Cell& cell, const std::string& file, const std::string& column_name);

}  // namespace tramp::csv
