// Running a command line from a test with its output captured.
#pragma once

#include "test_folder.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <string>

namespace tramp::test {

struct Outcome {
    int status = -1;   // exit status, or -1 when the process did not exit normally
    std::string out, err;
};

// Runs `command` through the shell, stdout and stderr into files of `scratch`.
inline Outcome run_command(const std::string& command, const fs::path& scratch) {
    const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
    const std::string full = command + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
    const int raw = std::system(full.c_str());
    Outcome o;
    o.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    o.out = read_text(out);
    o.err = read_text(err);
    return o;
}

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

}  // namespace tramp::test
