// Splits BVH text into words and lines without copying: a cursor over the whole file.
// Lines end at "\n", "\r\n" or a lone "\r" (all counted once, as an editor shows them), so
// messages can name the line. Blanks are spaces, tabs, \f and \v; words are runs of other
// characters, and each brace is a word by itself.
#pragma once
#include <string>
#include <string_view>

namespace manimo {

struct BvhLexer {
  std::string_view text;
  size_t pos = 0;
  int line = 1;       // line of `pos`
  int word_line = 1;  // line of the last word returned

  explicit BvhLexer(std::string_view t) : text(t) {
    if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) pos = 3;  // UTF-8 BOM
  }

  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }
  static bool is_newline(char c) { return c == '\n' || c == '\r'; }
  static bool is_space(char c) { return is_blank(c) || is_newline(c); }

  bool at_end() const { return pos >= text.size(); }

  void skip_blanks() {
    while (pos < text.size() && is_blank(text[pos])) ++pos;
  }

  // Skips blanks; true when the current line (or the text) ends here.
  bool at_line_end() {
    skip_blanks();
    return pos >= text.size() || is_newline(text[pos]);
  }

  // Consumes one line ending if `pos` is on one.
  void skip_newline() {
    if (pos >= text.size()) return;
    if (text[pos] == '\r') {
      ++pos;
      if (pos < text.size() && text[pos] == '\n') ++pos;
      ++line;
    } else if (text[pos] == '\n') {
      ++pos;
      ++line;
    }
  }

  // Moves past the end of the current line.
  void next_line() {
    while (pos < text.size() && !is_newline(text[pos])) ++pos;
    skip_newline();
  }

  // Skips blank lines; false at the end of the text.
  bool skip_to_content() {
    for (;;) {
      skip_blanks();
      if (pos >= text.size()) return false;
      if (!is_newline(text[pos])) return true;
      skip_newline();
    }
  }

  static bool is_brace(char c) { return c == '{' || c == '}'; }

  // A brace is a word of its own even when written against its neighbours ("{OFFSET",
  // "0}", "}}").
  std::string_view take_word() {
    const size_t start = pos;
    if (pos < text.size() && is_brace(text[pos]))
      ++pos;
    else
      while (pos < text.size() && !is_space(text[pos]) && !is_brace(text[pos])) ++pos;
    word_line = line;
    return text.substr(start, pos - start);
  }

  // The next word on any line; empty at the end of the text.
  std::string_view next_word() {
    if (!skip_to_content()) {
      word_line = line;
      return {};
    }
    return take_word();
  }

  // The next word on the current line; empty when the line ends.
  std::string_view next_word_on_line() {
    if (at_line_end()) {
      word_line = line;
      return {};
    }
    return take_word();
  }

  // The rest of the current line with blanks trimmed at both ends (the newline stays).
  std::string_view rest_of_line() {
    skip_blanks();
    const size_t start = pos;
    while (pos < text.size() && !is_newline(text[pos])) ++pos;
    size_t end = pos;
    while (end > start && is_blank(text[end - 1])) --end;
    word_line = line;
    return text.substr(start, end - start);
  }

  // A name: the rest of the line up to an opening brace, blanks trimmed. Consumes the brace
  // too (setting `brace`), so "JOINT Hips {" and "JOINT Hips{OFFSET ..." open the block.
  std::string_view name_until_brace(bool& brace) {
    skip_blanks();
    const size_t start = pos;
    while (pos < text.size() && !is_newline(text[pos]) && text[pos] != '{') ++pos;
    size_t end = pos;
    while (end > start && is_blank(text[end - 1])) --end;
    brace = pos < text.size() && text[pos] == '{';
    if (brace) ++pos;
    word_line = line;
    return text.substr(start, end - start);
  }

  // True when only blanks and line endings remain.
  bool only_space_left() const {
    for (size_t i = pos; i < text.size(); ++i)
      if (!is_space(text[i])) return false;
    return true;
  }
};

// Case-insensitive ASCII comparison (BVH keywords may be written in any case).
inline bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

// A word as it appears in a message: quoted, at most 40 characters, control bytes as '?'.
inline std::string quoted(std::string_view word) {
  std::string out = "'";
  const size_t n = word.size() > 40 ? 40 : word.size();
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(word[i]);
    out += (c < 0x20 || c == 0x7f) ? '?' : static_cast<char>(c);
  }
  if (word.size() > 40) out += "...";
  return out + "'";
}

}  // namespace manimo
