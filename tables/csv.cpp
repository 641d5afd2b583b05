#include "tables/csv.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>

namespace tramp::csv {
namespace fs = std::filesystem;

namespace {

std::string location_prefix(const std::string& file, int line, int column) {
    if (line <= 0) return file + ": ";
    return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

// Shows user text inside an error message: in quotes, with control characters escaped so the
// message stays on one line, and cut short so one huge cell cannot flood the log.
std::string for_message(std::string_view text) {
    constexpr std::size_t max_shown = 60;
    std::size_t shown = std::min(text.size(), max_shown);
    // Never cut inside a UTF-8 sequence, or the message itself would be invalid UTF-8.
    while (shown < text.size() && shown > 0 && (static_cast<unsigned char>(text[shown]) & 0xC0) == 0x80) --shown;
    std::string out = "'";
    for (const char ch : text.substr(0, shown)) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '\n') {
            out += "\\n";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c < 0x20 || c == 0x7F) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned>(c));
            out += hex;
        } else {
            out += ch;
        }
    }
    if (shown < text.size()) out += "...";
    return out + "'";
}

std::string count_of(std::size_t n, const char* noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

std::string errno_reason() {
    return errno != 0 ? std::generic_category().message(errno) : std::string("unknown error");
}

// ---------------------------------------------------------------------------------------------
// Reading

std::string_view without_bom(std::string_view text) {
    constexpr std::string_view bom = "\xEF\xBB\xBF";
    if (text.starts_with(bom)) text.remove_prefix(bom.size());
    return text;
}

// Length of the valid UTF-8 sequence starting at text[i], or 0 when the bytes there are not valid
// UTF-8: stray continuation byte, overlong form, surrogate, code point above U+10FFFF, truncation.
std::size_t utf8_length(std::string_view text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    if (lead < 0x80) return 1;
    std::size_t length = 0;
    unsigned char low = 0x80;  // allowed range of the second byte; the lead byte narrows it
    unsigned char high = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        if (lead == 0xE0) low = 0xA0;  // overlong
        if (lead == 0xED) high = 0x9F;  // UTF-16 surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        if (lead == 0xF0) low = 0x90;  // overlong
        if (lead == 0xF4) high = 0x8F;  // above U+10FFFF
    } else {
        return 0;
    }
    if (i + length > text.size()) return 0;
    if (byte(i + 1) < low || byte(i + 1) > high) return 0;
    for (std::size_t k = 2; k < length; ++k)
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
    return length;
}

// Checked up front so the record parser can treat the text as plain bytes.
void check_utf8(std::string_view text, const std::string& file) {
    int line = 1;
    int column = 1;
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t length = utf8_length(text, i);
        if (length == 0) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(text[i])));
            throw Error(file, line, column, std::string("invalid UTF-8 (byte ") + hex + ")");
        }
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            column += static_cast<int>(length);
        }
        i += length;
    }
}

// Walks the text byte by byte and knows the physical line and column of the next byte.
class Scanner {
public:
    Scanner(std::string_view text, const std::string& file) : text_(text), file_(file) {}

    bool at_end() const { return pos_ >= text_.size(); }
    char peek() const { return text_[pos_]; }
    // LF or CRLF; a CR on its own is not a line end.
    bool at_line_end() const {
        if (at_end()) return false;
        if (text_[pos_] == '\n') return true;
        return text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n';
    }
    void advance() {
        if (text_[pos_] == '\n') {
            ++line_;
            column_ = 1;
        } else {
            ++column_;
        }
        ++pos_;
    }
    void skip_line_end() {
        if (peek() == '\r') advance();
        advance();
    }
    void skip_rest_of_line() {
        while (!at_end() && peek() != '\n') advance();
        if (!at_end()) advance();
    }

    int line() const { return line_; }
    int column() const { return column_; }
    const std::string& file() const { return file_; }
    Error error_here(const std::string& what) const { return Error(file_, line_, column_, what); }

private:
    std::string_view text_;
    const std::string& file_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int column_ = 1;
};

// A parsed record plus where it ends, which is where a missing cell is reported.
struct Record {
    Row row;
    int end_line = 0;
    int end_column = 0;
};

Cell read_quoted(Scanner& s) {
    Cell cell{"", s.line(), s.column()};
    s.advance();  // opening quote
    while (true) {
        // Point at the opening quote: the end of the file says nothing about where the mistake is.
        if (s.at_end()) throw Error(s.file(), cell.line, cell.column, "quoted field is never closed");
        const char c = s.peek();
        s.advance();
        if (c != '"') {
            cell.text += c;
            continue;
        }
        if (s.at_end() || s.peek() != '"') return cell;  // closing quote
        cell.text += '"';  // doubled quote stands for one quote
        s.advance();
    }
}

Cell read_unquoted(Scanner& s) {
    Cell cell{"", s.line(), s.column()};
    while (!s.at_end() && s.peek() != ',' && s.peek() != '\n' && s.peek() != '\r') {
        if (s.peek() == '"')
            throw s.error_here("quote inside an unquoted field (quote the whole field and double the inner quote)");
        cell.text += s.peek();
        s.advance();
    }
    return cell;
}

// Reads fields up to and including the record's line end (or the end of the text).
Record read_record(Scanner& s) {
    Record record;
    record.row.line = s.line();
    while (true) {
        const bool quoted_field = !s.at_end() && s.peek() == '"';
        record.row.cells.push_back(quoted_field ? read_quoted(s) : read_unquoted(s));
        record.end_line = s.line();
        record.end_column = s.column();
        if (s.at_end()) return record;
        if (s.at_line_end()) {
            s.skip_line_end();
            return record;
        }
        if (s.peek() == ',') {
            s.advance();
            continue;
        }
        if (s.peek() == '\r') throw s.error_here("carriage return without a line feed");
        throw s.error_here("unexpected text after the closing quote of a field");
    }
}

// The next record, skipping comments and blank lines. Both only count at the start of a record,
// so a '#' or an empty line inside a quoted field stays data.
std::optional<Record> next_record(Scanner& s) {
    while (!s.at_end()) {
        if (s.at_line_end()) {
            s.skip_line_end();
        } else if (s.peek() == '#') {
            s.skip_rest_of_line();
        } else {
            return read_record(s);
        }
    }
    return std::nullopt;
}

bool is_space(char c) { return c == ' ' || c == '\t'; }

// Names are looked up by exact text, so names that cannot be told apart or typed are refused.
void check_header(const std::vector<Cell>& header, const std::string& file) {
    for (std::size_t i = 0; i < header.size(); ++i) {
        const Cell& cell = header[i];
        if (cell.text.empty()) throw Error(file, cell.line, cell.column, "empty column name");
        if (is_space(cell.text.front()) || is_space(cell.text.back()))
            throw Error(file, cell.line, cell.column,
                        "column name " + for_message(cell.text) + " has surrounding spaces");
        for (std::size_t j = 0; j < i; ++j) {
            if (header[j].text != cell.text) continue;
            throw Error(file, cell.line, cell.column,
                        "duplicate column name " + for_message(cell.text) + " (first at " +
                            std::to_string(header[j].line) + ":" + std::to_string(header[j].column) + ")");
        }
    }
}

void check_row_width(const Record& record, std::size_t header_size, const std::string& file) {
    const std::vector<Cell>& cells = record.row.cells;
    if (cells.size() == header_size) return;
    const std::string what =
        "row has " + count_of(cells.size(), "cell") + ", header has " + std::to_string(header_size);
    if (cells.size() > header_size) {
        const Cell& extra = cells[header_size];
        throw Error(file, extra.line, extra.column, what);
    }
    // A quoted field can carry the record over several lines; then say where the row began.
    const bool multi_line = record.end_line != record.row.line;
    throw Error(file, record.end_line, record.end_column,
                multi_line ? what + " (row starts at line " + std::to_string(record.row.line) + ")" : what);
}

std::string read_whole_file(const fs::path& path) {
    const std::string name = path.string();
    std::error_code ignored;
    // Opening a directory "succeeds" on Linux and then reads nothing; say what is wrong instead.
    if (fs::is_directory(path, ignored)) throw Error(name, 0, 0, "cannot open: is a directory");
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(name, 0, 0, "cannot open: " + errno_reason());
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad()) throw Error(name, 0, 0, "cannot read: " + errno_reason());
    return content.str();
}

// ---------------------------------------------------------------------------------------------
// Writing

// Comma, quote, CR and LF would split or end the field. A leading '#' on the first field would
// turn the record into a comment, and a record of one empty field into a blank line; our reader
// would silently drop either, so they are quoted too, as is a leading byte order mark.
bool needs_quotes(std::string_view field, bool first, bool only) {
    if (field.find_first_of(",\"\r\n") != std::string_view::npos) return true;
    if (first && field.starts_with('#')) return true;
    // A byte order mark at the start of the file would be dropped as one.
    if (first && field.starts_with("\xEF\xBB\xBF")) return true;
    return only && field.empty();
}

void append_field(std::string& out, std::string_view field, bool quote) {
    if (!quote) {
        out += field;
        return;
    }
    out += '"';
    for (const char c : field) {
        if (c == '"') out += '"';
        out += c;
    }
    out += '"';
}

[[noreturn]] void write_failed(const fs::path& path, const std::string& why) {
    throw std::runtime_error("cannot write " + path.string() + ": " + why);
}

// Writes the whole text to `temp`; returns why it failed, or "" on success.
std::string write_temp(const fs::path& temp, std::string_view text) {
    errno = 0;
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return "cannot create " + temp.string() + ": " + errno_reason();
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) return "writing " + temp.string() + " failed: " + errno_reason();
    out.close();
    if (out.fail()) return "closing " + temp.string() + " failed: " + errno_reason();
    return "";
}

}  // namespace

Error::Error(const std::string& file, int line, int column, const std::string& what)
    : std::runtime_error(location_prefix(file, line, column) + what), file_(file), line_(line), column_(column) {}

int Table::column(std::string_view name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i].text == name) return static_cast<int>(i);
    return -1;
}

Table parse(std::string_view text, const std::string& file_name) {
    text = without_bom(text);
    check_utf8(text, file_name);
    Scanner scanner(text, file_name);
    std::optional<Record> header = next_record(scanner);
    if (!header) throw Error(file_name, 1, 1, "empty file, expected a header row");

    Table table;
    table.file = file_name;
    table.header = std::move(header->row.cells);
    check_header(table.header, file_name);
    // Row by row, so the first problem in the file is the one reported.
    while (std::optional<Record> record = next_record(scanner)) {
        check_row_width(*record, table.header.size(), file_name);
        table.rows.push_back(std::move(record->row));
    }
    return table;
}

Table read_file(const fs::path& path) { return parse(read_whole_file(path), path.string()); }

std::string format_row(const std::vector<std::string>& fields) {
    std::string out;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i > 0) out += ',';
        append_field(out, fields[i], needs_quotes(fields[i], i == 0, fields.size() == 1));
    }
    out += '\n';
    return out;
}

void write_file_atomic(const fs::path& path, const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows) {
    // Refuse what parse() would refuse, rather than writing a file nobody can read back.
    if (header.empty()) write_failed(path, "header has no columns");
    std::string text = format_row(header);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].size() != header.size())
            write_failed(path,
                         "row " + std::to_string(i + 1) + " has " + count_of(rows[i].size(), "field") +
                             ", header has " + std::to_string(header.size()));
        text += format_row(rows[i]);
    }
    write_text_atomic(path, text);
}

void write_text_atomic(const fs::path& path, std::string_view text) {
    // Same folder as the target, so the rename stays on one file system and is atomic; the pid
    // keeps parallel processes writing the same output from clobbering each other's temp file.
    fs::path temp = path;
    temp += ".tmp-" + std::to_string(::getpid());
    std::error_code ignored;
    if (const std::string why = write_temp(temp, text); !why.empty()) {
        fs::remove(temp, ignored);
        write_failed(path, why);
    }
    std::error_code ec;
    fs::rename(temp, path, ec);
    if (ec) {
        fs::remove(temp, ignored);
        write_failed(path, "cannot rename " + temp.string() + " over it: " + ec.message());
    }
}

std::string quoted_for_message(std::string_view text) { return for_message(text); }

std::string joined(const std::vector<std::string>& items, std::string_view separator) {
    std::string text;
    for (const auto& item : items) {
        if (!text.empty()) text += separator;
        text += item;
    }
    return text;
}

std::string format_number(double value) {
    if (std::isnan(value)) return "nan";  // to_chars may say "-nan"; the sign of a NaN means nothing here
    char buffer[32];  // the longest shortest-form double is 24 characters
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

double parse_number(const Cell& cell, const std::string& file, const std::string& column_name) {
    const std::string subject = "column " + for_message(column_name) + ": " + for_message(cell.text);
    const char* const end = cell.text.data() + cell.text.size();
    double value = 0;
    const auto [stop, ec] = std::from_chars(cell.text.data(), end, value);
    if (ec == std::errc::invalid_argument || stop != end)
        throw Error(file, cell.line, cell.column, subject + " is not a number");
    if (ec == std::errc::result_out_of_range)
        throw Error(file, cell.line, cell.column, subject + " is out of range for a double");
    // from_chars accepts "nan" and "inf"; an input file should never need them.
    if (!std::isfinite(value)) throw Error(file, cell.line, cell.column, subject + " is not a finite number");
    return value;
}

long parse_integer(const Cell& cell, const std::string& file, const std::string& column_name) {
    const std::string subject = "column " + for_message(column_name) + ": " + for_message(cell.text);
    const char* const end = cell.text.data() + cell.text.size();
    long value = 0;
    const auto [stop, ec] = std::from_chars(cell.text.data(), end, value);
    if (ec == std::errc::invalid_argument || stop != end)
        throw Error(file, cell.line, cell.column, subject + " is not an integer");
    if (ec == std::errc::result_out_of_range)
        throw Error(file, cell.line, cell.column, subject + " is out of range for an integer");
    return value;
}

}  // namespace tramp::csv
