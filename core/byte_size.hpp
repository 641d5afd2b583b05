// A byte count as people read it in an error message: decimal gigabytes (1 GB = 1e9 bytes), three
// significant digits.
#pragma once

#include <cstdio>
#include <string>

namespace tramp {

inline std::string gigabytes(double bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g GB", bytes / 1e9);
    return text;
}

}  // namespace tramp
