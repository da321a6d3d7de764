#pragma once
// The HTML pieces the demo's report page and the grader's grade page share: escaping for text,
// attributes and relative URLs, and one style sheet (palette, type, tables, figures, click marks).
#include <string>
#include <string_view>

namespace NCL::CSC8503 {
    // For HTML text or a quoted attribute value: & < > " ' as entities, every other byte unchanged.
    std::string HtmlText(std::string_view text);
    // A relative URL (a name inside the output folder) for an attribute: every byte outside the
    // unreserved set and '/' percent-encoded, so '#', '?', '%' and spaces still load.
    std::string HtmlUrl(std::string_view name);
    // The pages' common CSS; each page appends its own rules after it.
    extern const char* const HtmlBaseStyle;
}
