// The one way text goes into a comment of generated code (the header of an emitted include):
// paths, scene names and descriptions come from the user, and a newline in a directory name
// must not end the comment and make the rest of the name live code. A line comment ends only at
// a line end, so control characters (newline, carriage return, form feed, ...) are written as
// \xNN, and a backslash, which would splice the next line into the comment (and a line after a
// spliced one is no longer a comment's), is written as \x5c. The result is always exactly one
// line.
#pragma once
#include <string>
#include <string_view>

namespace brdfgen {

// "// " + text (made safe as above) + "\n".
std::string lineComment(std::string_view text);

// The text as lineComment writes it, without the "// " and the newline.
std::string commentSafe(std::string_view text);

}  // namespace brdfgen
