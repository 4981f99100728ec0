// The shipped vehicle descriptions, and helpers to derive broken variants from one of them.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace trackbed::vehicles::testing {

inline std::vector<std::string> shippedVehicleFiles() {
    const std::string dir = std::string(TRACKBED_SOURCE_DIR) + "/vehicles/";
    return {dir + "wagon-23t.urdf", dir + "wagon-25t.urdf", dir + "wagon-27t.urdf", dir + "wagon-30t.urdf",
            dir + "locomotive-hxd1-like.urdf"};
}

inline std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Replaces the first occurrence of `from` (which must be present) by `to`.
inline std::string replaceFirst(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::logic_error("test fixture: '" + from + "' not found");
    return text.replace(at, from.size(), to);
}

/// Removes the text from the first `begin` to the following `end` (inclusive).
inline std::string removeBlock(std::string text, const std::string& begin, const std::string& end) {
    const auto a = text.find(begin);
    const auto b = text.find(end, a);
    if (a == std::string::npos || b == std::string::npos) throw std::logic_error("test fixture: block not found");
    return text.erase(a, b + end.size() - a);
}

} // namespace trackbed::vehicles::testing
