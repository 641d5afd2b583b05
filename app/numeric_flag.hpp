// The one check of every numeric flag of `tramp` (docs/cli.md): the text must be a whole number
// in the flag's range, and a value that is not says so in words, naming the flag —
// `tramp: --jobs: must be a whole number from 1 to 2147483647, not '0' (see tramp --help)` —
// where CLI11's own range checks print the limits of a double in full.
#pragma once

#include <CLI/CLI.hpp>

#include <limits>

namespace tramp::app {

// Whole numbers from `minimum` to `maximum`, written in decimal digits without a sign, a space
// or anything else (so `1e3`, `+2`, `0x10` and ` 3` are refused rather than half read). It
// checks the text before CLI11 converts it, so a value too large for the option's type is
// refused here, with the range, and never overflows.
CLI::Validator whole_number(unsigned long long minimum, unsigned long long maximum);

// The range of an option of type T from `minimum` up.
template <class T>
CLI::Validator whole_number_from(T minimum) {
    static_assert(std::numeric_limits<T>::is_integer);
    return whole_number(static_cast<unsigned long long>(minimum),
                        static_cast<unsigned long long>(std::numeric_limits<T>::max()));
}

}  // namespace tramp::app
