// Scanning an include's text for the ABI's checks and messages: comments blanked, whole words
// found, lines counted (the line numbers the user's editor shows).
#pragma once
#include <cstddef>
#include <string>

namespace brdfgen::conformance {

// The include's text with comments and "strings" (#include names) blanked, newlines kept.
std::string withoutComments(const std::string& text);
// The 1-based line of offset `at`.
int lineAt(const std::string& text, size_t at);
// Where `word` first occurs as a whole word at or after `from`, followed (after blanks) by
// `then` when given; npos when nowhere.
size_t findWordFrom(const std::string& code, const std::string& word, size_t from, const std::string& then = "");
size_t findWord(const std::string& code, const std::string& word, const std::string& then = "");
// Line `line` (1-based) of `text`, "" past its end.
std::string lineOf(const std::string& text, int line);

}  // namespace brdfgen::conformance
