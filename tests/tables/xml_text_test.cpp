// The one XML escaper (tables/xml_text.hpp) that junit.xml, the SVG charts and the HTML report use.
#include "tables/xml_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace tramp {
namespace {

TEST(XmlText, EscapesMarkupCharacters) {
    EXPECT_EQ(xml_escaped("<&>\"'"), "&lt;&amp;&gt;&quot;&#39;");
    EXPECT_EQ(xml_escaped("plain text, 1.5 m/s²"), "plain text, 1.5 m/s²");
}

TEST(XmlText, KeepsWhitespaceAsReferencesAndReplacesOtherControlCharacters) {
    // A raw line break in an attribute value reads back as a space; the reference keeps it.
    EXPECT_EQ(xml_escaped("a\tb\nc\rd"), "a&#9;b&#10;c&#13;d");
    // U+0001 is not allowed in XML 1.0 even as &#1;: it becomes U+FFFD, so the gap stays visible.
    EXPECT_EQ(xml_escaped(std::string("a\x01") + "b"),
              "a\xEF\xBF\xBD"
              "b");
}

}  // namespace
}  // namespace tramp
