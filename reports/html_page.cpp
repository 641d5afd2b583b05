// report.html: the page skeleton, its stylesheet, and the shared helpers of html_parts.hpp.
#include "reports/html_parts.hpp"
#include "reports/replay.hpp"
#include "reports/report.hpp"
#include "reports/svg.hpp"

#include <cctype>

namespace tramp::reports {

namespace html {

std::string case_anchor(std::size_t index, const std::string& name) {
    std::string id = "case-" + std::to_string(index) + "-";
    for (const unsigned char c : name) id += std::isalnum(c) || c == '_' || c == '-' ? static_cast<char>(c) : '_';
    return id;
}

std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                  const std::vector<std::string>& classes, std::size_t numeric_from) {
    std::string t = "<table>\n<thead><tr>";
    for (std::size_t c = 0; c < header.size(); ++c)
        t += (c >= numeric_from ? "<th class=\"num\">" : "<th>") + xml_escaped(header[c]) + "</th>";
    t += "</tr></thead>\n<tbody>\n";
    for (std::size_t r = 0; r < rows.size(); ++r) {
        t += r < classes.size() && !classes[r].empty() ? "<tr class=\"" + xml_escaped(classes[r]) + "\">" : "<tr>";
        for (std::size_t c = 0; c < rows[r].size(); ++c)
            t += (c >= numeric_from ? "<td class=\"num\">" : "<td>") + xml_escaped(rows[r][c]) + "</td>";
        t += "</tr>\n";
    }
    return t + "</tbody>\n</table>\n";
}

}  // namespace html

namespace {

// Print-friendly and readable without any external font; the one script plays the replays.
const char* const kStyle = R"(
body { font-family: "DejaVu Sans", Verdana, sans-serif; margin: 0 auto; max-width: 1100px; padding: 16px 20px 40px;
       color: #222; background: #fff; line-height: 1.4; }
h1 { font-size: 24px; margin: 8px 0 12px; }
h2 { font-size: 19px; margin: 32px 0 8px; padding-top: 8px; border-top: 2px solid #ddd; }
h3 { font-size: 15px; margin: 18px 0 6px; }
p.description { margin: 4px 0 8px; font-style: italic; }
.verdict { font-size: 20px; font-weight: bold; padding: 10px 14px; border-radius: 6px; margin: 8px 0; }
.verdict.pass { background: #e3f4ee; color: #00664a; border: 1px solid #009E73; }
.verdict.fail { background: #fbe9df; color: #8a3d00; border: 1px solid #D55E00; }
.verdict.none { background: #f0f0f0; color: #444; border: 1px solid #aaa; font-size: 16px; font-weight: normal; }
table { border-collapse: collapse; margin: 6px 0 12px; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: #f3f3f3; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.fail td { background: #fbe9df; }
tr.pass td:first-child { color: #00664a; font-weight: bold; }
tr.fail td:first-child { color: #8a3d00; font-weight: bold; }
tr.unpredictable td { background: #eeeeee; }
tr.unpredictable td:first-child { color: #444; font-weight: bold; }
ul.failures { margin: 4px 0 10px; font-size: 13px; color: #8a3d00; }
dl.facts { display: grid; grid-template-columns: max-content auto; gap: 2px 14px; margin: 6px 0 10px; font-size: 13px; }
dl.facts dt { font-weight: bold; }
dl.facts dd { margin: 0; }
nav ul { columns: 3; font-size: 13px; }
figure { margin: 10px 0 16px; }
figcaption { font-size: 12px; color: #555; }
svg { max-width: 100%; height: auto; display: block; }
code { font-size: 12px; background: #f3f3f3; padding: 0 3px; }
.replay-controls { display: flex; align-items: center; gap: 10px; margin: 4px 0; font-size: 13px; }
.replay-controls input { flex: 1; }
.replay-controls button { min-width: 64px; }
)";

}  // namespace

std::string render_html(const RunData& data) {
    std::string page =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n"
        "<title>trampoline-validate report</title>\n<style>" +
        std::string(kStyle) + "</style>\n</head>\n<body>\n<h1>trampoline-validate report</h1>\n";
    page += html::diagnosis_section(data);
    page += html::summary_section(data);
    page += html::contents_section(data);
    page += html::checks_section(data);
    page += html::stability_section(data);
    page += html::coverage_section(data);
    page += html::detectability_section(data);
    for (std::size_t i = 0; i < data.cases.size(); ++i) page += html::case_section(data, i);
    page += html::studies_section(data);
    // The one script, after the figures it plays, only on a page that has one.
    if (page.find("<figure class=\"replay\">") != std::string::npos) page += kReplayScript;
    return page + "</body>\n</html>\n";
}

}  // namespace tramp::reports
