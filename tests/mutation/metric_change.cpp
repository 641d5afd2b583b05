// metric_change BASE MUTANT: whether a mutant changed any metric (tests/mutation/README.md,
// "Equivalent mutants"). BASE and MUTANT are two metrics.csv of the same validation, of the
// unmutated and of the mutated copy. Prints one CSV record `values_compared,first_change`:
//   values_compared  the values of BASE compared (every row but the CPU-time metrics, which no
//                    two runs reproduce: core/metric_families.hpp's machine_cost);
//   first_change     empty when every value is bit-identical and both files hold the same rows,
//                    else the first difference in BASE's order: `case/engine/metric: a -> b`, or
//                    the row that one file holds and the other does not.
// Bit-identical, not within a tolerance: an equivalent mutant must change no result at all, and
// the unmutated build reproduces its own values exactly (the same binary, one thread per job).
// A file missing or malformed is exit 2 with its one-line reason.
#include "core/metric_families.hpp"
#include "tables/csv.hpp"
#include "tables/metric_table.hpp"

#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

using Key = std::tuple<std::string, std::string, std::string>;

std::string key_text(const Key& key) {
    return std::get<0>(key) + "/" + std::get<1>(key) + "/" + std::get<2>(key);
}

std::map<Key, double> physical_values(const std::filesystem::path& path) {
    std::map<Key, double> values;
    for (const tramp::MetricRow& row : tramp::read_metrics(path)) {
        if (tramp::is_machine_cost(row.metric)) continue;
        values.emplace(Key{row.case_name, row.engine, row.metric}, row.value);
    }
    return values;
}

bool same_bits(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

std::string round_trip(double value) {
    std::ostringstream text;
    text.precision(17);
    text << value;
    return text.str();
}

// The first difference between the two runs, or "" when there is none.
std::string first_change(const std::map<Key, double>& base, const std::map<Key, double>& mutant) {
    for (const auto& [key, value] : base) {
        const auto found = mutant.find(key);
        if (found == mutant.end()) return key_text(key) + ": only in the unmutated run";
        if (!same_bits(value, found->second))
            return key_text(key) + ": " + round_trip(value) + " -> " + round_trip(found->second);
    }
    for (const auto& [key, value] : mutant)
        if (!base.contains(key)) return key_text(key) + ": only in the mutant's run";
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: metric_change BASE_METRICS_CSV MUTANT_METRICS_CSV\n";
        return 2;
    }
    try {
        const auto base = physical_values(argv[1]);
        const auto mutant = physical_values(argv[2]);
        const std::string change = first_change(base, mutant);
        std::cout << tramp::csv::format_row({std::to_string(base.size()), change});
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "metric_change: " << e.what() << "\n";
        return 2;
    }
}
