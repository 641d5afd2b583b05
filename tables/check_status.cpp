#include "tables/check_status.hpp"

#include <array>
#include <utility>

namespace tramp {

namespace {

constexpr std::array<std::pair<CheckStatus, std::string_view>, 5> kStatusNames{{
    {CheckStatus::pass, "PASS"},
    {CheckStatus::fail, "FAIL"},
    {CheckStatus::missing, "MISSING"},
    {CheckStatus::unpredictable, "UNPREDICTABLE"},
    {CheckStatus::skipped, "SKIPPED"},
}};

constexpr std::array<std::pair<CheckKind, std::string_view>, 3> kKindNames{{
    {CheckKind::abs, "abs"},
    {CheckKind::rel, "rel"},
    {CheckKind::max, "max"},
}};

template <typename Enum, std::size_t N>
std::string_view name_of(const std::array<std::pair<Enum, std::string_view>, N>& names, Enum value) {
    for (const auto& [v, name] : names)
        if (v == value) return name;
    return "?";
}

template <typename Enum, std::size_t N>
std::optional<Enum> parse(const std::array<std::pair<Enum, std::string_view>, N>& names, std::string_view text) {
    for (const auto& [v, name] : names)
        if (name == text) return v;
    return std::nullopt;
}

}  // namespace

std::string_view status_name(CheckStatus status) { return name_of(kStatusNames, status); }
std::optional<CheckStatus> parse_check_status(std::string_view text) { return parse(kStatusNames, text); }
std::string_view kind_name(CheckKind kind) { return name_of(kKindNames, kind); }
std::optional<CheckKind> parse_check_kind(std::string_view text) { return parse(kKindNames, text); }

}  // namespace tramp
