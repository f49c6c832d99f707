// User text (a model's title) inside a LaTeX document, in text mode.
// Grammar (the LaTeX kernel with pdfTeX's default input encoding, UTF-8
// since LaTeX 2018): the ten specials # $ % & _ { } ~ ^ \ are escaped
// (\#, \$, \%, \&, \_, \{, \}, \textasciitilde{}, \textasciicircum{},
// \textbackslash{}); < > | are written as their text commands, since the
// OT1 font encoding shows other glyphs in their slots (" shows as a closing
// quote: harmless). TeX's ligatures of '' `` -- (a closing or opening double
// quote, a dash) are broken by an empty group ('{}', so x'' shows as typed). A line end or
// any other control character would end a paragraph or be an invalid
// character, so it becomes a space; a character outside ASCII, which
// `inputenc` may not have set up (an error "Unicode character ... not set up
// for use with LaTeX"), and an invalid UTF-8 byte become '?'.
#pragma once

#include <string>

namespace bristlebot {

std::string latex_text(const std::string& text);

}  // namespace bristlebot
