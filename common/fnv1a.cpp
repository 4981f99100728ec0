// FNV-1a 64; see fnv1a.h.
#include "common/fnv1a.h"

#include <cstdio>
#include <fstream>
#include <vector>

namespace trackbed {

Fnv1a64& Fnv1a64::add(const void* data, std::size_t size) {
    const auto* byte = static_cast<const unsigned char*>(data);
    // FNV-1a (as opposed to FNV-1): XOR the octet in first, then multiply modulo 2^64.
    for (std::size_t i = 0; i < size; ++i) {
        state_ ^= byte[i];
        state_ *= prime;
    }
    return *this;
}

std::string Fnv1a64::hex() const { return hex16(state_); }

std::uint64_t fnv1a64(std::string_view bytes) { return Fnv1a64().add(bytes).value(); }

std::string hex16(std::uint64_t value) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
    return text;
}

std::optional<std::string> fileFnv1a64Hex(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    Fnv1a64 h;
    // Blocks keep memory flat for files of any size (track and vehicle files are kilobytes,
    // but nothing stops a user from naming a large one).
    std::vector<char> block(1 << 16);
    while (in) {
        in.read(block.data(), static_cast<std::streamsize>(block.size()));
        h.add(block.data(), static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) return std::nullopt;
    return h.hex();
}

} // namespace trackbed
