// Text made safe for XML character data and attribute values, for every XML the suite and its
// reports write (junit.xml, the SVG charts, the HTML report, which is well-formed XML too).
#pragma once

#include <string>
#include <string_view>

namespace tramp {

// &, <, >, " and ' as references (' as &#39;, which HTML knows and &apos; is not in HTML 4); tab
// and line ends as character references, so an attribute value keeps them; other control
// characters, which XML 1.0 does not allow even as references, as U+FFFD.
std::string xml_escaped(std::string_view text);

}  // namespace tramp
