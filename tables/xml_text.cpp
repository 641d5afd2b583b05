#include "tables/xml_text.hpp"

namespace tramp {

std::string xml_escaped(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&#39;";
                break;
            // Kept as references so an attribute value keeps its line breaks and tabs.
            case '\n':
                out += "&#10;";
                break;
            case '\r':
                out += "&#13;";
                break;
            case '\t':
                out += "&#9;";
                break;
            default:
                // Below 0x20: not allowed in XML 1.0, not even as &#N;. DEL is allowed but
                // discouraged, and no table means it.
                if (c < 0x20 || c == 0x7f)
                    out += "\xEF\xBF\xBD";
                else
                    out += ch;
        }
    }
    return out;
}

}  // namespace tramp
