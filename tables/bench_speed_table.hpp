// OUT/bench.csv (docs/cli.md): node-steps per second of one engine on one benchmark scene.
// Written by `tramp bench` and read by `tramp report`, here alone (bench_tables.hpp holds the
// tables of `bench --against`).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

struct BenchRow {
    std::string engine, integrator;
    int n = 0;  // nodes per side of the net
    int threads = 1, contact = 0;  // contact 1: the ball pressed into the net, 0: held above it
    long steps = 0;
    double seconds = 0;  // wall time of the steps, best of repeats (CPU time with --against)
    bool operator==(const BenchRow&) const = default;
    double node_steps_per_second() const { return seconds > 0 ? double(n) * n * steps / seconds : 0; }
};

// Columns engine,integrator,n,threads,contact,steps,seconds,node_steps_per_second; written atomically.
void write_bench(const std::filesystem::path& path, const std::vector<BenchRow>& rows);
// Throws InputError naming file, line and column for a missing column or a bad cell.
// node_steps_per_second is required but not read: the row computes it from the exact seconds.
std::vector<BenchRow> read_bench(const std::filesystem::path& path);

}  // namespace tramp
