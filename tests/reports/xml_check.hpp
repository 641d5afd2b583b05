// A tiny XML well-formedness checker for the tests: elements balanced and properly nested, one
// root, attribute values quoted and unique per element, '&' only as a known or numeric entity,
// '<' only as markup. Enough to prove the report's SVG and XHTML-style page parse; it is not a
// validating parser (no DTD, no namespaces).
#pragma once

#include <cctype>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace tramp::test {

namespace detail {

inline bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':'; }
inline bool name_char(char c) {
    return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
}

// An entity starting at text[i] == '&': its length, or 0 when it is not one.
inline std::size_t entity_length(std::string_view text, std::size_t i) {
    const auto semi = text.find(';', i);
    if (semi == std::string_view::npos || semi - i > 10) return 0;
    const std::string_view body = text.substr(i + 1, semi - i - 1);
    static const std::set<std::string_view> named = {"amp", "lt", "gt", "quot", "apos"};
    if (named.count(body)) return semi - i + 1;
    if (body.size() >= 2 && body[0] == '#') {
        const bool hex = body[1] == 'x';
        const std::string_view digits = body.substr(hex ? 2 : 1);
        if (digits.empty()) return 0;
        for (char c : digits)
            if (!(hex ? std::isxdigit(static_cast<unsigned char>(c)) : std::isdigit(static_cast<unsigned char>(c))))
                return 0;
        return semi - i + 1;
    }
    return 0;
}

inline std::string where(std::string_view text, std::size_t i) {
    std::size_t line = 1;
    for (std::size_t k = 0; k < i && k < text.size(); ++k) line += text[k] == '\n';
    return "line " + std::to_string(line) + ": ";
}

// The attributes of the start tag <name> that begins at i, read from k (just past its name):
// name="value" pairs up to its '>' or '/>', on which k ends. What is wrong and where, or nothing.
inline std::optional<std::string> read_attributes(std::string_view text, std::size_t i, std::size_t& k,
                                                  const std::string& name) {
    std::set<std::string> attributes;
    for (;;) {
        const std::size_t before = k;
        while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
        if (k >= text.size()) return where(text, i) + "unclosed tag <" + name;
        if (text[k] == '>' || text.substr(k, 2) == "/>") return std::nullopt;
        if (k == before) return where(text, k) + "attributes of <" + name + "> not separated by space";
        const std::size_t a = k;
        if (!name_start(text[k])) return where(text, k) + "bad attribute name in <" + name + ">";
        while (k < text.size() && name_char(text[k])) ++k;
        const std::string attribute(text.substr(a, k - a));
        if (!attributes.insert(attribute).second) return where(text, k) + "duplicate attribute " + attribute;
        if (k >= text.size() || text[k] != '=') return where(text, k) + "attribute " + attribute + " without a value";
        ++k;
        if (k >= text.size() || (text[k] != '"' && text[k] != '\''))
            return where(text, k) + "unquoted attribute " + attribute;
        const char quote = text[k++];
        const auto end = text.find(quote, k);
        if (end == std::string_view::npos) return where(text, k) + "unterminated attribute " + attribute;
        for (std::size_t v = k; v < end; ++v) {
            if (text[v] == '<') return where(text, v) + "'<' in attribute " + attribute;
            if (text[v] == '&' && entity_length(text, v) == 0)
                return where(text, v) + "bare '&' in attribute " + attribute;
        }
        k = end + 1;
    }
}

// The end tag at i, which must close the innermost open element; i ends past its '>'. What is
// wrong and where, or nothing.
inline std::optional<std::string> read_end_tag(std::string_view text, std::size_t& i, std::vector<std::string>& open) {
    std::size_t k = i + 2;
    while (k < text.size() && name_char(text[k])) ++k;
    const std::string name(text.substr(i + 2, k - i - 2));
    while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
    if (k >= text.size() || text[k] != '>') return where(text, i) + "malformed end tag </" + name;
    if (open.empty() || open.back() != name)
        return where(text, i) + "end tag </" + name + "> does not match <" + (open.empty() ? "" : open.back()) + ">";
    open.pop_back();
    i = k + 1;
    return std::nullopt;
}

}  // namespace detail

// nullopt when `text` is well-formed, else what is wrong and where. A leading <?xml ...?>, a
// <!DOCTYPE ...> and comments are allowed.
inline std::optional<std::string> xml_error(std::string_view text) {
    using namespace detail;
    std::vector<std::string> open;
    bool root_seen = false;
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (c == '&') {
            const std::size_t n = entity_length(text, i);
            if (n == 0) return where(text, i) + "bare '&' in text";
            i += n;
            continue;
        }
        if (c != '<') {
            if (open.empty() && !std::isspace(static_cast<unsigned char>(c)))
                return where(text, i) + "text outside the root element";
            ++i;
            continue;
        }
        if (text.substr(i, 4) == "<!--") {
            const auto end = text.find("-->", i + 4);
            if (end == std::string_view::npos) return where(text, i) + "unclosed comment";
            i = end + 3;
            continue;
        }
        if (text.substr(i, 2) == "<?" || text.substr(i, 9) == "<!DOCTYPE") {
            if (root_seen) return where(text, i) + "declaration after the root element";
            const auto end = text.find('>', i);
            if (end == std::string_view::npos) return where(text, i) + "unclosed declaration";
            i = end + 1;
            continue;
        }
        if (text.substr(i, 2) == "</") {
            if (auto error = read_end_tag(text, i, open)) return error;
            continue;
        }
        // A start tag: name, attributes name="value", then '>' or '/>'.
        std::size_t k = i + 1;
        if (k >= text.size() || !name_start(text[k])) return where(text, i) + "'<' that starts no tag";
        while (k < text.size() && name_char(text[k])) ++k;
        const std::string name(text.substr(i + 1, k - i - 1));
        if (open.empty() && root_seen) return where(text, i) + "second root element <" + name + ">";
        if (auto error = read_attributes(text, i, k, name)) return error;
        root_seen = true;
        if (text[k] == '/') {
            i = k + 2;
        } else {
            open.push_back(name);
            i = k + 1;
        }
    }
    if (!open.empty()) return "unclosed element <" + open.back() + ">";
    if (!root_seen) return std::string("no root element");
    return std::nullopt;
}

// Every <svg ...>...</svg> in a page (they do not nest in our reports).
inline std::vector<std::string> svg_documents(const std::string& page) {
    std::vector<std::string> found;
    for (std::size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at + 1)) {
        const auto end = page.find("</svg>", at);
        if (end == std::string::npos) break;
        found.push_back(page.substr(at, end + 6 - at));
    }
    return found;
}

}  // namespace tramp::test
