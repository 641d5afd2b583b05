#include "core/identifier.hpp"

#include <array>
#include <cstdio>

namespace tramp {

namespace {

bool allowed(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
        c == '.';
}

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

// A character as the message shows it: printable ASCII in quotes, anything else as its byte.
std::string shown(char c) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte > 0x20 && byte < 0x7F) return std::string("'") + c + "'";
    if (byte == ' ') return "a space";
    char hex[16];
    std::snprintf(hex, sizeof hex, "byte 0x%02X", static_cast<unsigned>(byte));
    return hex;
}

// The part before the first '.', which is what Windows compares with its device names.
std::optional<std::string> device_name(std::string_view name) {
    static constexpr std::array<std::string_view, 4> plain = {"con", "prn", "aux", "nul"};
    const std::string stem = identifier_fold(name.substr(0, name.find('.')));
    for (const auto d : plain)
        if (stem == d) return stem;
    if (stem.size() == 4 && (stem.starts_with("com") || stem.starts_with("lpt")) && stem[3] >= '0' && stem[3] <= '9')
        return stem;
    return std::nullopt;
}

std::string upper(std::string text) {
    for (char& c : text)
        if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    return text;
}

}  // namespace

std::optional<std::string> identifier_problem(std::string_view name) {
    if (name.empty()) return "it is empty";
    if (name.front() == '.') return "it starts with '.'";
    for (std::size_t i = 0; i < name.size(); ++i)
        if (!allowed(name[i]))
            return shown(name[i]) + " at character " + std::to_string(i + 1) +
                " is not allowed (only ASCII letters, digits, '_', '-' and '.')";
    if (name.back() == '.') return "it ends with '.'";
    if (name.size() > kIdentifierMaxLength)
        return "it has " + std::to_string(name.size()) + " characters, at most " +
            std::to_string(kIdentifierMaxLength) + " are allowed";
    if (const auto device = device_name(name))
        return "it names the Windows device " + upper(*device) + " (in any letter case, with any extension)";
    return std::nullopt;
}

std::string identifier_fold(std::string_view name) {
    std::string key(name);
    for (char& c : key) c = lower(c);
    return key;
}

}  // namespace tramp
