// CPU time of the calling thread (s): with cases running in parallel, process time would add the
// other threads' work.
#pragma once

#include <ctime>

namespace tramp {

inline double thread_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// CPU time of the whole process, every thread's (s): on a machine shared with other work, a
// count of the time this process ran, where the wall clock also counts its waits for a core.
inline double process_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace tramp
