// A measurement tool's main: named measurements that print tables and assert nothing, run all in
// order or only those named on the command line (`tool BounceStudy Cost`).
#pragma once

#include <cstdio>
#include <string_view>
#include <vector>

namespace tramp::measure {

struct Measurement {
    std::string_view name;
    void (*run)();
};

inline int run_measurements(int argc, char** argv, const std::vector<Measurement>& measurements) {
    std::vector<std::string_view> wanted(argv + 1, argv + argc);
    for (std::string_view name : wanted) {
        bool known = false;
        for (const Measurement& m : measurements) known = known || m.name == name;
        if (!known) {
            std::fprintf(stderr, "%s: unknown measurement '%.*s'; known:", argv[0], int(name.size()), name.data());
            for (const Measurement& m : measurements) std::fprintf(stderr, " %.*s", int(m.name.size()), m.name.data());
            std::fprintf(stderr, "\n");
            return 2;
        }
    }
    for (const Measurement& m : measurements) {
        bool run = wanted.empty();
        for (std::string_view name : wanted) run = run || m.name == name;
        if (!run) continue;
        std::printf("== %.*s\n", int(m.name.size()), m.name.data());
        m.run();
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace tramp::measure
