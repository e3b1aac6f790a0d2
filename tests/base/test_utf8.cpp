// UTF-8 checks and the replacement used wherever bytes become JSON or screen text.
#include <doctest/doctest.h>

#include "core/base/utf8.h"

using namespace manimo;

TEST_CASE("well-formed UTF-8 is recognised, malformed forms are not") {
  CHECK(is_valid_utf8(""));
  CHECK(is_valid_utf8("walk_001"));
  CHECK(is_valid_utf8("caf\xC3\xA9"));               // é
  CHECK(is_valid_utf8("\xE6\xAD\xA9\xE3\x81\x8F"));  // 歩く
  CHECK(is_valid_utf8("\xF0\x9F\x98\x80"));          // U+1F600
  CHECK_FALSE(is_valid_utf8("caf\xE9"));             // Latin-1 é
  CHECK_FALSE(is_valid_utf8("\x82\xA0"));            // Shift-JIS あ
  CHECK_FALSE(is_valid_utf8("\xC0\xAF"));            // overlong '/'
  CHECK_FALSE(is_valid_utf8("\xED\xA0\x80"));        // a surrogate
  CHECK_FALSE(is_valid_utf8("\xF4\x90\x80\x80"));    // past U+10FFFF
  CHECK_FALSE(is_valid_utf8("\xE6\xAD"));            // cut short
}

TEST_CASE("invalid bytes become U+FFFD, valid text is kept") {
  CHECK(utf8_replacing_invalid("caf\xE9.bvh") == "caf\xEF\xBF\xBD.bvh");
  CHECK(utf8_replacing_invalid("caf\xC3\xA9") == "caf\xC3\xA9");
  CHECK(utf8_replacing_invalid("\xE6\xAD") == "\xEF\xBF\xBD\xEF\xBF\xBD");
  CHECK(is_valid_utf8(utf8_replacing_invalid("\xFF\xFE\x80 \xC0")));
}

TEST_CASE("hex keeps any bytes and reads back") {
  const std::string bytes("a\xE9\x00\xFF", 4);
  CHECK(bytes_to_hex(bytes) == "61e900ff");
  std::string back;
  REQUIRE(bytes_from_hex("61e900ff", back));
  CHECK(back == bytes);
  CHECK_FALSE(bytes_from_hex("6", back));
  CHECK_FALSE(bytes_from_hex("zz", back));
}
