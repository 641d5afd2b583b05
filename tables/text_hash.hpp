// A short, stable name for a text: the truth cache's file names and run_info's `case_tables`.
// FNV-1a is enough here: it tells apart inputs, it is not guarding against anyone forging them.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace tramp {

// FNV-1a of `text`, 64 bits, as 16 lower-case hex digits.
inline std::string hash_text(std::string_view text) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    static const char* digits = "0123456789abcdef";
    std::string out(16, '0');
    for (int i = 15; i >= 0; --i, h >>= 4) out[static_cast<std::size_t>(i)] = digits[h & 15];
    return out;
}

}  // namespace tramp
