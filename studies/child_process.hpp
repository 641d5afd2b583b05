// Running another program and reading what it printed: `tramp bench --against` times each repeat
// in a child process of its own, this binary's and the other's alike, so both start equal.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tramp {

struct ChildOutcome {
    int status = -1;  // exit status, or -1 when the child did not exit normally (a signal)
    std::string out, err;  // everything it wrote to stdout and stderr
};

// Runs `program` with `arguments` (no shell), standard input from /dev/null, and waits for it.
// Throws std::runtime_error naming the program when it cannot be started.
ChildOutcome run_child(const std::filesystem::path& program, const std::vector<std::string>& arguments);

// The path of the running executable (/proc/self/exe).
std::filesystem::path this_executable();

}  // namespace tramp
