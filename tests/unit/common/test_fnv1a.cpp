// FNV-1a 64 against the published test vectors, incremental use, the hex form and files.
#include "common/fnv1a.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

using trackbed::fnv1a64;

// The 64-bit FNV-1a vectors of draft-eastlake-fnv (RFC 9923), test program: the strings
// "", "a", "foobar" without and with their terminating NUL byte.
TEST(Fnv1a64, MatchesThePublishedTestVectors) {
    EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
    EXPECT_EQ(fnv1a64(std::string("\0", 1)), 0xaf63bd4c8601b7dfull);
    EXPECT_EQ(fnv1a64(std::string("a\0", 2)), 0x089be207b544f1e4ull);
    EXPECT_EQ(fnv1a64(std::string("foobar\0", 7)), 0x34531ca7168b8f38ull);
}

// The empty input hashes to the offset basis; the truncated basis 1469598103934665603 (one
// digit short) is not it.
TEST(Fnv1a64, OffsetBasisIsTheStandardOne) {
    EXPECT_EQ(trackbed::Fnv1a64::offsetBasis, 0xcbf29ce484222325ull);
    EXPECT_NE(trackbed::Fnv1a64::offsetBasis, 1469598103934665603ull);
    EXPECT_EQ(trackbed::Fnv1a64::prime, (1ull << 40) + (1ull << 8) + 0xb3);
}

TEST(Fnv1a64, PiecesGiveTheSameValueAsTheWhole) {
    trackbed::Fnv1a64 h;
    h.add("foo").add("").add("bar");
    EXPECT_EQ(h.value(), fnv1a64("foobar"));
    EXPECT_EQ(h.hex(), "85944171f73967e8");
}

TEST(Fnv1a64, HexIsSixteenDigitsWithLeadingZeros) {
    EXPECT_EQ(trackbed::hex16(0x2a), "000000000000002a");
    EXPECT_EQ(trackbed::hex16(0x089be207b544f1e4ull), "089be207b544f1e4");
}

TEST(Fnv1a64, FileValueIsTheValueOfItsBytes) {
    const std::string path = std::string(TRACKBED_BINARY_DIR) + "/fnv1a-test-" +
                             std::to_string(::getpid()) + ".bin";
    // Larger than the reader's 64 KiB block, with NUL bytes, so block joins are exercised.
    std::string bytes;
    for (int i = 0; i < 200000; ++i) bytes.push_back(static_cast<char>((i * 7) % 251));
    std::ofstream(path, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    const auto value = trackbed::fileFnv1a64Hex(path);
    std::remove(path.c_str());
    ASSERT_TRUE(value.has_value());
    EXPECT_EQ(*value, trackbed::hex16(fnv1a64(bytes)));
    EXPECT_FALSE(trackbed::fileFnv1a64Hex(path + ".absent").has_value());
}

} // namespace
