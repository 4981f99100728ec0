#include "common/toml_input.h"

#include <gtest/gtest.h>

using trackbed::InputError;
using trackbed::Range;
using trackbed::TomlTable;

TEST(TomlInput, ReadsCheckedValues) {
    auto t = TomlTable::parseString("a = 2.5\nb = 3\n[layer]\nE = 1.6e8\n", "test.toml");
    EXPECT_DOUBLE_EQ(t.number("a", Range::positive()), 2.5);
    EXPECT_DOUBLE_EQ(t.number("b"), 3.0); // integers are accepted as numbers
    auto layer = t.table("layer");
    EXPECT_DOUBLE_EQ(layer.number("E", Range::positive()), 1.6e8);
    layer.finish();
    t.finish();
}

TEST(TomlInput, OutOfRangeNamesFileLineKeyAndValue) {
    auto t = TomlTable::parseString("x = 1\n[layer]\nnu = 0.5\n", "track.toml");
    auto layer = t.table("layer");
    try {
        layer.number("nu", Range::halfOpen(0.0, 0.5));
        FAIL() << "nu = 0.5 must be refused";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("track.toml:3"), std::string::npos) << m;
        EXPECT_NE(m.find("layer.nu"), std::string::npos) << m;
        EXPECT_NE(m.find("0.5"), std::string::npos) << m;
        EXPECT_NE(m.find("[0, 0.5)"), std::string::npos) << m;
    }
}

TEST(TomlInput, UnknownKeyIsAnError) {
    auto t = TomlTable::parseString("thickness = 1\nthicknes = 2\n", "f.toml");
    t.number("thickness");
    try {
        t.finish();
        FAIL() << "misspelt key must be refused";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("thicknes"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("f.toml:2"), std::string::npos) << e.what();
    }
}

TEST(TomlInput, MissingKeyAndWrongTypeAndSyntax) {
    auto t = TomlTable::parseString("s = \"text\"\n", "f.toml");
    EXPECT_THROW(t.number("missing"), InputError);
    EXPECT_THROW(t.number("s"), InputError);
    EXPECT_THROW(TomlTable::parseString("a = = 1\n", "bad.toml"), InputError);
    EXPECT_THROW(t.choice("s", {"a", "b"}), InputError);
}

TEST(TomlInput, MalformedUtf8IsRefusedBeforeParsing) {
    // Inputs that made toml11 3.7 read past its buffer (fuzz_irregularity_spec): a Latin-1
    // byte in a quoted key, and a 0xF5 lead byte (above U+10FFFF) in a literal string.
    const char latin1Bytes[] = "'la\xac" "sS'=1\n";
    const char f5Bytes[] = "a ='x\xf5\xad\xad\xad '\n";
    const std::string latin1(latin1Bytes, sizeof latin1Bytes - 1);
    const std::string f5(f5Bytes, sizeof f5Bytes - 1);
    for (const std::string& text : {latin1, f5}) {
        try {
            TomlTable::parseString(text, "bad.toml");
            FAIL() << "malformed UTF-8 must be refused";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("UTF-8"), std::string::npos) << e.what();
        }
    }
    // Well-formed multi-byte text is accepted (σ, an em dash, an emoji).
    auto ok = TomlTable::parseString("# σ — \xf0\x9f\x9a\x82\nkey = \"σzz\"\n", "ok.toml");
    EXPECT_EQ(ok.string("key"), "σzz");
}
