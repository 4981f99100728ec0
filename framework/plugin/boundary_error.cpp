// The host side of the plugin boundary's error rule: see boundary_error.h.
#include "framework/plugin/boundary_error.h"

#include "common/input_error.h"

#include <stdexcept>

namespace trackbed {

namespace {

// The input error's own text, from its parts when it has them: the host states the file, key,
// value and expectation itself rather than trusting the plugin's formatting of them.
std::string inputMessage(const BoundaryStatus& status) {
    if (!status.inputParts) {
        return status.message;
    }
    int line = 0;
    try {
        line = std::stoi(status.line);
    } catch (const std::exception&) {
        line = 0; // not a number: the line is unknown, the rest still says where
    }
    return InputError(InputLocation{status.file, line, status.key}, status.value, status.expected)
        .what();
}

} // namespace

void throwIfFailed(const BoundaryStatus& status, const std::string& context) {
    switch (status.code) {
    case BoundaryCode::Ok:
        return;
    case BoundaryCode::InputError:
        throw InputError(context + ": " + inputMessage(status));
    case BoundaryCode::NumericalError:
        throw NumericalError(context + ": " + status.message);
    case BoundaryCode::Failure:
        break;
    }
    // Failure, and a code this host does not know (a plugin must not invent one).
    throw std::runtime_error(context + ": " + status.message);
}

} // namespace trackbed
