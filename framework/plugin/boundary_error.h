// The host side of the plugin boundary's error rule: a BoundaryStatus that a port returned
// (framework/api/boundary_status.h) becomes the host's own exception, naming the plugin.
#pragma once

#include "framework/api/boundary_status.h"

#include <string>

namespace trackbed {

/// Does nothing when `status` is ok. Otherwise throws, with the message
/// "CONTEXT: MESSAGE" (CONTEXT names the implementation, its plugin and the call, e.g.
/// "scenario 'x' of plugin 'p' (/path/libtrackbed_p.so), in cases()"):
///   input error     → InputError (exit code 2); when the status carries the parts, MESSAGE is
///                     composed from them as InputError composes it ("FILE:LINE: KEY = VALUE:
///                     expected EXPECTED"), else it is the plugin's message;
///   numerical error → NumericalError;
///   failure         → std::runtime_error.
void throwIfFailed(const BoundaryStatus& status, const std::string& context);

} // namespace trackbed
