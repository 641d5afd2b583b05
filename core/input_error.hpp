// Bad input found before anything runs (a case table's cell, a flag, an output table read back):
// the one error type for it, whose message is one line naming the file, line and column, or the
// parameter. `tramp` prints it and exits 2 (docs/cli.md).
#pragma once

#include <stdexcept>

namespace tramp {

class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace tramp
