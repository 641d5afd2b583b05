// The report's charts, each a complete SVG document (each drawn in its own chart_*.cpp). They
// take the tables as read from OUT and draw nothing they would have to simulate.
#pragma once

#include "reports/check_groups.hpp"
#include "reports/run_data.hpp"
#include "reports/what_broke.hpp"

#include <optional>
#include <string>
#include <vector>

namespace tramp::reports {

// One engine's trajectory for the height chart, with its apex_1, apex_2, … from metrics.csv.
struct HeightSeries {
    std::string engine;
    const BallSeries* ball = nullptr;
    std::vector<double> apexes;
};

// A predictable apex_k of the converged truth (truth.csv): the answer the engines are judged by.
struct ConvergedApex {
    int k = 0;
    double value = 0, error_estimate = 0;  // m
    std::optional<double> flight_begin;  // s, phase_begin: where its flight starts
};

// Ball height z(t), engines overlaid each in its colour, contact phases (contacts > 0) shaded,
// apexes marked, the converged apexes in black with their error bars; from `horizon` on
// (truth.csv: the start of the first unpredictable phase) the chart is hatched grey: what the
// engines show there is not a fact of the physics.
std::string height_chart(const std::string& case_name, const std::vector<HeightSeries>& series,
                         std::optional<double> horizon = std::nullopt,
                         const std::vector<ConvergedApex>& converged = {});

// A suspect's ball height against the consensus's with the tube around the consensus, the first
// time they part by more than it, and the part past the predictable horizon hatched grey.
std::string parting_chart(const Parting& parting);

// The nets and the ball seen from +x, slightly above, at each snapshot moment (one row of small
// multiples per engine); the flat scene at t = 0 when no snapshots were written.
std::string scene_chart(const CaseData& c);

// One bar per line of the grouped checks (validation, then regression, each under a heading):
// difference / tolerance on a log scale, a line at 1, PASS green, FAIL red.
std::string checks_chart(const std::vector<CheckLine>& lines);

// Relative error against CPU time, log-log, one line per engine, integrator and metric, for the
// points of one case.
std::string work_precision_chart(const std::string& case_name, const std::vector<WorkPrecisionRow>& points);

// For one metric of one case, one line per engine and integrator (its dt ladder): the CPU time
// of the integration per simulated second against the relative error versus the converged
// value, log-log, engines in their colours and each integrator in its own dash.
std::string engine_comparison_chart(const std::string& case_name, const std::string& metric,
                                    const std::vector<WorkPrecisionRow>& points, double simulated_seconds);

// Node-steps per second against nodes per net (n²), log-log, one line per engine, integrator,
// threads and contact.
std::string bench_chart(const std::vector<BenchRow>& points);

// The model's node-steps per second against the commits of bench_history.csv (numbered oldest
// first), linear, one line per scene (n, contact, threads).
std::string bench_history_chart(const std::vector<BenchHistoryRow>& rows);

// Largest stable dt against contact stiffness, log-log, with the stability estimate dashed.
std::string stability_chart(const std::vector<StabilityRow>& points);

}  // namespace tramp::reports
