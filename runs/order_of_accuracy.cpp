#include "runs/order_of_accuracy.hpp"

#include "runs/engine_factory.hpp"
#include "runs/metrics.hpp"
#include "runs/runner.hpp"
#include "runs/step_loop.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tramp {

namespace {

// The probe at every metric instant and at the end, in that order, of `engine` run at `dt`.
std::vector<double> probe_series(const CaseSpec& c, const std::string& engine, double dt) {
    RunSettings run = c.run;
    run.dt = dt;
    const auto stepped = make_engine(engine, c.scene, run);
    MetricsAccumulator metrics(kMinFlight, run.duration);
    step_and_observe(*stepped, std::lround(run.duration / dt), [&](long) {
        metrics.add(sample_of(*stepped));
        return true;
    });
    const Metrics m = metrics.finish();
    std::vector<double> series;
    for (int k = 1; k < kNetInstants; ++k)
        series.push_back(find_metric(m, metric_name(MetricFamilyId::probe_w, k)).value_or(NAN));
    series.push_back(find_metric(m, metric_name(MetricFamilyId::probe_w_end)).value_or(NAN));
    return series;
}

double largest_gap(const std::vector<double>& a, const std::vector<double>& b) {
    double gap = 0;
    for (std::size_t i = 0; i < a.size(); ++i) gap = std::max(gap, std::abs(a[i] - b[i]));  // a NaN stays out
    return gap;
}

// Least-squares slope of log(error) over log(dt) on the levels that count.
double slope(const std::vector<OrderLevel>& levels) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const OrderLevel& l : levels) {
        if (!l.counts) continue;
        const double x = std::log(l.dt), y = std::log(l.error);
        n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

ObservedOrder observed_order(const CaseSpec& c, const std::string& engine) {
    const std::vector<double> exact = probe_series(c, "modal_exact", c.run.dt);
    for (double w : exact)
        if (std::isnan(w)) throw std::invalid_argument("no probe at every instant k*duration/8 on the grid of dt");
    ObservedOrder result;
    int counted = 0;
    for (int j = 0; j < kOrderLevels; ++j) {
        OrderLevel level;
        level.dt = c.run.dt / std::exp2(j);
        const std::vector<double> run = probe_series(c, engine, level.dt);
        level.error = largest_gap(run, exact);
        level.round_off = largest_gap(run, probe_series(c, "modal", level.dt));
        level.counts = level.error > 0 && level.error >= kErrorOverRoundOff * level.round_off;
        counted += level.counts;
        result.levels.push_back(level);
    }
    if (counted >= kLeastLevels) {
        result.order = slope(result.levels);
        return result;
    }
    std::ostringstream why;
    why << "only " << counted << " of dt, dt/2, dt/4, dt/8 have an error at least " << kErrorOverRoundOff
        << " times their round-off (errors";
    for (const OrderLevel& l : result.levels) why << " " << l.error;
    why << " m)";
    result.why = why.str();
    return result;
}

}  // namespace tramp
