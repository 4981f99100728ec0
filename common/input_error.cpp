#include "common/input_error.h"

#include <cstdio>
#include <sstream>

namespace trackbed {

namespace {
std::string composeMessage(const InputLocation& where, const std::string& value,
                           const std::string& expected) {
    std::ostringstream out;
    out << (where.file.empty() ? std::string("input") : where.file);
    if (where.line > 0) out << ':' << where.line;
    out << ": ";
    if (!where.key.empty()) out << where.key << " = ";
    out << value << ": expected " << expected;
    return out.str();
}
} // namespace

InputError::InputError(const InputLocation& where, const std::string& value,
                       const std::string& expected)
    : std::runtime_error(composeMessage(where, value, expected)), where_(where), value_(value),
      expected_(expected), hasParts_(true) {}

InputError::InputError(const std::string& fullMessage) : std::runtime_error(fullMessage) {}

std::string formatValue(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", value);
    return buffer;
}

} // namespace trackbed
