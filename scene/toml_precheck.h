// A lexical check of TOML text before toml++ parses it, so that input toml++ 3.3.0 mishandles
// never reaches it (docs/input_validation.md, "Parser defects worked around"):
//  - the text must be valid UTF-8 (no overlong forms, surrogates or code points above
//    U+10FFFF) without NUL bytes;
//  - no code point on which toml++ 3.3.0's horizontal-whitespace test reaches its "unreachable"
//    branch (undefined behaviour): U+00A1-U+0499, U+2C4E-U+3047 and U+FB26-U+FEFE, but for
//    U+3000; they are refused anywhere, strings and comments included, since the parser tests
//    characters for white space in many places;
//  - characters outside ASCII may stand only inside strings and comments, as TOML 1.0 requires;
//  - a table header `[` or `[[` must be followed by a key (toml++ 3.3.0 asserts in parse_key on
//    `[=` in a debug build);
//  - in a value, every `]` closes an array and every `}` an inline table (toml++ 3.3.0 asserts
//    in parse_value on `N=[}` in a debug build).
// Throws SceneError(file, key, "...: line N") naming the first offence.
#pragma once

#include <string>

namespace slope {

void check_toml_text(const std::string& text, const std::string& file, const std::string& key);

}  // namespace slope
