// ParaView export (legacy VTK POLYDATA): the nets as points joined by their links, the ball as
// one point carrying its radius (draw it with a sphere glyph), and `.series` JSON files that give
// every frame its physical time.
#pragma once

#include "core/scene.hpp"
#include "core/state.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace tramp {

std::string nets_polydata(const Scene& scene, const NodeArrays& positions, double time);
std::string ball_polydata(const Vec3& centre, double radius, double time);
// {"file-series-version": "1.0", "files": [{"name": ..., "time": ...}, ...]}
std::string series_json(const std::vector<std::pair<std::string, double>>& files);

// Writes frames into one folder as they come, and the series files at the end. `folder` is
// output_path(OUT, {case, engine, "frames"}); the files in it are joined by output_path too.
class FrameWriter {
public:
    FrameWriter(const std::filesystem::path& folder, const Scene& scene);
    void write(const State& state);
    void finish() const;

private:
    std::filesystem::path folder_;
    const Scene& scene_;
    std::vector<std::pair<std::string, double>> nets_, ball_;
};

}  // namespace tramp
