#include "toml_precheck.h"

#include "scene.h"

#include <cstdint>
#include <cstdio>

namespace slope {

namespace {

// Length of the UTF-8 sequence at text[i] (1 to 4), or 0 when it is not well formed; its code
// point in `cp`.
size_t utf8_length(const std::string& text, size_t i, uint32_t& cp_out) {
  const auto b = [&](size_t k) { return static_cast<uint8_t>(text[k]); };
  const uint8_t c = b(i);
  cp_out = c;
  if (c < 0x80) return 1;
  size_t n = 0;
  uint32_t cp = 0;
  if ((c & 0xE0) == 0xC0) n = 2, cp = c & 0x1F;
  else if ((c & 0xF0) == 0xE0) n = 3, cp = c & 0x0F;
  else if ((c & 0xF8) == 0xF0) n = 4, cp = c & 0x07;
  else return 0;
  if (i + n > text.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b(i + k) & 0x3F);
  }
  const uint32_t min[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < min[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  cp_out = cp;
  return n;
}

// The code points for which toml++ 3.3.0's is_non_ascii_horizontal_whitespace() reaches
// TOML_UNREACHABLE (its table covers blocks of 0x3FA code points from U+00A0; blocks 0, 11 and 63
// fall through to the unreachable default). The parser asks that question in many places,
// inside strings and after errors too, so these characters are refused anywhere in the text.
bool mishandled_by_tomlplusplus(uint32_t cp) {
  if (cp < 0xA0 || cp > 0xFEFF || cp == 0xA0 || cp == 0x3000 || cp == 0xFEFF) return false;
  const uint64_t block = (cp - 0xA0) / 0x3FA;
  return !((1ull << block) & 0x7FFFFFFFFFFFF75Eull) && block != 5 && block != 7;
}

bool key_start(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '"' || c == '\'';
}

}  // namespace

void check_toml_text(const std::string& text, const std::string& file, const std::string& key) {
  enum class State { normal, comment, basic, literal, ml_basic, ml_literal } state = State::normal;
  size_t line = 1;
  bool line_start = true;  // only white space so far on this line (normal state)
  bool in_value = false;   // after a key's '=' (until the value ends with its line)
  std::string open;        // the open brackets and braces of a value (arrays, inline tables)
  char prev = '\n';  // the last significant character in the normal state ('\n': none yet on this line)
  // A string may start only where TOML puts one: a key at the start of a line, or after '=', '[',
  // '{', ',' (a value, an array element, an inline-table key) or a key's '.' (a dotted key
  // outside values; quoted dotted keys inside inline tables are refused).
  auto string_may_start = [&]() {
    return prev == '\n' || prev == '=' || prev == '[' || prev == '{' || prev == ',' ||
           (prev == '.' && !in_value);  // in a value '.' belongs to a number
  };
  auto fail = [&](const std::string& what) { throw SceneError(file, key, what + " (line " + std::to_string(line) + ")"); };
  // After a backslash in a basic string toml++ classifies the next character, and its
  // horizontal-whitespace test is undefined for some code points (U+00A1-U+0499 among them):
  // valid escapes are ASCII, so the next character must be ASCII.
  auto escape = [&](size_t& i) {
    if (i + 1 < text.size() && static_cast<uint8_t>(text[i + 1]) >= 0x80)
      fail("a character outside ASCII after a backslash in a string");
    if (i + 1 < text.size() && text[i + 1] == '\n') ++line;
    i += 1;
  };
  // A backslash in a multi-line basic string: an escape, or (followed by white space to the end
  // of the line) a line-ending backslash, after which toml++ skips white space and new lines and
  // tests the first other character for white space: it must be ASCII too. Returns the index
  // of the last character handled.
  auto line_ending_backslash = [&](size_t i) {
    size_t k = i + 1;
    while (k < text.size() && (text[k] == ' ' || text[k] == '\t' || text[k] == '\r' || text[k] == '\n')) {
      if (text[k] == '\n') ++line;
      ++k;
    }
    if (k == i + 1) {  // an ordinary escape
      escape(i);
      return i;
    }
    if (k < text.size() && static_cast<uint8_t>(text[k]) >= 0x80)
      fail("a character outside ASCII after a line-ending backslash");
    return k - 1;
  };
  auto starts = [&](size_t i, const char* s) { return text.compare(i, std::char_traits<char>::length(s), s) == 0; };
  const size_t bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // a UTF-8 byte-order mark
  for (size_t i = bom; i < text.size();) {
    const char c = text[i];
    if (c == '\0') fail("NUL byte in the file");
    uint32_t cp = 0;
    const size_t n = utf8_length(text, i, cp);
    if (n == 0) fail("not valid UTF-8");
    if (mishandled_by_tomlplusplus(cp)) {
      char u[16];
      std::snprintf(u, sizeof u, "U+%04X", static_cast<unsigned>(cp));
      fail(std::string("the character ") + u + ", which the TOML parser (toml++ 3.3.0) mishandles; write it in ASCII");
    }
    if (n > 1 && (state == State::normal)) fail("a character outside ASCII outside a string or comment");
    if (c == '\n') {
      ++line;
      if (state == State::comment) state = State::normal;
      if (state == State::normal) {
        line_start = true;
        prev = '\n';
        if (open.empty()) in_value = false;
      }
      i += 1;
      continue;
    }
    switch (state) {
      case State::normal:
        if ((c == '"' || c == '\'') && !string_may_start()) fail("a quote where no string can start");
        if ((starts(i, "\"\"\"") || starts(i, "\'\'\'")) && !(in_value || !open.empty()))
          fail("a multi-line string where a key is expected");
        if (c == '#') state = State::comment;
        else if (starts(i, "\"\"\"")) state = State::ml_basic, i += 2;
        else if (starts(i, "'''")) state = State::ml_literal, i += 2;
        else if (c == '"') state = State::basic;
        else if (c == '\'') state = State::literal;
        else if (c == '=' && open.empty()) in_value = true;
        else if ((c == '[' || c == '{') && (in_value || !open.empty())) open.push_back(c);
        else if ((c == ']' || c == '}') && !open.empty()) {
          if ((c == ']') != (open.back() == '['))
            fail(std::string("'") + c + "' closes " + (open.back() == '[' ? "an array" : "an inline table"));
          open.pop_back();
        }
        else if (c == '[' && line_start) {  // a table header: [name] or [[name]]
          size_t k = i + 1;
          if (k < text.size() && text[k] == '[') ++k;
          while (k < text.size() && (text[k] == ' ' || text[k] == '\t')) ++k;
          if (k >= text.size() || !key_start(text[k])) fail("a table header without a name");
          if (text[k - 1] == '[' && k == i + 2) i += 1;  // skip the second '[' of [[
        }
        if (c != ' ' && c != '\t' && c != '\r') {
          line_start = false;
          if (c != '#') prev = c;
        }
        break;
      case State::comment:
        break;
      case State::basic:
        if (c == '\\') escape(i);  // the escaped character cannot end the string
        else if (c == '"') state = State::normal, prev = '"';
        break;
      case State::literal:
        if (c == '\'') state = State::normal, prev = '\'';
        break;
      case State::ml_basic:
        if (c == '\\') i = line_ending_backslash(i);
        else if (starts(i, "\"\"\"")) state = State::normal, prev = '"', i += 2;
        break;
      case State::ml_literal:
        if (starts(i, "'''")) state = State::normal, prev = '\'', i += 2;
        break;
    }
    i += n;
  }
}

}  // namespace slope
