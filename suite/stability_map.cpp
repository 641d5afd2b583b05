#include "suite/stability_map.hpp"

#include "model/integrator.hpp"
#include "model/model_engine.hpp"
#include "core/observables.hpp"
#include "suite/csv.hpp"

#include <cmath>

namespace tramp {

bool runs_stably(const CaseSpec& c, double dt) {
    RunSettings run = c.run;
    run.dt = dt;
    run.enforce_stability_estimate = false;   // the point is to look past the estimate
    try {
        ModelEngine engine(c.scene, run);
        const double e0 = energy(c.scene, engine.state()).total();
        const long steps = std::lround(c.run.duration / dt);
        for (long k = 1; k <= steps; ++k) {
            engine.step();
            if (k % 16 != 0 && k != steps) continue;   // a blow-up grows by orders within 16 steps
            const double e = energy(c.scene, engine.state()).total();
            if (!std::isfinite(e) || e > e0 + 0.1 * std::abs(e0)) return false;
        }
        return true;
    } catch (const SimulationError&) {
        return false;
    }
}

std::vector<StabilityPoint> stability_map(const CaseSpec& family, const std::vector<std::string>& integrators,
                                          const std::vector<double>& contact_stiffnesses) {
    std::vector<StabilityPoint> points;
    for (double stiffness : contact_stiffnesses) {
        CaseSpec c = family;
        c.scene.ball->contact_stiffness = stiffness;
        for (const auto& name : integrators) {
            const double estimate = make_integrator(name)->dt_limit(c.scene, c.run.duration);
            c.run.integrator = name;
            // Bracket from the estimate (capped at 10 ms, beyond which the flight itself is coarse),
            // then bisect in log dt to 1%.
            double stable = std::min(estimate, 1e-2), unstable = 0;
            while (!runs_stably(c, stable) && stable > 1e-7) {
                unstable = stable;
                stable /= 2;
            }
            if (unstable == 0) {
                unstable = 2 * stable;
                while (runs_stably(c, unstable) && unstable < 1e-2) stable = unstable, unstable *= 2;
            }
            while (unstable / stable > 1.01) {
                const double middle = std::sqrt(stable * unstable);
                (runs_stably(c, middle) ? stable : unstable) = middle;
            }
            points.push_back({family.name, name, stiffness, estimate, stable});
        }
    }
    return points;
}

void write_stability_map(const std::filesystem::path& path, const std::vector<StabilityPoint>& points) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& p : points)
        rows.push_back({p.case_name, p.integrator, csv::format_number(p.contact_stiffness), csv::format_number(p.dt_estimate),
                        csv::format_number(p.dt_largest_stable)});
    csv::write_file_atomic(path, {"case", "integrator", "contact_stiffness", "dt_estimate", "dt_largest_stable"}, rows);
}

}  // namespace tramp
