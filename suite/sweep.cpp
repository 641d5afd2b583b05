#include "suite/sweep.hpp"

#include "model/integrator.hpp"
#include "suite/convergence.hpp"
#include "suite/cpu_time.hpp"
#include "suite/csv.hpp"
#include "suite/engine_factory.hpp"
#include "suite/metrics.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <sstream>

namespace tramp {

namespace {

constexpr int kMaxRepeats = 50;   // of one sweep point (SweepOptions::repeats)

const std::vector<std::string> kMetrics = {"apex_1", "contact_duration_1"};

struct Run {
    Trajectory trajectory;
    double cpu_seconds = 0;
};

// The case at another dt and integrator, observed as the metrics need (no energy: it is not
// part of what an integrator costs).
Run simulate(const CaseSpec& c, const std::string& engine, const std::string& integrator, double dt) {
    RunSettings settings = c.run;
    settings.dt = dt;
    settings.integrator = integrator;
    auto e = make_engine(engine, c.scene, settings);
    const long steps = std::lround(c.run.duration / dt);
    Run run;
    run.trajectory.reserve(static_cast<std::size_t>(steps) + 1);
    auto observe = [&] {
        const ContactCount contacts = e->contacts();
        const State& s = e->state();
        run.trajectory.push_back({s.time, s.ball_position, s.ball_velocity, contacts.nodes, contacts.first_trampoline, 0});
    };
    observe();
    const double start = thread_cpu_seconds();
    for (long k = 0; k < steps; ++k) {
        e->step();
        observe();
    }
    run.cpu_seconds = thread_cpu_seconds() - start;
    return run;
}

// The converged reference of one engine for one case.
struct Reference {
    std::map<std::string, Extrapolation> metrics;
    double grid_dt = 0;        // trajectories are compared at multiples of this (s)
    double window_end = 0;     // up to the second touch: later paths may part chaotically (s)
    std::vector<double> z;     // ball height on the grid, from the finest run (m)
    double z_error = 0;        // RMS change of z between the two finest runs (m)
};

std::string fingerprint(const CaseSpec& c, const std::string& engine, const std::vector<double>& ladder) {
    std::ostringstream f;
    auto n = [&](double v) { f << csv::format_number(v) << ';'; };
    f << engine << ';';
    for (const auto& t : c.scene.trampolines) {
        f << t.n << ';';
        for (double v : {t.spacing, t.node_mass, t.stiffness, t.damping, t.rest_length, t.theta_x}) n(v);
        for (int i = 0; i < 3; ++i) n(t.translation[i]);
    }
    if (c.scene.ball) {
        const BallSpec& b = *c.scene.ball;
        for (double v : {b.mass, b.radius, b.release_time, b.contact_stiffness}) n(v);
        for (int i = 0; i < 3; ++i) n(b.position[i]), n(b.velocity[i]);
    }
    for (double v : {c.scene.gravity, c.run.dt, c.run.duration}) n(v);
    for (double v : ladder) n(v);
    return f.str();
}

double grid_rms(const std::vector<double>& a, const Trajectory& b, std::size_t stride, double window_end,
                double grid_dt) {
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t j = 0; j < a.size() && j * stride < b.size() && j * grid_dt <= window_end + 1e-12; ++j) {
        const double d = b[j * stride].position.z() - a[j];
        sum += d * d;
        ++count;
    }
    return count ? std::sqrt(sum / count) : 0;
}

Reference compute_reference(const CaseSpec& c, const std::string& engine, const std::string& integrator,
                            const std::vector<double>& ladder) {
    std::vector<Run> runs;
    for (double factor : ladder) runs.push_back(simulate(c, engine, integrator, c.run.dt * factor));
    Reference r;
    std::vector<Metrics> metrics;
    for (const Run& run : runs) metrics.push_back(dynamic_metrics(run.trajectory));
    for (const auto& name : kMetrics) {
        const auto coarse = find_metric(metrics[0], name), medium = find_metric(metrics[1], name),
                   fine = find_metric(metrics[2], name);
        if (coarse && medium && fine) r.metrics[name] = richardson(*coarse, *medium, *fine);
    }
    r.grid_dt = 2 * c.run.dt;
    const Trajectory& finest = runs[2].trajectory;
    const auto phases = contact_phases(finest);
    r.window_end = c.run.duration;
    int contacts_seen = 0;
    for (const Phase& p : phases)
        if (p.contact && ++contacts_seen == 2) r.window_end = finest[p.begin].time;
    const std::size_t stride = static_cast<std::size_t>(std::llround(r.grid_dt / (c.run.dt * ladder[2])));
    for (std::size_t i = 0; i < finest.size(); i += stride) r.z.push_back(finest[i].position.z());
    const std::size_t medium_stride = stride / 2;
    r.z_error = grid_rms(r.z, runs[1].trajectory, medium_stride, r.window_end, r.grid_dt);
    return r;
}

// Cache: OUT/converged/<case>/<engine>.csv (field,value) and <engine>_z.csv (z on the grid).
std::optional<Reference> read_cached(const std::filesystem::path& folder, const std::string& engine,
                                     const std::string& key) {
    const auto scalars = folder / (engine + ".csv"), heights = folder / (engine + "_z.csv");
    if (!std::filesystem::exists(scalars) || !std::filesystem::exists(heights)) return std::nullopt;
    try {
        const csv::Table table = csv::read_file(scalars);
        std::map<std::string, std::string> fields;
        for (const auto& row : table.rows) fields[row.cells.at(0).text] = row.cells.at(1).text;
        if (fields["fingerprint"] != key) return std::nullopt;
        Reference r;
        auto number = [&](const std::string& name) { return std::stod(fields.at(name)); };
        r.grid_dt = number("grid_dt");
        r.window_end = number("window_end");
        r.z_error = number("z_error");
        for (const auto& name : kMetrics) {
            if (!fields.count(name)) continue;
            Extrapolation e{number(name), number(name + "_error"), std::nullopt};
            if (!fields[name + "_order"].empty()) e.observed_order = number(name + "_order");
            r.metrics[name] = e;
        }
        for (const auto& row : csv::read_file(heights).rows) r.z.push_back(std::stod(row.cells.at(0).text));
        return r;
    } catch (const std::exception&) {
        return std::nullopt;   // a damaged cache is recomputed, never trusted
    }
}

void write_cached(const std::filesystem::path& folder, const std::string& engine, const std::string& key,
                  const Reference& r) {
    std::filesystem::create_directories(folder);
    std::vector<std::vector<std::string>> rows = {{"fingerprint", key},
                                                  {"grid_dt", csv::format_number(r.grid_dt)},
                                                  {"window_end", csv::format_number(r.window_end)},
                                                  {"z_error", csv::format_number(r.z_error)}};
    for (const auto& [name, e] : r.metrics) {
        rows.push_back({name, csv::format_number(e.value)});
        rows.push_back({name + "_error", csv::format_number(e.error_estimate)});
        rows.push_back({name + "_order", e.observed_order ? csv::format_number(*e.observed_order) : ""});
    }
    csv::write_file_atomic(folder / (engine + ".csv"), {"field", "value"}, rows);
    std::vector<std::vector<std::string>> z;
    for (double v : r.z) z.push_back({csv::format_number(v)});
    csv::write_file_atomic(folder / (engine + "_z.csv"), {"z"}, z);
}

Reference reference_for(const CaseSpec& c, const std::string& engine, const std::filesystem::path& cache_dir) {
    const std::string integrator = engine == "model" ? "rk4" : "deformable";  // Bullet has one scheme
    const std::vector<double> ladder = engine == "model" ? std::vector<double>{1.0 / 16, 1.0 / 32, 1.0 / 64}
                                                         : std::vector<double>{1.0 / 8, 1.0 / 16, 1.0 / 32};
    const std::string key = fingerprint(c, engine + "/" + integrator, ladder);
    const auto folder = cache_dir / c.name;
    if (auto cached = read_cached(folder, engine, key)) return *cached;
    Reference r = compute_reference(c, engine, integrator, ladder);
    write_cached(folder, engine, key, r);
    return r;
}

void sweep_engine(const CaseSpec& c, const std::string& engine, const std::vector<std::string>& integrators,
                  const std::vector<double>& factors, const SweepOptions& options, const Reference& ref,
                  std::vector<SweepPoint>& points) {
    double z_scale = 0;
    std::size_t in_window = 0;
    for (std::size_t j = 0; j < ref.z.size() && j * ref.grid_dt <= ref.window_end + 1e-12; ++j, ++in_window)
        z_scale += ref.z[j] * ref.z[j];
    z_scale = std::sqrt(z_scale / std::max<std::size_t>(in_window, 1));
    for (const auto& integrator : integrators) {
        for (double factor : factors) {
            const double dt = c.run.dt * factor;
            if (engine == "model" && dt > make_integrator(integrator)->dt_limit(c.scene, c.run.duration)) continue;  // refused
            Run best;
            best.cpu_seconds = INFINITY;
            // Repeats tame the shared machine's noise: at least options.repeats, and more until
            // they add up to min_repeat_seconds (a quarter second), so a run of a few milliseconds gets tens of tries
            // (min of 3 put seed_drop's contact_substep at 2.8x symplectic_euler's CPU in one
            // sweep; min of 30, 1.6x). A run of a second or more is its own average.
            double spent = 0;
            for (int r = 0; r < kMaxRepeats && (r == 0 || best.cpu_seconds < 1.0) &&
                            (r < options.repeats || spent < options.min_repeat_seconds);
                 ++r) {
                Run run = simulate(c, engine, integrator, dt);
                spent += run.cpu_seconds;
                if (run.cpu_seconds < best.cpu_seconds) best = std::move(run);
            }
            const Metrics m = dynamic_metrics(best.trajectory);
            for (const auto& [name, e] : ref.metrics) {
                const auto value = find_metric(m, name);
                if (!value) continue;
                points.push_back({c.name, engine, integrator, dt, best.cpu_seconds, name, *value,
                                  std::abs(*value - e.value) / std::abs(e.value), e.value, e.error_estimate});
            }
            const auto stride = static_cast<std::size_t>(std::llround(ref.grid_dt / dt));
            const double rms = grid_rms(ref.z, best.trajectory, stride, ref.window_end, ref.grid_dt);
            points.push_back({c.name, engine, integrator, dt, best.cpu_seconds, "trajectory_rms", rms, rms / z_scale, 0,
                              ref.z_error / z_scale});
        }
    }
}

}  // namespace

std::vector<SweepPoint> sweep_case(const CaseSpec& c, const std::filesystem::path& cache_dir, const SweepOptions& options) {
    std::vector<SweepPoint> points;
    sweep_engine(c, "model", options.integrators, options.dt_factors, options, reference_for(c, "model", cache_dir), points);
    if (options.with_bullet && bullet_available())
        sweep_engine(c, "bullet", {"deformable"}, options.bullet_dt_factors, options,
                     reference_for(c, "bullet", cache_dir), points);
    return points;
}

void write_work_precision(const std::filesystem::path& path, const std::vector<SweepPoint>& points) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& p : points)
        rows.push_back({p.case_name, p.engine, p.integrator, csv::format_number(p.dt), csv::format_number(p.cpu_seconds),
                        p.metric, csv::format_number(p.error), csv::format_number(p.value), csv::format_number(p.reference),
                        csv::format_number(p.reference_error)});
    csv::write_file_atomic(path, {"case", "engine", "integrator", "dt", "cpu_seconds", "metric", "error", "value",
                                  "reference", "reference_error"}, rows);
}

}  // namespace tramp
