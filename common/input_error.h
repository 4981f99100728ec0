// InputError: the one exception type for bad user input (description files, parameter
// files, command line). The `trackbed` command turns it into one message and exit code 2.
// Internal invariants use assert(); numerical trouble uses NumericalError.
#pragma once

#include <stdexcept>
#include <string>

namespace trackbed {

/// Where a bad value was found: a file (or "command line"), a line (0 if unknown) and a key.
struct InputLocation {
    std::string file;
    int line = 0;
    std::string key;
};

/// Bad user input. what() reads "FILE:LINE: KEY = VALUE: expected EXPECTED".
class InputError : public std::runtime_error {
public:
    InputError(const InputLocation& where, const std::string& value, const std::string& expected);
    /// A message that is already complete (used for parse errors from a library).
    explicit InputError(const std::string& fullMessage);

    /// The parts it was made from, so the plugin boundary can pass them on as plain strings
    /// (framework/api/boundary_status.h); empty when made from a complete message.
    bool hasParts() const { return hasParts_; }
    const InputLocation& where() const { return where_; }
    const std::string& value() const { return value_; }
    const std::string& expected() const { return expected_; }

private:
    InputLocation where_;
    std::string value_;
    std::string expected_;
    bool hasParts_ = false;
};

/// A numerical fault during a run (NaN, failed factorisation, lost contact for too long…).
class NumericalError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Formats a number the way messages quote values (shortest round-trip form).
std::string formatValue(double value);

} // namespace trackbed
