// The sections of report.html, each rendered by its own html_*.cpp and joined by html_page.cpp.
// Every piece of text from the tables goes through xml_escaped; the page is well-formed XML
// (XHTML syntax in an HTML5 document), which the tests check.
#pragma once

#include "reports/run_data.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace tramp::reports::html {

// A fragment id for a case, unique by its position: "case-3-seed_drop".
std::string case_anchor(std::size_t index, const std::string& name);

// <table> with a header row; cells are escaped here; `classes` (optional, per row) styles a row.
std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                  const std::vector<std::string>& classes = {}, std::size_t numeric_from = SIZE_MAX);

// One row of the checks table, and its header (used by the checks section and by each case).
std::vector<std::string> check_row(const CheckRow& c, bool with_case = true);
std::vector<std::string> check_header(bool with_case = true);

std::string diagnosis_section(const RunData& data);  // what broke, when a check failed (empty otherwise)
std::string summary_section(const RunData& data);  // verdict, worst discrepancy, provenance
std::string contents_section(const RunData& data);  // links to every section
std::string checks_section(const RunData& data);  // chart and table of every check
std::string stability_section(const RunData& data);  // one row per hard case (empty without any)
std::string coverage_section(const RunData& data);  // the features × judges matrix (empty without coverage.csv)
std::string case_section(const RunData& data, std::size_t index);
std::string studies_section(const RunData& data);  // work precision, bench, stability (if any)
std::string detectability_section(const RunData& data);  // tramp detect's table (empty without it)

}  // namespace tramp::reports::html
