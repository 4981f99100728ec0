// checkUtf8Text: refuses a text file that is not valid UTF-8 or holds a NUL byte, before a
// parser sees it; every text reader (TOML, URDF) goes through it. TinyXML (the URDF readers'
// parser) trusts the length a UTF-8 lead byte announces and can step over the terminating NUL
// of a truncated sequence and read past the end of the text; a NUL inside the text would make
// it silently ignore the rest. toml11 3.7 reads past its buffer on some invalid sequences in
// quoted keys and overflows on a 0xF5 lead byte; TOML files are UTF-8 without NUL anyway
// (TOML 1.0, "Spec" and "Comment").
#pragma once

#include <string>

namespace trackbed {

/// Throws InputError naming `file`, the line and column (bytes, from 1) of the first byte
/// that is not part of a well-formed UTF-8 sequence (RFC 3629: no overlong forms, no
/// surrogates, nothing above U+10FFFF) or is a NUL, with the byte's value:
/// "FILE:LINE: byte 0xC0 at column 7: expected UTF-8 text (a complete, well-formed sequence)".
void checkUtf8Text(const std::string& text, const std::string& file);

} // namespace trackbed
