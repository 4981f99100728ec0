// The one top-level handler every program of trackbed runs its main() through, so that no
// program ends by an uncaught exception (std::terminate, signal 6): bad input (InputError)
// is one line on stderr and exit code 2; anything else thrown is one line and exit code 1.
#pragma once

#include <functional>

namespace trackbed {

/// Returns body()'s exit code, or 2 after printing "PROGRAM: MESSAGE" for an InputError, or
/// 1 after printing "PROGRAM: error: MESSAGE" for any other exception.
int runEntryPoint(const char* program, const std::function<int()>& body);

} // namespace trackbed
