// Running a command line from a test with its output captured.
#pragma once

#include "tests/support/test_folder.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <string>

namespace tramp::test {

struct Outcome {
    int status = -1;  // exit status, or -1 when the process did not exit normally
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

}  // namespace tramp::test
