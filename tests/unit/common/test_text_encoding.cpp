// The one UTF-8 check (common/text_encoding.h): RFC 3629's well-formed sequences are accepted
// up to their boundaries, everything else is refused with one message format, which the TOML
// reader gives too.
#include "common/text_encoding.h"

#include "common/input_error.h"
#include "common/toml_input.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using trackbed::checkUtf8Text;
using trackbed::InputError;

std::string refusal(const std::string& text, const std::string& file = "t.txt") {
    try {
        checkUtf8Text(text, file);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// The ends of the well-formed ranges of RFC 3629 §4 (Unicode §3.9, Table 3-7): U+007F,
// U+0080, U+07FF, U+0800, U+D7FF, U+E000, U+FFFF, U+10000, U+10FFFF.
TEST(Utf8Check, AcceptsEveryBoundaryOfTheWellFormedRanges) {
    const std::string text = "\x7f \xc2\x80 \xdf\xbf \xe0\xa0\x80 \xed\x9f\xbf \xee\x80\x80 "
                             "\xef\xbf\xbf \xf0\x90\x80\x80 \xf4\x8f\xbf\xbf\n";
    EXPECT_EQ(refusal(text), "");
}

TEST(Utf8Check, RefusesIllFormedSequences) {
    struct Case {
        const char* bytes;
        const char* first;
    };
    const Case cases[] = {
        {"\x80", "0x80"},             // continuation byte without a lead
        {"\xc0\xaf", "0xC0"},         // overlong '/'
        {"\xc1\xbf", "0xC1"},         // overlong
        {"\xe0\x9f\xbf", "0xE0"},     // overlong three-byte form
        {"\xed\xa0\x80", "0xED"},     // surrogate U+D800
        {"\xf0\x8f\xbf\xbf", "0xF0"}, // overlong four-byte form
        {"\xf4\x90\x80\x80", "0xF4"}, // above U+10FFFF
        {"\xf5\x80\x80\x80", "0xF5"}, // lead byte above U+10FFFF (toml11 overflowed on it)
        {"\xff", "0xFF"},
        {"\xe2\x82", "0xE2"},         // truncated at the end of the text
    };
    for (const Case& c : cases) {
        const std::string m = refusal(std::string("ok ") + c.bytes);
        EXPECT_NE(m.find(std::string("byte ") + c.first + " at column 4"), std::string::npos) << m;
        EXPECT_NE(m.find("expected UTF-8 text"), std::string::npos) << m;
    }
}

TEST(Utf8Check, MessageNamesFileLineAndByteColumn) {
    // Line 3; column counts bytes: "σ" is two bytes, so the bad byte is at column 4.
    EXPECT_EQ(refusal("a\nb\n\xcf\x83x\xc0y", "f.urdf"),
              "f.urdf:3: byte 0xC0 at column 4: expected UTF-8 text (a complete, well-formed "
              "sequence)");
    EXPECT_EQ(refusal(std::string("ab\0", 3), "f.urdf"),
              "f.urdf:1: byte 0x00 at column 3: expected UTF-8 text without NUL bytes");
}

TEST(Utf8Check, TomlReaderGivesTheSameMessage) {
    const std::string text = "a = 1\n# caf\xe9\n";
    try {
        trackbed::TomlTable::parseString(text, "latin1.toml");
        FAIL() << "Latin-1 text must be refused";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), refusal(text, "latin1.toml"));
        EXPECT_EQ(std::string(e.what()).rfind("latin1.toml:2: byte 0xE9 at column 6", 0), 0u)
            << e.what();
    }
}

} // namespace
