#include "reports/report.hpp"

#include "tables/csv.hpp"
#include "tables/output_paths.hpp"

namespace tramp::reports {

ReportFiles write_report(const std::filesystem::path& out) {
    const RunData data = load_run(out);
    // Both are rendered before either is written: an error in one leaves the old pair in place.
    const std::string html = render_html(data), markdown = render_markdown(data);
    const ReportFiles files{output_path(out, {"report.html"}), output_path(out, {"report.md"})};
    csv::write_text_atomic(files.html, html);
    csv::write_text_atomic(files.markdown, markdown);
    return files;
}

}  // namespace tramp::reports
