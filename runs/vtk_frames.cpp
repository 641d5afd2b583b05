#include "runs/vtk_frames.hpp"

#include "tables/csv.hpp"
#include "tables/output_paths.hpp"

#include <cstdio>
#include <sstream>

namespace tramp {

namespace {

std::string header(const std::string& title, double time) {
    std::ostringstream s;
    s << "# vtk DataFile Version 3.0\n"
      << title << " t=" << csv::format_number(time) << " s\nASCII\nDATASET POLYDATA\n";
    return s.str();
}

}  // namespace

std::string nets_polydata(const Scene& scene, const NodeArrays& p, double time) {
    std::ostringstream s;
    s << header("trampoline nets", time);
    s << "POINTS " << p.size() << " double\n";
    for (int i = 0; i < p.size(); ++i)
        s << csv::format_number(p.x[i]) << ' ' << csv::format_number(p.y[i]) << ' ' << csv::format_number(p.z[i])
          << '\n';
    int links = 0;
    for (const auto& t : scene.trampolines) links += t.link_count();
    s << "LINES " << links << ' ' << 3 * links << '\n';
    int offset = 0;
    for (const auto& t : scene.trampolines) {
        for (int iy = 0; iy < t.n; ++iy)
            for (int ix = 0; ix < t.n; ++ix) {
                const int i = offset + ix + t.n * iy;
                if (ix < t.n - 1) s << "2 " << i << ' ' << i + 1 << '\n';
                if (iy < t.n - 1) s << "2 " << i << ' ' << i + t.n << '\n';
            }
        offset += t.node_count();
    }
    s << "POINT_DATA " << p.size() << "\nSCALARS trampoline int 1\nLOOKUP_TABLE default\n";
    for (std::size_t t = 0; t < scene.trampolines.size(); ++t)
        for (int i = 0; i < scene.trampolines[t].node_count(); ++i) s << t << '\n';
    return s.str();
}

std::string ball_polydata(const Vec3& c, double radius, double time) {
    std::ostringstream s;
    s << header("ball", time);
    s << "POINTS 1 double\n"
      << csv::format_number(c.x()) << ' ' << csv::format_number(c.y()) << ' ' << csv::format_number(c.z()) << '\n';
    s << "VERTICES 1 2\n1 0\nPOINT_DATA 1\nSCALARS radius double 1\nLOOKUP_TABLE default\n"
      << csv::format_number(radius) << '\n';
    return s.str();
}

std::string series_json(const std::vector<std::pair<std::string, double>>& files) {
    std::ostringstream s;
    s << "{\n  \"file-series-version\": \"1.0\",\n  \"files\": [\n";
    for (std::size_t i = 0; i < files.size(); ++i)
        s << "    {\"name\": \"" << files[i].first << "\", \"time\": " << csv::format_number(files[i].second) << "}"
          << (i + 1 < files.size() ? "," : "") << '\n';
    s << "  ]\n}\n";
    return s.str();
}

FrameWriter::FrameWriter(const std::filesystem::path& folder, const Scene& scene) : folder_(folder), scene_(scene) {
    std::filesystem::create_directories(folder_);
}

void FrameWriter::write(const State& state) {
    char name[32];
    std::snprintf(name, sizeof name, "nets_%06zu.vtk", nets_.size());
    csv::write_text_atomic(output_path(folder_, {name}), nets_polydata(scene_, state.position, state.time));
    nets_.push_back({name, state.time});
    if (!scene_.ball) return;
    std::snprintf(name, sizeof name, "ball_%06zu.vtk", ball_.size());
    csv::write_text_atomic(output_path(folder_, {name}),
                           ball_polydata(state.ball_position, scene_.ball->radius, state.time));
    ball_.push_back({name, state.time});
}

void FrameWriter::finish() const {
    csv::write_text_atomic(output_path(folder_, {"nets.vtk.series"}), series_json(nets_));
    if (scene_.ball) csv::write_text_atomic(output_path(folder_, {"ball.vtk.series"}), series_json(ball_));
}

}  // namespace tramp
