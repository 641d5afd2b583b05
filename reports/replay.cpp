// The replay figure: frames of replay.csv projected onto the y–z plane at one scale, encoded
// compactly (two characters per pixel coordinate) for the inline script that plays them.
#include "reports/replay.hpp"

#include "reports/number_format.hpp"
#include "reports/palette.hpp"
#include "reports/svg.hpp"
#include "tables/drawn_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

namespace tramp::reports {

namespace {

constexpr double kWidth = 1000, kMaxPlotHeight = 360, kMargin = 12;  // px
// Two characters of 64 per coordinate: 0 … 4095 px, past any replay's size.
constexpr const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int pixel(double px) { return std::isfinite(px) ? std::clamp(static_cast<int>(std::lround(px)), 0, 4095) : 0; }

std::string encoded(const std::vector<int>& pixels) {
    std::string out;
    for (const int v : pixels) {
        out += kDigits[v / 64];
        out += kDigits[v % 64];
    }
    return out;
}

// World (y, z) → page pixels, y to the right and z up, one scale for every frame.
struct YzView {
    double y_lo = std::numeric_limits<double>::infinity(), y_hi = -y_lo, z_lo = y_lo, z_hi = -y_lo;
    double scale = 1, height = 0, left = kMargin;  // px per m, px, px of y_lo (the picture centred)
    void add(double y, double z, double r = 0) {
        if (!std::isfinite(y) || !std::isfinite(z)) return;
        y_lo = std::min(y_lo, y - r), y_hi = std::max(y_hi, y + r), z_lo = std::min(z_lo, z - r),
        z_hi = std::max(z_hi, z + r);
    }
    double px(double y) const { return left + (y - y_lo) * scale; }
    double py(double z) const { return kMargin + (z_hi - z) * scale; }
};

// Every frame's nodes and whole ball in view, with a little room around them.
YzView fit_view(const std::vector<ReplayFrame>& frames, double radius) {
    YzView v;
    for (const ReplayFrame& f : frames) {
        for (const Vec3& p : f.positions) v.add(p.y(), p.z());
        v.add(f.ball.y(), f.ball.z(), radius);
    }
    if (!(v.y_hi >= v.y_lo)) v = YzView{-1, 1, -1, 1};
    const double pad = 0.03 * std::max({v.y_hi - v.y_lo, v.z_hi - v.z_lo, 1e-6});
    v.y_lo -= pad, v.y_hi += pad, v.z_lo -= pad, v.z_hi += pad;
    v.scale = std::min((kWidth - 2 * kMargin) / (v.y_hi - v.y_lo), kMaxPlotHeight / (v.z_hi - v.z_lo));
    v.height = (v.z_hi - v.z_lo) * v.scale + 2 * kMargin;
    v.left = (kWidth - (v.y_hi - v.y_lo) * v.scale) / 2;
    return v;
}

// One frame in page pixels: the ball's centre and each net's nodes, x then y of each.
struct PixelFrame {
    double time = 0;  // s
    std::vector<int> ball;
    std::vector<std::vector<int>> nets;
};

// One frame's nodes, per net, with nodes that fall on one pixel drawn once.
PixelFrame pixel_frame(const Scene& scene, const ReplayFrame& f, const YzView& v) {
    const std::size_t nets = std::max<std::size_t>(1, scene.trampolines.size());
    PixelFrame out{f.time, {pixel(v.px(f.ball.y())), pixel(v.py(f.ball.z()))}, std::vector<std::vector<int>>(nets)};
    std::vector<std::set<std::pair<int, int>>> seen(nets);
    for (std::size_t k = 0; k < f.nodes.size(); ++k) {
        std::size_t t = 0;
        while (t + 1 < nets && f.nodes[k] >= scene.node_offset(static_cast<int>(t + 1))) ++t;
        const double x = v.px(f.positions[k].y()), y = v.py(f.positions[k].z());
        if (!std::isfinite(x) || !std::isfinite(y) || !seen[t].insert({pixel(x), pixel(y)}).second) continue;
        out.nets[t].push_back(pixel(x));
        out.nets[t].push_back(pixel(y));
    }
    return out;
}

// The page's frames: spread evenly over the run, at most kReplayPageFrames and kReplayPageBytes.
std::vector<PixelFrame> page_frames(const Scene& scene, const std::vector<ReplayFrame>& frames, const YzView& v) {
    std::vector<PixelFrame> all;
    std::size_t bytes = 0;  // two characters a coordinate, quotes and commas
    for (const ReplayFrame& f : frames) {
        all.push_back(pixel_frame(scene, f, v));
        for (const auto& n : all.back().nets) bytes += 2 * n.size() + 3;
    }
    const std::size_t per_frame = std::max<std::size_t>(1, bytes / std::max<std::size_t>(1, all.size()));
    const int count = static_cast<int>(std::clamp<std::size_t>(kReplayPageBytes / per_frame, 2, kReplayPageFrames));
    std::vector<PixelFrame> kept;
    for (const int i : spread_evenly(static_cast<int>(all.size()), count))
        kept.push_back(all[static_cast<std::size_t>(i)]);
    return kept;
}

// The frames as JSON: the interval between frames played (ms), times (s), the ball's pixel pair
// per frame, each frame's nets.
std::string frames_json(const std::vector<PixelFrame>& frames, int interval_ms) {
    std::string t, b, n;
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "," + std::string.
    for (const PixelFrame& f : frames) {
        if (!t.empty()) t += ',', n += ',';
        t += display_number(f.time, 4);
        b += encoded(f.ball);
        n += '[';
        for (std::size_t i = 0; i < f.nets.size(); ++i) {
            if (i > 0) n += ',';
            n += '"';
            n += encoded(f.nets[i]);
            n += '"';
        }
        n += ']';
    }
    return "{\"ms\":" + std::to_string(interval_ms) + ",\"t\":[" + t + "],\"b\":\"" + b + "\",\"n\":[" + n + "]}";
}

// Pixel pairs as dots: a zero-length line with round caps each, as the script draws them.
std::string dots_path(const std::vector<int>& pixels) {
    std::string d;
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "M" + std::string.
    for (std::size_t i = 0; i + 1 < pixels.size(); i += 2) {
        d += 'M';
        d += std::to_string(pixels[i]);
        d += ' ';
        d += std::to_string(pixels[i + 1]);
        d += "h0";
    }
    return d;
}

// The picture of frame 0, drawn as the script draws every frame, so the page shows it unplayed.
std::string first_frame_svg(const CaseData& c, const std::string& engine, const YzView& v, const PixelFrame& first,
                            double radius_px) {
    Svg svg(kWidth, v.height, "replay of " + c.name + " (" + engine + ")");
    svg.rect(0, 0, kWidth, v.height, {"#cccccc", 1, "", 1}, {"#fbfbfb", 1});
    std::string body = svg.str();
    std::string drawn;
    for (std::size_t t = 0; t < first.nets.size(); ++t) {
        drawn += "<path class=\"replay-net\" d=\"" + dots_path(first.nets[t]) + "\" fill=\"none\" stroke=\"" +
            std::string(t == 0 ? "#444444" : palette::series(static_cast<int>(t) + 2)) +
            "\" stroke-width=\"3\" stroke-linecap=\"round\"/>\n";
    }
    const std::string colour = palette::engine(engine);
    drawn += "<circle class=\"replay-ball\" cx=\"" + std::to_string(first.ball[0]) + "\" cy=\"" +
        std::to_string(first.ball[1]) + "\" r=\"" + svg_number(radius_px) + "\" fill=\"" + colour +
        "\" fill-opacity=\"0.3\" stroke=\"" + colour + "\" stroke-width=\"1.5\"/>\n";
    // Into the document, before its closing tag.
    return body.insert(body.rfind("</svg>"), drawn);
}

}  // namespace

std::string replay_figure(const CaseData& c) {
    if (!c.spec || !c.spec->scene.ball) return "";
    const Scene& scene = c.spec->scene;
    const auto run = std::find_if(c.runs.begin(), c.runs.end(), [](const EngineRun& r) { return !r.replay.empty(); });
    if (run == c.runs.end()) return "";
    const double radius = scene.ball->radius;
    const YzView view = fit_view(run->replay, radius);
    const std::vector<PixelFrame> frames = page_frames(scene, run->replay, view);
    // Real time, but no faster than 25 frames a second and no slower than 5.
    const double step = frames.size() > 1 ? (frames.back().time - frames.front().time) / (frames.size() - 1) : 0;
    const int interval_ms = static_cast<int>(std::clamp(1000 * step, 40.0, 200.0));
    const double radius_px = radius * view.scale;
    const std::string last = std::to_string(frames.size() - 1);
    return "<figure class=\"replay\">\n" + first_frame_svg(c, run->engine, view, frames.front(), radius_px) +
        "<div class=\"replay-controls\"><button type=\"button\" class=\"replay-play\">play</button> "
        "<input type=\"range\" class=\"replay-slider\" min=\"0\" max=\"" +
        last + "\" step=\"1\" value=\"0\" aria-label=\"time\"/> <span class=\"replay-time\">t = " +
        display_number(frames.front().time, 4) +
        " s</span></div>\n<script type=\"application/json\" class=\"replay-data\">" + frames_json(frames, interval_ms) +
        "</script>\n<figcaption>Replay of " + xml_escaped(run->engine) +
        " (replay.csv): the ball and the nets' nodes, " + "seen along x (y to the right, z up, to scale), " +
        std::to_string(frames.size()) + " frames spread over the run; each net keeps at most " +
        std::to_string(kDrawnLinesPerAxis) +
        " grid lines per axis and the nodes near the ball (docs/cli.md), each net in its "
        "colour.</figcaption>\n</figure>\n";
}

// Plain ES5, no library: decodes a frame's two-character coordinates and redraws the nets' dots
// and the ball; the button plays from the slider's frame, the slider shows any frame.
// Written without '<' and '&', so the page stays well-formed XML with the script in it.
const char* const kReplayScript = R"(<script>
(function () {
  var D = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  function value(s, i) { return D.indexOf(s.charAt(i)) * 64 + D.indexOf(s.charAt(i + 1)); }
  function dots(s) {
    var d = "";
    for (var i = 0; s.length > i + 3; i += 4) d += "M" + value(s, i) + " " + value(s, i + 2) + "h0";
    return d;
  }
  var figures = document.querySelectorAll("figure.replay");
  for (var f = 0; figures.length > f; ++f) (function (figure) {
    var data = JSON.parse(figure.querySelector("script.replay-data").textContent);
    var nets = figure.querySelectorAll("path.replay-net"), ball = figure.querySelector("circle.replay-ball");
    var slider = figure.querySelector("input.replay-slider"), button = figure.querySelector("button.replay-play");
    var label = figure.querySelector(".replay-time"), timer = null, last = data.t.length - 1;
    function show(k) {
      ball.setAttribute("cx", value(data.b, 4 * k));
      ball.setAttribute("cy", value(data.b, 4 * k + 2));
      for (var i = 0; nets.length > i; ++i) nets[i].setAttribute("d", dots(data.n[k][i] || ""));
      slider.value = k;
      label.textContent = "t = " + data.t[k] + " s";
      figure.setAttribute("data-frame", k);
    }
    function stop() { clearInterval(timer); timer = null; button.textContent = "play"; }
    button.addEventListener("click", function () {
      if (timer) { stop(); return; }
      if (+slider.value >= last) show(0);
      button.textContent = "pause";
      timer = setInterval(function () {
        if (+slider.value >= last) { stop(); return; }
        show(+slider.value + 1);
      }, data.ms);
    });
    slider.addEventListener("input", function () { stop(); show(+slider.value); });
  })(figures[f]);
})();
</script>
)";

}  // namespace tramp::reports
