// FNV-1a, 64 bit (G. Fowler, L. C. Noll, K.-P. Vo, D. Eastlake, T. Hansen, "The FNV
// Non-Cryptographic Hash Algorithm", IETF draft-eastlake-fnv, published as RFC 9923:
// offset basis 14695981039346656037 = 0xcbf29ce484222325, prime 2^40 + 2^8 + 0xb3 =
// 1099511628211).
// trackbed's one implementation: cache keys, cache checksums, the input fingerprints of a
// finished case, hash-map keys. A change detector, not a cryptographic hash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace trackbed {

/// Incremental FNV-1a 64 over bytes: feeding a text in pieces gives the same value as
/// feeding it whole.
class Fnv1a64 {
public:
    static constexpr std::uint64_t offsetBasis = 14695981039346656037ull;
    static constexpr std::uint64_t prime = 1099511628211ull;

    Fnv1a64& add(const void* data, std::size_t size);
    Fnv1a64& add(std::string_view bytes) { return add(bytes.data(), bytes.size()); }

    std::uint64_t value() const { return state_; }
    /// The value as 16 lower-case hex digits, most significant first.
    std::string hex() const;

private:
    std::uint64_t state_ = offsetBasis;
};

/// FNV-1a 64 of `bytes`.
std::uint64_t fnv1a64(std::string_view bytes);

/// 16 lower-case hex digits of `value`, most significant first.
std::string hex16(std::uint64_t value);

/// FNV-1a 64 of a file's bytes as 16 hex digits; nullopt if the file cannot be read.
std::optional<std::string> fileFnv1a64Hex(const std::string& path);

} // namespace trackbed
