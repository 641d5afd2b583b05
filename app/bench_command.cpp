// tramp bench: node-steps per second of the model and both Bullet engines, printed and written to
// bench.csv.
#include "app/commands.hpp"
#include "app/progress.hpp"
#include "studies/bench.hpp"
#include "tables/output_paths.hpp"
#include "runs/runner.hpp"

#include <cstdio>
#include <memory>
#include <vector>

namespace tramp::app {

Command add_bench_command(CLI::App& app) {
    auto out = std::make_shared<std::string>("out");
    CLI::App* command = app.add_subcommand(
        "bench", "node-steps per second of the model and both Bullet engines, n = 7 … 301 (the model to 1001)");
    command->add_option("--out", *out, "output folder")->capture_default_str();
    auto sizes = std::make_shared<std::vector<int>>(BenchOptions{}.sizes);
    // One size alone, measured again on a quiet spell of a shared machine, without the minutes
    // the reference engines take.
    command->add_option("--size", *sizes, "only these n (repeatable)")->check(CLI::Range(2, 3001));
    return {command, [out, sizes] {
                prepare_output_folder(*out);
                std::printf(
                    "cost: wall time of the engine's steps alone (integration; nothing is observed), best of 5; the "
                    "model's through SymplecticEuler::advance, two steps per pass over the net\n");
                std::printf("%-13s %-17s %4s %7s %7s %8s %10s %16s\n", "engine", "integrator", "n", "threads",
                            "contact", "steps", "seconds", "node-steps/s");
                ProgressLine progress;
                BenchOptions options;
                options.sizes = *sizes;
                options.progress = &progress;
                const auto rows = run_bench(options, [&progress](const BenchRow& r) {
                    progress.above([&r] {
                        std::printf("%-13s %-17s %4d %7d %7d %8ld %10.4f %16.4g\n", r.engine.c_str(),
                                    r.integrator.c_str(), r.n, r.threads, r.contact, r.steps, r.seconds,
                                    r.node_steps_per_second());
                    });
                });
                progress.finish();
                write_bench(output_path(*out, {"bench.csv"}), rows);
                std::printf("\n");
                for (const auto& summary : bench_summary(rows)) std::printf("%s\n", summary.c_str());
                return 0;
            }};
}

}  // namespace tramp::app
