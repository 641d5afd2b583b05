#include "tables/csv.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace csv = tramp::csv;

std::vector<std::string> texts(const std::vector<csv::Cell>& cells) {
    std::vector<std::string> out;
    for (const csv::Cell& cell : cells) out.push_back(cell.text);
    return out;
}

// Checks that an Error sits at file:line:column, its message starts with that location, contains
// `what` and is one line.
::testing::AssertionResult error_matches(const csv::Error& e, const std::string& file, int line, int column,
                                         const std::string& what) {
    const std::string message = e.what();
    const std::string prefix = file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
    if (e.file() != file || e.line() != line || e.column() != column)
        return ::testing::AssertionFailure()
            << "error at " << e.file() << ":" << e.line() << ":" << e.column() << ", message: " << message;
    if (!message.starts_with(prefix)) return ::testing::AssertionFailure() << "bad prefix: " << message;
    if (message.find(what) == std::string::npos)
        return ::testing::AssertionFailure() << "message lacks \"" << what << "\": " << message;
    if (message.find_first_of("\r\n") != std::string::npos)
        return ::testing::AssertionFailure() << "message spans lines: " << message;
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult parse_fails_at(const std::string& text, int line, int column, const std::string& what) {
    try {
        csv::parse(text, "t.csv");
    } catch (const csv::Error& e) {
        return error_matches(e, "t.csv", line, column, what);
    }
    return ::testing::AssertionFailure() << "parsed without error";
}

// Number cells sit at 4:7 so the test sees the cell's position, not a default, in the message.
csv::Cell number_cell(const std::string& text) { return csv::Cell{text, 4, 7}; }

::testing::AssertionResult number_fails(const std::string& text, const std::string& what) {
    try {
        const double value = csv::parse_number(number_cell(text), "t.csv", "dt");
        return ::testing::AssertionFailure() << "accepted as " << value;
    } catch (const csv::Error& e) {
        return error_matches(e, "t.csv", 4, 7, "column 'dt': " + what);
    }
}

::testing::AssertionResult integer_fails(const std::string& text, const std::string& what) {
    try {
        const long value = csv::parse_integer(number_cell(text), "t.csv", "steps");
        return ::testing::AssertionFailure() << "accepted as " << value;
    } catch (const csv::Error& e) {
        return error_matches(e, "t.csv", 4, 7, "column 'steps': " + what);
    }
}

// ---------------------------------------------------------------------------------------------

TEST(CsvParse, ReadsHeaderRowsAndPositions) {
    const csv::Table t = csv::parse("a,b,c\n1,2,3\n4,5,6\n", "t.csv");
    EXPECT_EQ(t.file, "t.csv");
    EXPECT_EQ(texts(t.header), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(t.header[2].line, 1);
    EXPECT_EQ(t.header[2].column, 5);
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0].line, 2);
    EXPECT_EQ(texts(t.rows[0].cells), (std::vector<std::string>{"1", "2", "3"}));
    EXPECT_EQ(t.rows[1].line, 3);
    EXPECT_EQ(t.rows[1].cells[1].line, 3);
    EXPECT_EQ(t.rows[1].cells[1].column, 3);
}

TEST(CsvParse, ColumnLooksUpHeaderNames) {
    const csv::Table t = csv::parse("a,b\n", "t.csv");
    EXPECT_EQ(t.column("a"), 0);
    EXPECT_EQ(t.column("b"), 1);
    EXPECT_EQ(t.column("c"), -1);
    EXPECT_EQ(t.column(""), -1);
    EXPECT_EQ(t.column("A"), -1);  // exact match only
    EXPECT_TRUE(t.rows.empty());
}

TEST(CsvParse, QuotedFieldsHoldCommasQuotesAndNewlines) {
    const std::string text =
        "name,note,n\n"
        "\"Smith, J\",\"said \"\"hi\"\"\",1\n"
        "\"multi\nline\",x,2\n"
        "plain,\"\",3\n";
    const csv::Table t = csv::parse(text, "t.csv");
    ASSERT_EQ(t.rows.size(), 3u);
    EXPECT_EQ(texts(t.rows[0].cells), (std::vector<std::string>{"Smith, J", "said \"hi\"", "1"}));
    EXPECT_EQ(t.rows[0].cells[1].column, 12);  // at the opening quote
    EXPECT_EQ(t.rows[0].cells[2].column, 26);
    EXPECT_EQ(texts(t.rows[1].cells), (std::vector<std::string>{"multi\nline", "x", "2"}));
    EXPECT_EQ(t.rows[1].line, 3);  // where the record starts
    EXPECT_EQ(t.rows[1].cells[1].line, 4);
    EXPECT_EQ(t.rows[1].cells[1].column, 7);
    EXPECT_EQ(texts(t.rows[2].cells), (std::vector<std::string>{"plain", "", "3"}));
    EXPECT_EQ(t.rows[2].line, 5);
    EXPECT_EQ(t.rows[2].cells[1].column, 7);
    EXPECT_EQ(t.rows[2].cells[2].column, 10);
}

TEST(CsvParse, AcceptsCrlfLineEnds) {
    const csv::Table t = csv::parse("a,b\r\n1,2\r\n\r\n3,4\r\n", "t.csv");
    EXPECT_EQ(texts(t.header), (std::vector<std::string>{"a", "b"}));
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(texts(t.rows[0].cells), (std::vector<std::string>{"1", "2"}));
    EXPECT_EQ(t.rows[1].line, 4);
    EXPECT_EQ(t.rows[1].cells[1].column, 3);
}

TEST(CsvParse, KeepsCrlfInsideQuotedFieldVerbatim) {
    const csv::Table t = csv::parse("a\r\n\"x\r\ny\"\r\nz\r\n", "t.csv");
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0].cells[0].text, "x\r\ny");
    EXPECT_EQ(t.rows[1].line, 4);
}

TEST(CsvParse, StripsLeadingBomOnly) {
    const csv::Table t = csv::parse("\xEF\xBB\xBFid,v\n1,\xEF\xBB\xBFx\n", "t.csv");
    EXPECT_EQ(texts(t.header), (std::vector<std::string>{"id", "v"}));
    EXPECT_EQ(t.header[0].column, 1);  // the BOM is not counted
    EXPECT_EQ(t.header[1].column, 4);
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.rows[0].cells[1].text, "\xEF\xBB\xBFx");  // not at the start of the file: data
}

TEST(CsvParse, SkipsCommentLines) {
    const csv::Table t = csv::parse("# title\n# more\na,b\n# between\n1,2\n#last", "t.csv");
    EXPECT_EQ(t.header[0].line, 3);
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.rows[0].line, 5);
}

TEST(CsvParse, HashIsDataWhenNotAtRecordStart) {
    const csv::Table t = csv::parse("a,b\n1,#2\n\"x\n#not a comment\",3\n\"#q\",4\n", "t.csv");
    ASSERT_EQ(t.rows.size(), 3u);
    EXPECT_EQ(t.rows[0].cells[1].text, "#2");
    EXPECT_EQ(t.rows[1].cells[0].text, "x\n#not a comment");
    EXPECT_EQ(t.rows[2].cells[0].text, "#q");
    const csv::Table one = csv::parse("a\n #x\n", "t.csv");
    ASSERT_EQ(one.rows.size(), 1u);
    EXPECT_EQ(one.rows[0].cells[0].text, " #x");
}

TEST(CsvParse, SkipsBlankLines) {
    const csv::Table t = csv::parse("\n\na,b\n\n1,2\n\r\n\n3,4\n\n", "t.csv");
    EXPECT_EQ(t.header[0].line, 3);
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0].line, 5);
    EXPECT_EQ(t.rows[1].line, 8);
}

TEST(CsvParse, LastLineNeedsNoLineEnd) {
    const csv::Table t = csv::parse("a,b\n1,2", "t.csv");
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(texts(t.rows[0].cells), (std::vector<std::string>{"1", "2"}));
    const csv::Table quoted = csv::parse("a,b\n1,\"2\"", "t.csv");
    EXPECT_EQ(quoted.rows[0].cells[1].text, "2");
}

TEST(CsvParse, TrailingCommaMakesEmptyLastCell) {
    const csv::Table t = csv::parse("a,b,c\n1,2,\n", "t.csv");
    EXPECT_EQ(t.rows[0].cells[2].text, "");
    EXPECT_EQ(t.rows[0].cells[2].column, 5);
    const csv::Table at_end = csv::parse("a,b\n1,", "t.csv");
    EXPECT_EQ(at_end.rows[0].cells[1].text, "");
    EXPECT_EQ(at_end.rows[0].cells[1].column, 3);
}

TEST(CsvParse, DoesNotTrimCells) {
    const csv::Table t = csv::parse("a,b\n 1 ,\t2\n", "t.csv");
    EXPECT_EQ(texts(t.rows[0].cells), (std::vector<std::string>{" 1 ", "\t2"}));
}

TEST(CsvParse, AcceptsValidMultibyteUtf8) {
    const csv::Table t = csv::parse(
        "gr\xC3\xB6\xC3\x9F"
        "e,\xE2\x82\xAC,\xF0\x9D\x84\x9E\n1,2,3\n",
        "t.csv");
    EXPECT_EQ(t.column("gr\xC3\xB6\xC3\x9F"
                       "e"),
              0);
    EXPECT_EQ(t.header[1].column, 9);  // columns count bytes; the first name is 7
    EXPECT_EQ(t.header[2].column, 13);
}

// ---------------------------------------------------------------------------------------------

TEST(CsvParseError, EmptyFile) {
    EXPECT_TRUE(parse_fails_at("", 1, 1, "empty file, expected a header row"));
    EXPECT_TRUE(parse_fails_at("\xEF\xBB\xBF", 1, 1, "empty file, expected a header row"));
    EXPECT_TRUE(parse_fails_at("# only a comment\n\n# another\n", 1, 1, "empty file, expected a header row"));
    EXPECT_TRUE(parse_fails_at("\r\n\n", 1, 1, "empty file, expected a header row"));
}

TEST(CsvParseError, QuoteInsideUnquotedField) {
    EXPECT_TRUE(parse_fails_at("a,b\nx,y\"z\n", 2, 4, "quote inside an unquoted field"));
    EXPECT_TRUE(parse_fails_at("a,b\n1, \"2\"\n", 2, 4, "quote inside an unquoted field"));
    EXPECT_TRUE(parse_fails_at("a\"b\n", 1, 2, "quote inside an unquoted field"));
}

TEST(CsvParseError, TextAfterClosingQuote) {
    EXPECT_TRUE(parse_fails_at("a,b\n\"x\"y,2\n", 2, 4, "unexpected text after the closing quote"));
    EXPECT_TRUE(parse_fails_at("a,b\n1,\"x\" \n", 2, 6, "unexpected text after the closing quote"));
}

TEST(CsvParseError, UnterminatedQuotedFieldPointsAtOpeningQuote) {
    EXPECT_TRUE(parse_fails_at("a,b\n1,2\n3,\"never\nclosed\n", 3, 3, "quoted field is never closed"));
    EXPECT_TRUE(parse_fails_at("\"a,b\n", 1, 1, "quoted field is never closed"));
    EXPECT_TRUE(parse_fails_at("a\n\"x\"\"", 2, 1, "quoted field is never closed"));  // "" is a quote, not the end
}

TEST(CsvParseError, CarriageReturnWithoutLineFeed) {
    EXPECT_TRUE(parse_fails_at("a,b\n1\r2,3\n", 2, 2, "carriage return without a line feed"));
    EXPECT_TRUE(parse_fails_at("a,b\n1,2\r", 2, 4, "carriage return without a line feed"));
    EXPECT_TRUE(parse_fails_at("a\n\"x\"\ry\n", 2, 4, "carriage return without a line feed"));
    EXPECT_TRUE(parse_fails_at("a\n\r", 2, 1, "carriage return without a line feed"));
}

TEST(CsvParseError, InvalidUtf8) {
    EXPECT_TRUE(parse_fails_at("a,b\n1,\xFF\n", 2, 3, "invalid UTF-8 (byte 0xFF)"));
    EXPECT_TRUE(parse_fails_at("a,b\n\xC3\xBC,\xC3(\n", 2, 4, "invalid UTF-8 (byte 0xC3)"));  // truncated
    EXPECT_TRUE(parse_fails_at("\xC0\x80\n", 1, 1, "invalid UTF-8"));  // overlong
    EXPECT_TRUE(parse_fails_at("x,\xE0\x80\x80\n", 1, 3, "invalid UTF-8"));  // overlong
    EXPECT_TRUE(parse_fails_at("x,\xED\xA0\x80\n", 1, 3, "invalid UTF-8"));  // surrogate
    EXPECT_TRUE(parse_fails_at("x,\xF4\x90\x80\x80\n", 1, 3, "invalid UTF-8"));  // > U+10FFFF
    EXPECT_TRUE(parse_fails_at("x,y\n\x80\n", 2, 1, "invalid UTF-8 (byte 0x80)"));  // stray continuation
    EXPECT_TRUE(parse_fails_at("a\n\xE2\x82", 2, 1, "invalid UTF-8"));  // cut off at end
    EXPECT_TRUE(parse_fails_at("a\n\"ok\n\xFE\"\n", 3, 1, "invalid UTF-8"));  // inside quotes too
}

TEST(CsvParseError, TooManyCellsPointsAtFirstExtraCell) {
    EXPECT_TRUE(parse_fails_at("a,b,c\n1,2,3\n1,2,3,4,5\n", 3, 7, "row has 5 cells, header has 3"));
    EXPECT_TRUE(parse_fails_at("a\n1,\n", 2, 3, "row has 2 cells, header has 1"));
}

TEST(CsvParseError, TooFewCellsPointsAtEndOfLine) {
    EXPECT_TRUE(parse_fails_at("a,b,c,d,e\n1,2,3\n", 2, 6, "row has 3 cells, header has 5"));
    EXPECT_TRUE(parse_fails_at("a,b\n1", 2, 2, "row has 1 cell, header has 2"));
    EXPECT_TRUE(parse_fails_at("a,b,c\r\n1,2\r\n", 2, 4, "row has 2 cells, header has 3"));
}

TEST(CsvParseError, TooFewCellsInMultiLineRowNamesWhereRowStarts) {
    EXPECT_TRUE(parse_fails_at("a,b,c\n\"x\ny\",2\n", 3, 5, "row has 2 cells, header has 3 (row starts at line 2)"));
}

TEST(CsvParseError, EmptyColumnName) {
    EXPECT_TRUE(parse_fails_at("a,,b\n", 1, 3, "empty column name"));
    EXPECT_TRUE(parse_fails_at("a,b,\n", 1, 5, "empty column name"));
    EXPECT_TRUE(parse_fails_at("\n\"\",a\n", 2, 1, "empty column name"));
}

TEST(CsvParseError, DuplicateColumnName) {
    EXPECT_TRUE(parse_fails_at("a,b,a\n", 1, 5, "duplicate column name 'a' (first at 1:1)"));
}

TEST(CsvParseError, ColumnNameWithSurroundingSpaces) {
    EXPECT_TRUE(parse_fails_at("t, dt\n", 1, 3, "column name ' dt' has surrounding spaces"));
    EXPECT_TRUE(parse_fails_at("dt ,x\n", 1, 1, "column name 'dt ' has surrounding spaces"));
    EXPECT_TRUE(parse_fails_at("x,\"\tdt\"\n", 1, 3, "column name '\\tdt' has surrounding spaces"));
    EXPECT_TRUE(parse_fails_at("  \n", 1, 1, "column name '  ' has surrounding spaces"));
}

TEST(CsvParseError, MessageStaysOnOneLineForMultiLineText) {
    EXPECT_TRUE(parse_fails_at("\"x\ny\",\"x\ny\"\n", 2, 4, "duplicate column name 'x\\ny' (first at 1:1)"));
}

TEST(CsvParseError, ReportsFirstProblemInFile) {
    EXPECT_TRUE(parse_fails_at("a,b\n1\n1,2,3\n\"open\n", 2, 2, "row has 1 cell"));
}

// ---------------------------------------------------------------------------------------------

TEST(CsvNumber, ParsesDecimalNumbers) {
    const auto parse = [](const std::string& text) { return csv::parse_number(number_cell(text), "t.csv", "dt"); };
    EXPECT_EQ(parse("1e-3"), 1e-3);
    EXPECT_EQ(parse("-0.5"), -0.5);
    EXPECT_EQ(parse("0"), 0.0);
    EXPECT_EQ(parse("42"), 42.0);
    EXPECT_EQ(parse("1.5E+10"), 1.5e10);
    EXPECT_EQ(parse("123.456"), 123.456);
    EXPECT_TRUE(std::signbit(parse("-0")));
}

TEST(CsvNumber, RejectsNonNumbers) {
    EXPECT_TRUE(number_fails("abc", "'abc' is not a number"));
    EXPECT_TRUE(number_fails("1.0x", "'1.0x' is not a number"));
    EXPECT_TRUE(number_fails(" 1", "' 1' is not a number"));
    EXPECT_TRUE(number_fails("1 ", "'1 ' is not a number"));
    EXPECT_TRUE(number_fails("", "'' is not a number"));
    EXPECT_TRUE(number_fails("+1", "'+1' is not a number"));
    EXPECT_TRUE(number_fails("0x10", "'0x10' is not a number"));
    EXPECT_TRUE(number_fails("1,5", "'1,5' is not a number"));
    EXPECT_TRUE(number_fails("1\n2", "'1\\n2' is not a number"));
}

TEST(CsvNumber, RejectsNonFiniteAndOutOfRange) {
    EXPECT_TRUE(number_fails("nan", "'nan' is not a finite number"));
    EXPECT_TRUE(number_fails("inf", "'inf' is not a finite number"));
    EXPECT_TRUE(number_fails("-inf", "'-inf' is not a finite number"));
    EXPECT_TRUE(number_fails("infinity", "'infinity' is not a finite number"));
    EXPECT_TRUE(number_fails("1e400", "'1e400' is out of range for a double"));
}

TEST(CsvNumber, ParsesIntegers) {
    const auto parse = [](const std::string& text) { return csv::parse_integer(number_cell(text), "t.csv", "steps"); };
    EXPECT_EQ(parse("42"), 42);
    EXPECT_EQ(parse("-7"), -7);
    EXPECT_EQ(parse("0"), 0);
    EXPECT_EQ(parse("9223372036854775807"), std::numeric_limits<long>::max());
}

TEST(CsvNumber, RejectsNonIntegers) {
    EXPECT_TRUE(integer_fails("7.5", "'7.5' is not an integer"));
    EXPECT_TRUE(integer_fails("1e3", "'1e3' is not an integer"));
    EXPECT_TRUE(integer_fails("", "'' is not an integer"));
    EXPECT_TRUE(integer_fails(" 1", "' 1' is not an integer"));
    EXPECT_TRUE(integer_fails("+3", "'+3' is not an integer"));
    EXPECT_TRUE(integer_fails("abc", "'abc' is not an integer"));
    EXPECT_TRUE(integer_fails("nan", "'nan' is not an integer"));
    EXPECT_TRUE(integer_fails("99999999999999999999", "'99999999999999999999' is out of range for an integer"));
}

TEST(CsvNumber, FormatsShortestText) {
    EXPECT_EQ(csv::format_number(0.1), "0.1");
    EXPECT_EQ(csv::format_number(1.0), "1");
    EXPECT_EQ(csv::format_number(-0.5), "-0.5");
    EXPECT_EQ(csv::format_number(0.0), "0");
    EXPECT_EQ(csv::format_number(-0.0), "-0");
    EXPECT_EQ(csv::format_number(1e300), "1e+300");
}

TEST(CsvNumber, FormatsNonFinite) {
    EXPECT_EQ(csv::format_number(std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(csv::format_number(-std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(csv::format_number(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(csv::format_number(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(CsvNumber, FormatRoundTripsExactly) {
    const std::vector<double> values = {0.1,
                                        1.0 / 3.0,
                                        -0.5,
                                        1e-3,
                                        6.02214076e23,
                                        1e-300,
                                        123456789.123456789,
                                        std::numbers::pi,
                                        -0.0,
                                        std::nextafter(1.0, 2.0),
                                        std::numeric_limits<double>::denorm_min(),
                                        std::numeric_limits<double>::min(),
                                        std::numeric_limits<double>::max(),
                                        std::numeric_limits<double>::lowest()};
    for (const double value : values) {
        const std::string text = csv::format_number(value);
        const double back = csv::parse_number(number_cell(text), "t.csv", "x");
        EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(value)) << text;
    }
}

// ---------------------------------------------------------------------------------------------

TEST(CsvFormatRow, LeavesPlainFieldsUnquoted) {
    EXPECT_EQ(csv::format_row({"a", "b", "c"}), "a,b,c\n");
    EXPECT_EQ(csv::format_row({" padded ", "#not first", ""}), " padded ,#not first,\n");
    EXPECT_EQ(csv::format_row({"", ""}), ",\n");
}

TEST(CsvFormatRow, QuotesCommaQuoteCrLf) {
    EXPECT_EQ(csv::format_row({"x,y", "say \"hi\"", "l1\nl2", "cr\r"}),
              "\"x,y\",\"say \"\"hi\"\"\",\"l1\nl2\",\"cr\r\"\n");
}

TEST(CsvFormatRow, QuotesWhatWouldReadAsCommentOrBlankLine) {
    EXPECT_EQ(csv::format_row({"#first", "b"}), "\"#first\",b\n");
    EXPECT_EQ(csv::format_row({""}), "\"\"\n");
}

TEST(CsvFormatRow, RoundTripsTrickyFieldsThroughParse) {
    const std::vector<std::string> fields = {"",           "a",          " padded ",  "  ",
                                             ",",          ",,",         "\"",        "\"\"",
                                             "say \"hi\"", "\"quoted\"", "\n",        "\r\n",
                                             "\r",         "a\nb",       "x\r\ny",    "#",
                                             "#hash",      "trailing,",  "tab\there", "\xC3\xBCn\xC3\xAF \xE2\x9C\x93",
                                             "end\"",      "1e-3"};
    const std::vector<std::string> names = {"#h", "a,b", "q\"", "multi\nline", "x", "\xC3\xA9t\xC3\xA9"};
    std::mt19937 rng(20240611);
    const auto pick = [&rng](const std::vector<std::string>& pool) { return pool[rng() % pool.size()]; };
    for (int trial = 0; trial < 500; ++trial) {
        const std::size_t width = 1 + rng() % 4;
        std::vector<std::string> header;
        for (std::size_t c = 0; c < width; ++c) header.push_back(pick(names) + std::to_string(c));  // unique
        std::vector<std::vector<std::string>> rows(rng() % 5);
        for (auto& row : rows)
            for (std::size_t c = 0; c < width; ++c) row.push_back(pick(fields));

        std::string text = csv::format_row(header);
        for (const auto& row : rows) text += csv::format_row(row);
        const csv::Table t = csv::parse(text, "t.csv");
        ASSERT_EQ(texts(t.header), header) << text;
        ASSERT_EQ(t.rows.size(), rows.size()) << text;
        for (std::size_t r = 0; r < rows.size(); ++r) ASSERT_EQ(texts(t.rows[r].cells), rows[r]) << text;
    }
}

// ---------------------------------------------------------------------------------------------

// Each test gets its own empty folder, so "no temp file remains" can be checked by listing it.
class CsvFiles : public ::testing::Test {
protected:
    void SetUp() override {
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        dir_ = fs::temp_directory_path() / ("tramp_csv_test_" + std::to_string(::getpid()) + "_" + test);
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
    }

    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
    static std::string slurp(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream out;
        out << in.rdbuf();
        return out.str();
    }
    static void put(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

    fs::path dir_;
};

TEST_F(CsvFiles, ReadFileParsesFile) {
    put(dir_ / "in.csv", "\xEF\xBB\xBF# case\r\nt,x\r\n0,1.5\r\n");
    const csv::Table t = csv::read_file(dir_ / "in.csv");
    EXPECT_EQ(t.file, (dir_ / "in.csv").string());
    EXPECT_EQ(texts(t.header), (std::vector<std::string>{"t", "x"}));
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(csv::parse_number(t.rows[0].cells[1], t.file, "x"), 1.5);
}

TEST_F(CsvFiles, ReadFileErrorsNameThePath) {
    const fs::path path = dir_ / "bad.csv";
    put(path, "a,b\n1\n");
    try {
        csv::read_file(path);
        FAIL() << "no error";
    } catch (const csv::Error& e) {
        EXPECT_TRUE(error_matches(e, path.string(), 2, 2, "row has 1 cell, header has 2"));
    }
}

TEST_F(CsvFiles, ReadFileMissingFileCannotOpen) {
    const fs::path path = dir_ / "missing.csv";
    try {
        csv::read_file(path);
        FAIL() << "no error";
    } catch (const csv::Error& e) {
        EXPECT_EQ(e.file(), path.string());
        EXPECT_EQ(e.line(), 0);
        EXPECT_EQ(e.column(), 0);
        EXPECT_EQ(std::string(e.what()), path.string() + ": cannot open: No such file or directory");
    }
}

TEST_F(CsvFiles, ReadFileDirectoryCannotOpen) {
    try {
        csv::read_file(dir_);
        FAIL() << "no error";
    } catch (const csv::Error& e) {
        EXPECT_EQ(e.line(), 0);
        EXPECT_EQ(std::string(e.what()), dir_.string() + ": cannot open: is a directory");
    }
}

TEST_F(CsvFiles, WriteFileAtomicProducesFileAndNoTempFile) {
    const fs::path path = dir_ / "out.csv";
    csv::write_file_atomic(path, {"t", "note"}, {{"0", "a,b"}, {"0.5", ""}});
    EXPECT_EQ(entries(), (std::vector<std::string>{"out.csv"}));
    EXPECT_EQ(slurp(path), "t,note\n0,\"a,b\"\n0.5,\n");
    const csv::Table t = csv::read_file(path);
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0].cells[1].text, "a,b");
}

TEST_F(CsvFiles, WriteFileAtomicReplacesExistingFile) {
    const fs::path path = dir_ / "out.csv";
    put(path, "old content that is longer than the new content\n");
    csv::write_file_atomic(path, {"a"}, {{"1"}});
    EXPECT_EQ(slurp(path), "a\n1\n");
    EXPECT_EQ(entries(), (std::vector<std::string>{"out.csv"}));
}

TEST_F(CsvFiles, WriteFileAtomicIntoMissingDirectoryThrowsAndLeavesNothing) {
    const fs::path path = dir_ / "no_such_dir" / "out.csv";
    try {
        csv::write_file_atomic(path, {"a"}, {{"1"}});
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir_ / "no_such_dir"));
    EXPECT_TRUE(entries().empty());
}

TEST_F(CsvFiles, WriteFileAtomicRejectsRaggedRowsAndKeepsOldFile) {
    const fs::path path = dir_ / "out.csv";
    put(path, "old\n");
    try {
        csv::write_file_atomic(path, {"a", "b"}, {{"1", "2"}, {"3"}});
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write " + path.string() + ": row 2 has 1 field, header has 2");
    }
    EXPECT_THROW(csv::write_file_atomic(path, {}, {}), std::runtime_error);
    EXPECT_EQ(slurp(path), "old\n");
    EXPECT_EQ(entries(), (std::vector<std::string>{"out.csv"}));
}

TEST_F(CsvFiles, WriteTextAtomicWritesExactBytes) {
    const fs::path path = dir_ / "page.html";
    const std::string text = std::string("<p>\r\nno final newline \0 nul", 27);
    csv::write_text_atomic(path, text);
    EXPECT_EQ(slurp(path), text);
    EXPECT_EQ(entries(), (std::vector<std::string>{"page.html"}));
}

TEST_F(CsvFiles, WriteTextAtomicRenameFailureRemovesTempFile) {
    const fs::path path = dir_ / "taken";
    fs::create_directory(path);  // a directory cannot be replaced by a file
    try {
        csv::write_text_atomic(path, "x");
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_directory(path));
    EXPECT_EQ(entries(), (std::vector<std::string>{"taken"}));
}

}  // namespace
