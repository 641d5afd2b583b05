// End to end in a real browser: a report from a real `tramp validate` rendered by headless
// Chromium must be a picture with content, and its charts alone must draw visible, coloured
// marks. No skipping: without chromium or ImageMagick's convert (.ci/packages.txt) this fails.
#include "process.hpp"
#include "xml_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#ifndef TRAMP_EXE
#error "TRAMP_EXE must name the tramp executable"
#endif

namespace tramp::test {
namespace {

bool installed(const std::string& program, const fs::path& scratch) {
    return run_command("command -v " + program, scratch).status == 0;
}

// Headless Chromium with a fresh profile (named `profile`, under scratch) and nothing that
// reaches the network, opening `html` with `what` to do (a screenshot, a DOM dump).
Outcome chromium(const fs::path& html, const std::string& what, const std::string& profile, const fs::path& scratch) {
    return run_command(
        "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic "
        "--disable-background-networking --no-first-run --disable-component-update --disable-sync "
        "--user-data-dir='" +
            (scratch / ("profile-" + profile)).string() + "' " + what + " 'file://" + html.string() + "'",
        scratch);
}

::testing::AssertionResult screenshot(const fs::path& html, const fs::path& png, const fs::path& scratch) {
    const Outcome o =
        chromium(html, "--screenshot='" + png.string() + "' --window-size=1200,2000", png.stem().string(), scratch);
    if (o.status != 0 || !fs::exists(png))
        return ::testing::AssertionFailure() << "chromium exit " << o.status << ", no " << png << ": " << o.err;
    return ::testing::AssertionSuccess();
}

struct PictureStats {
    int width = 0, height = 0;
    double deviation = 0;  // standard deviation of all samples, 0…1
    double coloured = 0;  // fraction of pixels with HSB saturation above 40 %
};

PictureStats measure(const fs::path& png, const fs::path& scratch) {
    PictureStats s;
    const Outcome a =
        run_command("convert '" + png.string() + "' -format '%w %h %[fx:standard_deviation]' info:", scratch);
    EXPECT_EQ(a.status, 0) << a.err;
    std::istringstream in(a.out);
    std::string deviation;
    in >> s.width >> s.height >> deviation;
    // ImageMagick 6 prints "-nan" for a picture of one colour: no deviation at all.
    s.deviation = std::strtod(deviation.c_str(), nullptr);
    if (!std::isfinite(s.deviation)) s.deviation = 0;
    const Outcome b =
        run_command("convert '" + png.string() +
                        "' -colorspace HSB -channel G -separate +channel -threshold 40% -format '%[fx:mean]' info:",
                    scratch);
    EXPECT_EQ(b.status, 0) << b.err;
    s.coloured = std::strtod(b.out.c_str(), nullptr);
    if (!std::isfinite(s.coloured)) s.coloured = 0;
    return s;
}

TEST(Browser, ReportRendersToAPictureWithContentAndColouredCharts) {
    TempFolder dir;
    ASSERT_TRUE(installed("chromium", dir.path()))
        << "chromium is not installed (apt-get install chromium; see .ci/packages.txt)";
    ASSERT_TRUE(installed("convert", dir.path()))
        << "ImageMagick's convert is not installed (apt-get install imagemagick)";

    Outcome r;
    ASSERT_NO_FATAL_FAILURE(validate_and_report_small_cases(dir.path(), r));
    const fs::path out = dir.path() / "out";
    // A sweep's table (written by hand: a real sweep takes minutes), so the engine comparison
    // is rendered too.
    write_text(
        out / "work_precision.csv",
        "case,engine,integrator,dt,cpu_seconds,metric,error\n"
        "bounce,model,symplectic_euler,0.002,0.01,apex_1,0.05\nbounce,model,symplectic_euler,0.001,0.02,apex_1,0.02\n"
        "bounce,bullet,deformable,0.002,0.05,apex_1,0.08\nbounce,bullet,deformable,0.001,0.1,apex_1,0.03\n"
        "bounce,mujoco,rk4,0.002,0.03,apex_1,0.01\nbounce,mujoco,rk4,0.001,0.06,apex_1,0.002\n"
        "bounce,model,symplectic_euler,0.001,0.02,contact_duration_1,0.01\n");
    const Outcome again = tramp("report --out '" + out.string() + "'", dir.path());
    ASSERT_EQ(again.status, 0) << again.err;

    // Three pages: an empty one (calibrates the measures on this machine), the report, and the
    // report's charts alone on white, so the charts are judged apart from the page's text.
    write_text(dir.path() / "blank.html", "<!DOCTYPE html><html><body></body></html>\n");
    std::string charts = "<!DOCTYPE html><html><head><meta charset=\"utf-8\"/></head><body style=\"margin:0\">\n";
    const auto svgs = svg_documents(read_text(out / "report.html"));
    ASSERT_GE(svgs.size(), 6u) << "checks chart, a height chart, scene pictures, three engine comparisons expected";
    int comparisons = 0;
    for (const auto& svg : svgs) {
        charts += svg;
        comparisons += svg.find("Engines compared — ") != std::string::npos;
    }
    EXPECT_EQ(comparisons, 3) << "apex_1, contact_duration_1 and contact_duration_2";
    write_text(dir.path() / "charts.html", charts + "</body></html>\n");

    ASSERT_TRUE(screenshot(dir.path() / "blank.html", dir.path() / "blank.png", dir.path()));
    ASSERT_TRUE(screenshot(out / "report.html", dir.path() / "report.png", dir.path()));
    ASSERT_TRUE(screenshot(dir.path() / "charts.html", dir.path() / "charts.png", dir.path()));
    const PictureStats blank = measure(dir.path() / "blank.png", dir.path());
    const PictureStats page = measure(dir.path() / "report.png", dir.path());
    const PictureStats drawn = measure(dir.path() / "charts.png", dir.path());
    std::cout << "deviation: blank " << blank.deviation << ", report " << page.deviation << ", charts "
              << drawn.deviation << "; coloured fraction: charts " << drawn.coloured << "\n";

    EXPECT_EQ(page.width, 1200);
    EXPECT_EQ(page.height, 2000);
    // A blank page is one colour: deviation 0, nothing coloured. If not, the measure is broken.
    EXPECT_LT(blank.deviation, 0.005);
    EXPECT_LT(blank.coloured, 1e-4);
    // Thresholds, from renders on Debian 12 with Chromium and DejaVu fonts: the top 2000 px of
    // a report (text, tables, the checks chart, a height chart) deviate by about 0.12, the charts
    // alone by about 0.08 with about 0.5 % strongly coloured pixels (bars, lines, the ball). The
    // limits sit at less than half of that, room for other fonts and anti-aliasing, while a page
    // that failed to render — blank, or charts drawn as nothing — measures 0.
    EXPECT_GT(page.deviation, 0.05) << "the report renders (nearly) blank";
    EXPECT_GT(drawn.deviation, 0.03) << "the charts render (nearly) blank";
    EXPECT_GT(drawn.coloured, 0.002) << "the charts show no coloured marks";
}

// What a reader of the page does: wait, press play, wait. The probe notes the drawn frame (the
// first replay's net dots and ball centre, its frame number) at each step into the body's
// data-probe attribute, which the DOM dump then shows.
const char* const kReplayProbe = R"(<script>//<![CDATA[
(function () {
  var figure = document.querySelector("figure.replay"), notes = [];
  function drawn() {
    return figure.querySelector("path.replay-net").getAttribute("d") + "|" +
      figure.querySelector("circle.replay-ball").getAttribute("cy");
  }
  var still = drawn();
  setTimeout(function () {
    notes.push(drawn() === still ? "unplayed-same" : "unplayed-changed");
    figure.querySelector("button.replay-play").click();
    setTimeout(function () {
      notes.push(drawn() === still ? "played-same" : "played-changed");
      notes.push("frame-" + figure.getAttribute("data-frame"));
      document.body.setAttribute("data-probe", notes.join(" "));
    }, 1500);
  }, 500);
})();
//]]></script>
)";

TEST(Browser, AReplayPlaysAndItsDrawnFrameChanges) {
    TempFolder dir;
    ASSERT_TRUE(installed("chromium", dir.path()))
        << "chromium is not installed (apt-get install chromium; see .ci/packages.txt)";
    Outcome r;
    ASSERT_NO_FATAL_FAILURE(validate_and_report_small_cases(dir.path(), r));
    std::string page = read_text(dir.path() / "out" / "report.html");
    ASSERT_NE(page.find("<figure class=\"replay\">"), std::string::npos) << "bounce has a ball: a replay expected";
    page.insert(page.rfind("</body>"), kReplayProbe);
    write_text(dir.path() / "probe.html", page);
    // Virtual time runs the page's timers (2 s of them) without waiting for them in real time.
    const Outcome o =
        chromium(dir.path() / "probe.html", "--virtual-time-budget=10000 --dump-dom", "replay", dir.path());
    ASSERT_EQ(o.status, 0) << o.err;
    const auto at = o.out.find("data-probe=\"");
    ASSERT_NE(at, std::string::npos) << "the probe did not finish: " << o.err;
    const std::string notes = o.out.substr(at + 12, o.out.find('"', at + 12) - at - 12);
    std::cout << "probe: " << notes << "\n";
    EXPECT_NE(notes.find("unplayed-same"), std::string::npos) << "the frame moved before play: " << notes;
    EXPECT_NE(notes.find("played-changed"), std::string::npos) << "play did not change the drawn frame: " << notes;
    EXPECT_EQ(notes.find("frame-0"), std::string::npos) << notes;
    EXPECT_EQ(notes.find("frame-null"), std::string::npos) << notes;
}

}  // namespace
}  // namespace tramp::test
