// Runs fn(0) … fn(count − 1) on up to `threads` threads (the calling one included). The first
// exception stops the hand-out of new items and is rethrown once every thread has stopped.
#pragma once

#include <functional>

namespace tramp {

void parallel_for(int count, int threads, const std::function<void(int)>& fn);

}  // namespace tramp
