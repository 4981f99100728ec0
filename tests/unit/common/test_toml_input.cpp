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
