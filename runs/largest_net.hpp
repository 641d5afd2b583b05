// The largest n, every net of a scene at it, whose cost stays within a limit: what a refusal
// (memory, time) offers instead of the scene asked for. Bisection: each cost grows with n.
#pragma once

#include "core/scene.hpp"

#include <algorithm>
#include <functional>

namespace tramp {

// The largest n from 3 to the scene's largest whose `cost` is at most `limit`; 2 when not even
// n = 3 fits.
inline int largest_n_within(const Scene& scene, const std::function<double(const Scene&)>& cost, double limit) {
    auto at = [&](int n) {
        Scene smaller = scene;
        for (TrampolineSpec& t : smaller.trampolines) t.n = n;
        return cost(smaller);
    };
    int fits = 2, fails = 3;
    for (const TrampolineSpec& t : scene.trampolines) fails = std::max(fails, t.n);
    while (fails - fits > 1) {
        const int mid = fits + (fails - fits) / 2;
        (at(mid) <= limit ? fits : fails) = mid;
    }
    return fits;
}

}  // namespace tramp
