// Byte strings that may not be UTF-8: file names from old archives (Latin-1, Shift-JIS) and
// names read from files are carried as raw bytes everywhere; only where text must be
// UTF-8 (JSON, the screen) are they checked, and shown with U+FFFD in place of bad bytes.
#pragma once
#include <string>
#include <string_view>

namespace manimo {

// True when `s` is well-formed UTF-8 (no overlong forms, surrogates or code points past
// U+10FFFF), the rule JSON writers enforce.
bool is_valid_utf8(std::string_view s);

// `s` with every byte that is not part of a well-formed sequence replaced by U+FFFD.
std::string utf8_replacing_invalid(std::string_view s);

// Lower-case hex of the bytes, and back ("" and false for odd length or a non-hex digit).
std::string bytes_to_hex(std::string_view s);
bool bytes_from_hex(std::string_view hex, std::string& out);

}  // namespace manimo
