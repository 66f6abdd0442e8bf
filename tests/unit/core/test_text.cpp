// UTF-8 validity and escaping of text from input files (src/core/text.hpp).
#include <catch2/catch.hpp>

#include <string>

#include "core/errors.hpp"
#include "core/text.hpp"

using hygear::invalid_utf8_at;
using hygear::printable;

TEST_CASE("valid UTF-8 is recognised, the first bad byte is located", "[core][text]") {
  const auto npos = std::string::npos;
  CHECK(invalid_utf8_at("") == npos);
  CHECK(invalid_utf8_at("planet1 \xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80") == npos);  // é € 😀
  CHECK(invalid_utf8_at("ab\xff") == 2);
  CHECK(invalid_utf8_at("a\xc3") == 1);             // truncated
  CHECK(invalid_utf8_at("\xc0\xaf") == 0);          // overlong '/'
  CHECK(invalid_utf8_at("\xe0\x80\xaf") == 0);      // overlong, 3 bytes
  CHECK(invalid_utf8_at("x\xed\xa0\x80") == 1);     // surrogate U+D800
  CHECK(invalid_utf8_at("\xf4\x90\x80\x80") == 0);  // above U+10FFFF
  CHECK(invalid_utf8_at("\xe2\x82\x28") == 0);      // bad continuation
}

TEST_CASE("printable escapes control characters and bad bytes, keeps UTF-8", "[core][text]") {
  CHECK(printable("sun-planet1") == "sun-planet1");
  CHECK(printable("\xc3\xa9t\xc3\xa9") == "\xc3\xa9t\xc3\xa9");
  CHECK(printable("a\nb\tc\rd") == "a\\nb\\tc\\rd");
  CHECK(printable(std::string("bell\x07 nul\0 del\x7f", 15)) == "bell\\x07 nul\\x00 del\\x7F");
  CHECK(printable("next line \xc2\x85") == "next line \\u0085");
  CHECK(printable("bad \xff\xc3") == "bad \\xFF\\xC3");
}

TEST_CASE("input errors show names and values escaped", "[core][text]") {
  const hygear::InputError e("case.yaml", 3, "bodies.a\x07.name", "got 'a\x07\xff'");
  CHECK(std::string(e.what()) == "case.yaml:3: key 'bodies.a\\x07.name': got 'a\\x07\\xFF'");
}
