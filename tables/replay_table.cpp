#include "tables/replay_table.hpp"

#include "tables/csv.hpp"
#include "tables/table_reader.hpp"

#include <optional>
#include <string_view>

namespace tramp {

namespace {

const std::vector<std::string> kColumns = {"t", "node", "x", "y", "z", "ball_x", "ball_y", "ball_z"};

// Eight digits at most: 10^8 nodes is past any net a run can hold (a 10 000 × 10 000 net), and
// a reader that sizes a frame by its largest index must not be made to allocate more.
std::optional<int> node_index(std::string_view text) {
    if (text.empty() || text.size() > 8 || text.find_first_not_of("0123456789") != std::string_view::npos)
        return std::nullopt;
    int index = 0;
    for (const char c : text) index = index * 10 + (c - '0');
    return index;
}

}  // namespace

void write_replay(const std::filesystem::path& path, const std::vector<ReplayRow>& rows) {
    std::vector<std::vector<std::string>> out;
    out.reserve(rows.size());
    for (const ReplayRow& r : rows)
        out.push_back({csv::format_number(r.time), std::to_string(r.node), csv::format_number(r.position.x()),
                       csv::format_number(r.position.y()), csv::format_number(r.position.z()),
                       csv::format_number(r.ball.x()), csv::format_number(r.ball.y()), csv::format_number(r.ball.z())});
    csv::write_file_atomic(path, kColumns, out);
}

std::vector<ReplayRow> read_replay(const std::filesystem::path& path) {
    const TableReader t(path, kColumns);
    std::vector<ReplayRow> rows;
    rows.reserve(t.size());
    for (std::size_t i = 0; i < t.size(); ++i)
        rows.push_back({t.number(i, "t"), t.word(i, "node", node_index, "node index"),
                        Vec3(t.number(i, "x"), t.number(i, "y"), t.number(i, "z")),
                        Vec3(t.number(i, "ball_x"), t.number(i, "ball_y"), t.number(i, "ball_z"))});
    return rows;
}

}  // namespace tramp
