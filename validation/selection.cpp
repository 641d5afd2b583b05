#include "validation/selection.hpp"

#include "core/input_error.hpp"
#include "tables/csv.hpp"

#include <charconv>
#include <string_view>

namespace tramp {

Shard parse_shard(const std::string& text) {
    if (text.empty()) return {};
    // from_chars, not stoi: no leading blanks or signs slip through as a number.
    auto whole_number = [](std::string_view digits, int& value) {
        const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        return !digits.empty() && error == std::errc() && end == digits.data() + digits.size();
    };
    const auto slash = text.find('/');
    Shard s;
    const std::string_view all(text);
    if (slash == std::string::npos || !whole_number(all.substr(0, slash), s.index) ||
        !whole_number(all.substr(slash + 1), s.count) || s.count < 1 || s.index < 1 || s.index > s.count)
        throw InputError("--shard " + csv::quoted_for_message(text) + ": expected K/N with 1 <= K <= N");
    return s;
}

std::vector<const CaseSpec*> select_cases(const CaseLibrary& library, const std::vector<CheckSpec>& checks,
                                          const std::vector<std::string>& names, const Shard& shard) {
    std::vector<const CaseSpec*> selected;
    for (const auto& name : names) selected.push_back(&library.find(name));
    if (selected.empty())
        for (const auto& c : library.cases)
            if (!engines_needed(checks, c.name).empty()) selected.push_back(&c);
    std::vector<const CaseSpec*> slice;
    for (std::size_t i = 0; i < selected.size(); ++i)
        if (static_cast<int>(i % shard.count) == shard.index - 1) slice.push_back(selected[i]);
    return slice;
}

}  // namespace tramp
