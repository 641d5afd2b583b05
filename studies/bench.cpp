#include "studies/bench.hpp"

#include "runs/cpu_time.hpp"
#include "runs/engine_factory.hpp"
#include "tables/csv.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tramp {

Scene bench_scene(int n, BenchBall ball) {
    TrampolineSpec t;
    t.n = n;
    t.spacing = 6.0 / (n - 1);
    Scene s;
    s.trampolines = {t};
    if (ball != BenchBall::none) {
        BallSpec b;
        b.release_time = 1e9;
        b.position = ball == BenchBall::in_contact ? Vec3(0.013, 0.007, b.radius - 0.05) : Vec3(0, 0, b.radius + 5);
        s.ball = b;
    }
    return s;
}

// The steps through Engine::advance: nothing is observed between them, so an engine may fuse
// them (the model's row sweep runs two steps per pass over the net; observed after every step, it
// cannot). The ball is held, so every step sees the same situation.
void measure_once(BenchRow& row, const BenchOptions& o) {
    RunSettings run;
    run.dt = o.dt;
    run.integrator = row.integrator;
    run.threads = row.threads;
    const auto engine =
        make_engine(row.engine, bench_scene(row.n, row.contact != 0 ? BenchBall::in_contact : BenchBall::above), run);
    engine->advance(6);  // warm caches and Bullet's lazy set-up
    const double cpu_start = process_cpu_seconds();
    const auto start = std::chrono::steady_clock::now();
    engine->advance(row.steps);
    const double seconds = o.process_cpu_time
        ? process_cpu_seconds() - cpu_start
        : std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    row.seconds = std::min(row.seconds, seconds);
}

std::vector<int> model_bench_threads(int n) { return n >= 301 ? std::vector<int>{1, 2} : std::vector<int>{1}; }

long bench_steps(double node_steps, int n) { return std::max(10L, std::lround(node_steps / (double(n) * n))); }

namespace {

// Whether the options keep engine `id` among the bench's engines (every dynamic engine of the
// table by default; --without Bullet or MuJoCo drops their rows).
bool benches(const BenchOptions& o, EngineId id) {
    if (id == EngineId::bullet || id == EngineId::bullet_native) return o.with_bullet;
    if (id == EngineId::mujoco) return o.with_mujoco;
    return true;
}

}  // namespace

std::vector<BenchRow> run_bench(const BenchOptions& o, const std::function<void(const BenchRow&)>& on_row) {
    std::vector<BenchRow> rows;
    for (int n : o.sizes) {
        std::vector<BenchRow> size_rows;
        auto add = [&](const std::string& engine, const std::string& integrator, int threads, int contact) {
            const double work = engine_id(engine) == EngineId::model ? o.model_node_steps : o.reference_node_steps;
            size_rows.push_back({engine, integrator, n, threads, contact, bench_steps(work, n), INFINITY});
        };
        for (int contact : {0, 1})
            for (const EngineTraits& e : kEngines) {
                if (!e.dynamic || !registration_of(e.id)) continue;
                if (e.id == EngineId::model) {
                    for (int threads : model_bench_threads(n)) add("model", "symplectic_euler", threads, contact);
                    continue;
                }
                // The other engines would take minutes per row on a million nodes; a scene an
                // engine refuses (MuJoCo 2.2.2 cannot hold n ≥ 75, nor the 71-node net under a ball
                // that touches ~1850 nodes: its contact buffers pass the 2 GB cap) is left out.
                const Scene scene = bench_scene(n, contact ? BenchBall::in_contact : BenchBall::above);
                if (n > kLargestReferenceNet || !benches(o, e.id) ||
                    !engine_refusal(std::string(e.name), scene).empty())
                    continue;
                add(std::string(e.name), e.schemes().front(), 1, contact);  // its first scheme, else its own step
            }
        // Repeats go round every configuration of this size in turn, so that a slow spell of the
        // shared machine falls on all of them and the ratios between them hold.
        expect_jobs(o.progress, o.repeats * static_cast<int>(size_rows.size()));
        for (int r = 0; r < o.repeats; ++r)
            for (auto& row : size_rows) {
                const ProgressJob shown(o.progress,
                                        "n = " + std::to_string(n) + " " + row.engine +
                                            (row.threads > 1 ? " 2 threads" : "") + (row.contact ? " contact" : "") +
                                            " repeat " + std::to_string(r + 1));
                measure_once(row, o);
            }
        for (auto& row : size_rows) {
            if (on_row) on_row(row);
            rows.push_back(std::move(row));
        }
    }
    return rows;
}

namespace {

const BenchRow* find_row(const std::vector<BenchRow>& rows, EngineId engine, int n, int threads, int contact) {
    for (const auto& r : rows)
        if (engine_id(r.engine) == engine && r.n == n && r.threads == threads && r.contact == contact) return &r;
    return nullptr;
}

std::string line(const char* format, auto... values) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, format, values...);
    return buffer;
}

}  // namespace

std::vector<std::string> bench_summary(const std::vector<BenchRow>& rows) {
    std::vector<std::string> lines;
    if (const BenchRow* r = find_row(rows, EngineId::model, 101, 1, 0))
        lines.push_back(
            line("model at n = 101 without contact: %.3g node-steps/s (target >= 2.5e8)", r->node_steps_per_second()));
    std::vector<int> sizes;
    for (const auto& r : rows)
        if (std::find(sizes.begin(), sizes.end(), r.n) == sizes.end()) sizes.push_back(r.n);
    for (int n : sizes) {
        const BenchRow* model = find_row(rows, EngineId::model, n, 1, 0);
        const BenchRow* bullet = find_row(rows, EngineId::bullet, n, 1, 0);
        const BenchRow* model_contact = find_row(rows, EngineId::model, n, 1, 1);
        const BenchRow* bullet_contact = find_row(rows, EngineId::bullet, n, 1, 1);
        if (model && bullet)
            lines.push_back(line("n = %d: model/Bullet per node-step %.0fx without contact (target >= 100x)%s", n,
                                 model->node_steps_per_second() / bullet->node_steps_per_second(),
                                 model_contact && bullet_contact ? line(", %.0fx in contact",
                                                                        model_contact->node_steps_per_second() /
                                                                            bullet_contact->node_steps_per_second())
                                                                       .c_str()
                                                                 : ""));
        if (model && model_contact)
            lines.push_back(line("n = %d: a model step in contact costs %.3fx one without (target <= 1.1x at n = 301)",
                                 n, model_contact->seconds / model->seconds));
        for (const EngineId engine : {EngineId::bullet, EngineId::bullet_native, EngineId::mujoco})
            if (const BenchRow* alone = find_row(rows, engine, n, 1, 0)) {
                const BenchRow* contact = find_row(rows, engine, n, 1, 1);
                lines.push_back(
                    line("n = %d: %s %.3g node-steps/s without contact%s", n, alone->engine.c_str(),
                         alone->node_steps_per_second(),
                         contact ? line(", %.3g in contact", contact->node_steps_per_second()).c_str() : ""));
            }
        for (int contact : {0, 1})
            if (const BenchRow* two = find_row(rows, EngineId::model, n, 2, contact))
                if (const BenchRow* one = find_row(rows, EngineId::model, n, 1, contact))
                    lines.push_back(line("n = %d, contact %d: 2 threads run %.2fx as fast as 1 (target >= 1.6x)", n,
                                         contact, one->seconds / two->seconds));
    }
    return lines;
}

}  // namespace tramp
