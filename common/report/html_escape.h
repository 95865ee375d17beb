#pragma once
// Escaping for text and attribute values in HTML and SVG. Every string the
// report did not write itself (scene, light and file names, JSON keys and
// values, labels) goes through here, so a name such as <script> shows as text.
#include <string>
#include <string_view>

namespace duo {

// Replaces & < > " ' by character references; safe in element content and in
// quoted attribute values.
std::string html_escape(std::string_view text);

}  // namespace duo
