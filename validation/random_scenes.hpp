// Scenes nobody tuned: `tramp validate --random N --seed S` draws N scenes from the
// distribution below, writes them as ordinary tables into OUT/random/ (scenes.csv, cases.csv and a
// checks.csv of every engine against the converged truth, tolerances derived as for
// cases/checks.csv), and validates those tables, so any failure can be rerun by name:
// `tramp validate --cases OUT/random --case random_s1_3`. Case names carry the seed.
//
// The distribution (docs/cli.md#random-scenes), every draw uniform unless said:
//   trampolines     1, 2 or 3
//   per net         n 5…11; spacing a 0.6…1.4 m; node_mass 0.05…0.2 kg; stiffness 200…1000 N/m
//                   (log-uniform); damping 2…15 N·s/m; rest_length 0…0.8·a (the net stays in
//                   tension); theta_x −0.4…0.4 rad
//   placement       net 0 at the origin; net i beside net i−1 along +y with a gap of 0.5…2 m
//                   and 1…5 m lower, so no two nets touch and a ball leaving one may reach the next
//   ball            mass 0.2…2 kg (log-uniform); radius (0.9…2)·a_max, at most 0.4 of net 0's
//                   width and never below 0.9·a_max (> a/√2: it cannot slip through a cell);
//                   contact_stiffness 3e4…3e5 N/m (log-uniform)
//   start           over the middle half of net 0, its centre 0.5…3 m above the net's top plus
//                   the radius; velocity x, y −1…1 m/s, z −2…0 m/s
//   run             symplectic_euler, dt = half the stability estimate rounded down to 1, 2 or
//                   5 × 10^k s; duration 2 s
// Restricted to what is physical and stable: the radius rule above (no slipping through), a net
// that holds the ball (the weight at most 0.2·stiffness·spacing of every net, which the ranges
// guarantee: at most 19.6 N against at least 24 N), and dt below the estimate. The generator is a
// SplitMix64 with its own uniform mapping, so a seed gives the same scenes on every platform.
#pragma once

#include "truth/truth.hpp"
#include "validation/checks.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

struct RandomOptions {
    int count = 20;
    std::uint64_t seed = 1;
    int threads = 1;
    Progress* progress = nullptr;  // told of each truth run and tolerance derivation
};

// The drawn tables as text: scenes.csv and cases.csv (deterministic for a seed).
struct RandomTables {
    std::string scenes, cases;
};
RandomTables draw_random_tables(int count, std::uint64_t seed);

// Where one engine converges on one drawn scene (DerivedTolerance::limit) beside the truth: the
// test that every judge integrates the same physics, whatever its dt. Against the truth it still
// carries what the engine's ladder has not resolved (a contact event at first order); against
// where the model converges on the same ladder (law_reference) only the law difference is left.
struct EngineLimit {
    std::string case_name, engine, metric;
    CheckKind kind = CheckKind::abs;
    double truth = 0, truth_error = 0, limit = 0;
    double distance = 0;  // |limit − truth|, over |truth| for kind rel
};

// The model's limit on the same case and metric, or nullptr.
const EngineLimit* law_reference(const std::vector<EngineLimit>& limits, const EngineLimit& l);

struct RandomValidation {
    std::filesystem::path folder;  // OUT/random
    std::vector<EngineLimit> limits;  // also in OUT/random/limits.csv
};

// Draws the scenes into OUT/random/, computes their truth (cached in OUT/converged), derives every
// engine's tolerances (model; bullet and mujoco when built) and writes OUT/random/checks.csv and
// OUT/random/limits.csv (case,engine,metric,kind,truth,truth_error,limit,distance).
RandomValidation write_random_tables(const std::filesystem::path& out, const RandomOptions& options);

// The closing note of a random validation: the seed, how many metrics were unpredictable, the
// largest distance to the truth per engine and metric family, with its case, and per engine and
// family the largest and median distance of where the engine converges to the truth.
std::string random_summary(const std::vector<CheckResult>& results, const std::vector<CaseTruth>& truths,
                           std::uint64_t seed, const std::vector<EngineLimit>& limits = {});

}  // namespace tramp
