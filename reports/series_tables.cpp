// The per-run files under OUT/<case>/<engine>/: the ball trajectory and the scene snapshots.
#include "core/input_error.hpp"
#include "reports/run_data.hpp"
#include "tables/table_reader.hpp"

namespace tramp::reports {

BallSeries load_ball(const std::filesystem::path& path) {
    const TableReader t(path, {"t", "x", "y", "z", "contacts"});
    const bool has_energy = t.table().column("energy") >= 0;
    BallSeries s;
    for (std::size_t i = 0; i < t.size(); ++i) {
        s.t.push_back(t.number(i, "t"));
        s.x.push_back(t.number(i, "x"));
        s.y.push_back(t.number(i, "y"));
        s.z.push_back(t.number(i, "z"));
        s.contacts.push_back(static_cast<int>(t.integer(i, "contacts")));
        if (has_energy) s.energy.push_back(t.number(i, "energy"));
    }
    return s;
}

std::vector<SceneFrame> load_snapshots(const std::filesystem::path& path) {
    const TableReader t(path, {"t", "node", "x", "y", "z", "ball_x", "ball_y", "ball_z"});
    std::vector<SceneFrame> frames;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double time = t.number(i, "t");
        // Rows of one moment are consecutive; a new time starts a new frame.
        if (frames.empty() || frames.back().time != time) {
            frames.push_back({time, {}, Vec3(t.number(i, "ball_x"), t.number(i, "ball_y"), t.number(i, "ball_z"))});
        }
        const long node = t.integer(i, "node");
        if (node < 0 || node > 100'000'000)
            throw InputError(path.string() + ": node index " + std::to_string(node) + " out of range");
        auto& nodes = frames.back().nodes;
        if (static_cast<std::size_t>(node) >= nodes.size())
            nodes.resize(static_cast<std::size_t>(node) + 1, Vec3::Zero());
        nodes[static_cast<std::size_t>(node)] = Vec3(t.number(i, "x"), t.number(i, "y"), t.number(i, "z"));
    }
    return frames;
}

}  // namespace tramp::reports
