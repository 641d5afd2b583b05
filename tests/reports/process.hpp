// The `tramp` command line from the report tests, and the small case table they run.
#pragma once

#include "tests/support/process.hpp"

namespace tramp::test {

// The `tramp` executable this build made (TRAMP_EXE is set by the test's CMakeLists).
inline Outcome tramp(const std::string& args, const fs::path& scratch) {
    return run_command(std::string("'") + TRAMP_EXE + "' " + args, scratch);
}

// A small case table that runs in well under a second: a 7×7 net of spacing 0.5 m with a ball of
// radius 0.5 m (too big to fall through a cell) dropped from 2 m, bouncing for 1.5 s, and the net
// alone; checks that pass, one that fails (an impossible tolerance) and one that is missing (no
// baseline). The description carries markup characters.
inline void write_small_cases(const fs::path& folder) {
    write_text(folder / "scenes.csv", "scene,n,spacing\nsmall,7,0.5\n");
    write_text(folder / "cases.csv",
               "case,scene,ball_mass,ball_radius,ball_x,ball_y,ball_z,duration,engines,description\n"
               "bounce,small,1,0.5,0.25,0.25,2,1.5,model;exact,\"A ball <&> \"\"quoted\"\" bouncing\"\n"
               "net_alone,small,0,,,,,0.2,model;exact,The net alone\n");
    write_text(folder / "checks.csv",
               "case,metric,reference,candidate,tolerance,kind\n"
               "bounce,rest_sag,exact,model,1e-6,rel\n"
               "bounce,loaded_sag,exact,model,1e-300,abs\n"
               "bounce,apex_1,baseline,model,1e-9,rel\n"
               "net_alone,rest_sag,exact,model,1e-6,rel\n");
}

// The small cases validated into dir/out (one check fails on purpose: exit 1), then reported.
inline void validate_and_report_small_cases(const fs::path& dir, Outcome& report) {
    write_small_cases(dir / "cases");
    const fs::path out = dir / "out";
    const Outcome v = tramp("validate --cases '" + (dir / "cases").string() + "' --out '" + out.string() + "'", dir);
    ASSERT_EQ(v.status, 1) << "one check is meant to fail; stderr: " << v.err;
    report = tramp("report --out '" + out.string() + "'", dir);
    ASSERT_EQ(report.status, 0) << report.err;
}

}  // namespace tramp::test
