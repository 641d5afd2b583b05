// tramp bench: node-steps per second of the model and both Bullet engines, printed and written to
// bench.csv; with --against, the model against another tramp (app/bench_against_command.cpp).
#include "app/bench_modes.hpp"
#include "app/commands.hpp"
#include "app/numeric_flag.hpp"
#include "app/progress.hpp"
#include "core/input_error.hpp"
#include "runs/runner.hpp"
#include "studies/bench.hpp"
#include "tables/case_table.hpp"
#include "tables/output_paths.hpp"

#include <cstdio>
#include <memory>
#include <vector>

namespace tramp::app {

namespace {

// `tramp bench`'s own mode: every engine at every size, a row printed as it is measured.
int run_bench_table(const std::string& out, const std::vector<int>& sizes) {
    prepare_output_folder(out);
    std::printf(
        "cost: wall time of the engine's steps alone (integration; nothing is observed), best of 5; the "
        "model's through SymplecticEuler::advance, two steps per pass over the net\n");
    std::printf("%-13s %-17s %4s %7s %7s %8s %10s %16s\n", "engine", "integrator", "n", "threads", "contact", "steps",
                "seconds", "node-steps/s");
    ProgressLine progress;
    BenchOptions options;
    options.sizes = sizes;
    options.progress = &progress;
    const auto rows = run_bench(options, [&progress](const BenchRow& r) {
        progress.above([&r] {
            std::printf("%-13s %-17s %4d %7d %7d %8ld %10.4f %16.4g\n", r.engine.c_str(), r.integrator.c_str(), r.n,
                        r.threads, r.contact, r.steps, r.seconds, r.node_steps_per_second());
        });
    });
    progress.finish();
    write_bench(output_path(out, {"bench.csv"}), rows);
    std::printf("\n");
    for (const auto& summary : bench_summary(rows)) std::printf("%s\n", summary.c_str());
    return 0;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
    auto out = std::make_shared<std::string>("out");
    CLI::App* command = app.add_subcommand(
        "bench", "node-steps per second of the model and both Bullet engines, n = 7 … 301 (the model to 1001)");
    command->add_option("--out", *out, "output folder")->capture_default_str();
    auto sizes = std::make_shared<std::vector<int>>(BenchOptions{}.sizes);
    // One size alone, measured again on a quiet spell of a shared machine, without the minutes
    // the reference engines take.
    command->add_option("--size", *sizes, "only these n (repeatable)")->check(CLI::Range(2, 3001));
    auto against = std::make_shared<CompareOptions>();
    auto against_path = std::make_shared<std::string>();
    command->add_option("--against", *against_path,
                        "another tramp: the model's speed against it, on the same scenes, in one interleaved run");
    command->add_option("--rounds", against->rounds, "--against: timed pairs per scene")
        ->capture_default_str()
        ->check(whole_number(kFewestPairs, 10000));
    // The mode each timed child runs: one scene, one figure.
    auto one = std::make_shared<BenchScene>();
    auto one_repeat = std::make_shared<bool>(false);
    CLI::Option* one_repeat_flag =
        command->add_flag("--one-repeat", *one_repeat, "print one timed figure of one scene of the model");
    command->add_option("--contact", one->contact, "--one-repeat: 1 ball pressed in, 0 held above")
        ->check(whole_number(0, 1))
        ->needs(one_repeat_flag);
    command->add_option("--threads", one->threads, "--one-repeat: threads")
        ->check(whole_number(1, 2))
        ->needs(one_repeat_flag);
    command->add_option("--node-steps", against->node_steps, "node-steps per timed child (--against, --one-repeat)")
        ->capture_default_str()
        ->check(whole_number(1000, 100'000'000'000LL));
    one_repeat_flag->excludes(command->get_option("--against"));
    return {command, [out, sizes, against, against_path, one, one_repeat] {
                if (*one_repeat) {
                    if (sizes->size() != 1) throw InputError("--one-repeat: needs exactly one --size");
                    one->n = sizes->front();
                    return run_bench_one_repeat(*one, against->node_steps);
                }
                if (!against_path->empty()) {
                    against->other = *against_path;
                    against->sizes = *sizes;
                    return run_bench_against(*out, *against);
                }
                return run_bench_table(*out, *sizes);
            }};
}

}  // namespace tramp::app
