// UTF-8 well-formedness check; see text_encoding.h.
#include "common/text_encoding.h"

#include "common/input_error.h"

#include <cstdio>

namespace trackbed {

namespace {

// Length of the well-formed sequence starting at s[i], or 0. The byte ranges are RFC 3629's
// Table 3-7 (as in the Unicode Standard, §3.9 "Well-Formed UTF-8 Byte Sequences").
size_t sequenceLength(const std::string& s, size_t i) {
    const auto at = [&](size_t k) -> int {
        return k < s.size() ? static_cast<unsigned char>(s[k]) : -1;
    };
    const auto in = [](int b, int lo, int hi) { return b >= lo && b <= hi; };
    const int b0 = at(i);
    if (b0 < 0x80) return 1;
    const int b1 = at(i + 1), b2 = at(i + 2), b3 = at(i + 3);
    if (in(b0, 0xC2, 0xDF)) return in(b1, 0x80, 0xBF) ? 2 : 0;
    if (b0 == 0xE0) return in(b1, 0xA0, 0xBF) && in(b2, 0x80, 0xBF) ? 3 : 0;
    if (in(b0, 0xE1, 0xEC) || in(b0, 0xEE, 0xEF))
        return in(b1, 0x80, 0xBF) && in(b2, 0x80, 0xBF) ? 3 : 0;
    if (b0 == 0xED) return in(b1, 0x80, 0x9F) && in(b2, 0x80, 0xBF) ? 3 : 0;
    if (b0 == 0xF0) return in(b1, 0x90, 0xBF) && in(b2, 0x80, 0xBF) && in(b3, 0x80, 0xBF) ? 4 : 0;
    if (in(b0, 0xF1, 0xF3))
        return in(b1, 0x80, 0xBF) && in(b2, 0x80, 0xBF) && in(b3, 0x80, 0xBF) ? 4 : 0;
    if (b0 == 0xF4) return in(b1, 0x80, 0x8F) && in(b2, 0x80, 0xBF) && in(b3, 0x80, 0xBF) ? 4 : 0;
    return 0;
}

} // namespace

void checkUtf8Text(const std::string& text, const std::string& file) {
    int line = 1;
    size_t lineStart = 0;
    for (size_t i = 0; i < text.size();) {
        const size_t n = text[i] == '\0' ? 0 : sequenceLength(text, i);
        if (n == 0) {
            char byte[8];
            std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[i]));
            throw InputError(InputLocation{file, line, ""},
                             std::string("byte ") + byte + " at column " +
                                 std::to_string(i - lineStart + 1),
                             text[i] == '\0' ? "UTF-8 text without NUL bytes"
                                             : "UTF-8 text (a complete, well-formed sequence)");
        }
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
        i += n;
    }
}

} // namespace trackbed
