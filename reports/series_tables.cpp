// The per-run files under OUT/<case>/<engine>/: the ball trajectory, the scene snapshots and the replay.
#include "core/input_error.hpp"
#include "reports/run_data.hpp"
#include "tables/replay_table.hpp"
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

namespace {

// Where each moment's rows begin: rows of one moment are consecutive, a new time starts the next.
std::vector<std::size_t> moment_starts(const std::vector<ReplayRow>& rows) {
    std::vector<std::size_t> starts;
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (i == 0 || rows[i].time != rows[i - 1].time) starts.push_back(i);
    starts.push_back(rows.size());
    return starts;
}

}  // namespace

std::vector<SceneFrame> load_snapshots(const std::filesystem::path& path) {
    const std::vector<ReplayRow> rows = read_replay(path);
    const std::vector<std::size_t> starts = moment_starts(rows);
    std::vector<SceneFrame> frames;
    for (std::size_t m = 0; m + 1 < starts.size(); ++m) {
        SceneFrame f{rows[starts[m]].time, {}, rows[starts[m]].ball};
        for (std::size_t i = starts[m]; i < starts[m + 1]; ++i) {
            const auto node = static_cast<std::size_t>(rows[i].node);
            if (node >= f.nodes.size()) f.nodes.resize(node + 1, Vec3::Zero());
            f.nodes[node] = rows[i].position;
        }
        frames.push_back(std::move(f));
    }
    return frames;
}

std::vector<ReplayFrame> load_replay(const std::filesystem::path& path) {
    const std::vector<ReplayRow> rows = read_replay(path);
    const std::vector<std::size_t> starts = moment_starts(rows);
    std::vector<ReplayFrame> frames;
    for (std::size_t m = 0; m + 1 < starts.size(); ++m) {
        ReplayFrame f{rows[starts[m]].time, {}, {}, rows[starts[m]].ball};
        for (std::size_t i = starts[m]; i < starts[m + 1]; ++i) {
            f.nodes.push_back(rows[i].node);
            f.positions.push_back(rows[i].position);
        }
        frames.push_back(std::move(f));
    }
    return frames;
}

}  // namespace tramp::reports
