// OUT/<case>/<engine>/ball.csv written as the run goes (docs/cli.md), so a run of any duration
// holds one row in memory, not its trajectory: a temporary file in the same folder, renamed over
// ball.csv by commit() (an interrupted run leaves the old file or none, never half a file).
#pragma once

#include "runs/trajectory.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>

namespace tramp {

class BallCsvWriter {
public:
    // Every `stride`-th sample (0, stride, 2·stride, …) and the last one get a row.
    BallCsvWriter(const std::filesystem::path& path, long stride);
    ~BallCsvWriter();  // removes the temporary file unless committed
    BallCsvWriter(const BallCsvWriter&) = delete;
    BallCsvWriter& operator=(const BallCsvWriter&) = delete;

    // The next sample; a sample that is not finite (a blow-up) ends the rows: the file holds the
    // run up to its last finite sample.
    void add(const Sample& s);
    // Writes the last sample's row if the stride skipped it, then renames the file into place.
    void commit();

    static constexpr const char* kHeader[] = {"t", "x", "y", "z", "vx", "vy", "vz", "contacts", "energy"};

private:
    void write_row(const Sample& s);

    std::filesystem::path path_, temp_;
    std::FILE* file_ = nullptr;
    long stride_ = 1, index_ = 0;
    bool ended_ = false, last_written_ = false;
    std::optional<Sample> last_;
};

// The stride of ball.csv: at most one row per millisecond of simulated time.
long ball_csv_stride(double dt);

}  // namespace tramp
