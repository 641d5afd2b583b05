#include "app/numeric_flag.hpp"

#include <charconv>
#include <string>

namespace tramp::app {

CLI::Validator whole_number(unsigned long long minimum, unsigned long long maximum) {
    const std::string range = "a whole number from " + std::to_string(minimum) + " to " + std::to_string(maximum);
    return CLI::Validator(
        [minimum, maximum, range](std::string& text) -> std::string {
            const std::string refusal = "must be " + range + ", not '" + text + "'";
            if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return refusal;
            unsigned long long value = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
            if (error != std::errc() || end != text.data() + text.size()) return refusal;  // past 2^64 − 1
            if (value < minimum || value > maximum) return refusal;
            return {};
        },
        "INT in " + std::to_string(minimum) + ".." + std::to_string(maximum));
}

}  // namespace tramp::app
