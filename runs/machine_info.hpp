// What a speed figure needs beside it to be compared with another later: the CPU it ran on and
// how busy the machine was (Linux /proc; "unknown" and NaN where it cannot be read).
#pragma once

#include <string>

namespace tramp {

std::string cpu_model();  // the first "model name" of /proc/cpuinfo
double load_average();  // the 1-minute load average of /proc/loadavg
std::string utc_now();  // ISO 8601, e.g. 2026-12-18T13:40:13Z

}  // namespace tramp
