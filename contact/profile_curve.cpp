#include "contact/profile_curve.h"

#include "common/input_error.h"

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace trackbed::contact {
namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

// A profile coordinate, lateral or vertical: real wheel and rail profiles span a few
// centimetres to ~0.15 m (flange included); ±0.5 m keeps every spline term finite.
constexpr double kMaxCoordinate = 0.5;
// Closest spacing of two profile points: 0.1 µm is far below any measured profile's
// resolution and bounds the spline's divided differences.
constexpr double kMinSpacing = 1e-7;

double parseNumber(const std::string& text, const std::string& file, int line, const std::string& column) {
    const std::string t = trim(text);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v))
        throw InputError({file, line, column}, "\"" + t + "\"", "a number in metres");
    if (std::abs(v) > kMaxCoordinate)
        throw InputError({file, line, column}, formatValue(v),
                         "a profile coordinate within ±" + formatValue(kMaxCoordinate) + " m");
    return v;
}

} // namespace

ProfileCurve ProfileCurve::readCsv(const std::string& path, const std::string& valueColumn) {
    std::ifstream in(path);
    if (!in) throw InputError({path, 0, "file"}, path, "a readable profile file");
    std::vector<double> y, v;
    std::string text;
    int line = 0;
    bool header = false;
    int previousLine = 0;
    while (std::getline(in, text)) {
        ++line;
        const std::string t = trim(text);
        if (t.empty() || t[0] == '#') continue;
        const auto comma = t.find(',');
        if (comma == std::string::npos || t.find(',', comma + 1) != std::string::npos)
            throw InputError({path, line, header ? "row" : "header"}, "\"" + t + "\"",
                             header ? "two comma-separated numbers y,value"
                                    : "the header y_m," + valueColumn);
        const std::string a = t.substr(0, comma), b = t.substr(comma + 1);
        if (!header) {
            if (trim(a) != "y_m" || trim(b) != valueColumn)
                throw InputError({path, line, "header"}, "\"" + t + "\"", "y_m," + valueColumn);
            header = true;
            continue;
        }
        const double yi = parseNumber(a, path, line, "y_m");
        const double vi = parseNumber(b, path, line, valueColumn);
        if (!y.empty() && !(yi >= y.back() + kMinSpacing))
            throw InputError({path, line, "y_m"}, formatValue(yi),
                             "a lateral coordinate strictly increasing: at least " +
                                 formatValue(kMinSpacing) + " m greater than " +
                                 formatValue(y.back()) + " on line " + std::to_string(previousLine));
        y.push_back(yi);
        v.push_back(vi);
        previousLine = line;
    }
    if (y.size() < 4)
        throw InputError({path, line, "rows"}, std::to_string(y.size()), "at least 4 profile points");
    return ProfileCurve(std::move(y), std::move(v), path);
}

ProfileCurve::ProfileCurve(std::vector<double> y, std::vector<double> value, std::string name)
    : y_(std::move(y)), v_(std::move(value)), name_(std::move(name)) {
    const std::size_t n = y_.size();
    assert(n >= 4 && v_.size() == n);
    for (std::size_t i = 1; i < n; ++i) assert(y_[i] > y_[i - 1]);
    // Natural cubic spline (M_0 = M_{n−1} = 0): tridiagonal system by the Thomas algorithm
    // (de Boor, A Practical Guide to Splines, ch. IV).
    m_.assign(n, 0.0);
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = y_[i] - y_[i - 1], h1 = y_[i + 1] - y_[i];
        const double a = h0 / 6.0, b = (h0 + h1) / 3.0, cc = h1 / 6.0;
        const double rhs = (v_[i + 1] - v_[i]) / h1 - (v_[i] - v_[i - 1]) / h0;
        const double denom = b - a * c[i - 1];
        c[i] = cc / denom;
        d[i] = (rhs - a * d[i - 1]) / denom;
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
        m_[i] = d[i] - c[i] * m_[i + 1];
        if (i == 1) break;
    }
}

std::size_t ProfileCurve::interval(double y) const {
    // clamp to the end intervals: outside the profile the end cubic is extended
    auto it = std::upper_bound(y_.begin(), y_.end(), y);
    std::size_t i = it == y_.begin() ? 0 : static_cast<std::size_t>(it - y_.begin()) - 1;
    return std::min(i, y_.size() - 2);
}

double ProfileCurve::value(double y) const {
    const std::size_t i = interval(y);
    const double h = y_[i + 1] - y_[i], a = (y_[i + 1] - y) / h, b = (y - y_[i]) / h;
    return a * v_[i] + b * v_[i + 1] + ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * h * h / 6.0;
}

double ProfileCurve::slope(double y) const {
    const std::size_t i = interval(y);
    const double h = y_[i + 1] - y_[i], a = (y_[i + 1] - y) / h, b = (y - y_[i]) / h;
    return (v_[i + 1] - v_[i]) / h + ((1.0 - 3.0 * a * a) * m_[i] + (3.0 * b * b - 1.0) * m_[i + 1]) * h / 6.0;
}

double ProfileCurve::secondDerivative(double y) const {
    const std::size_t i = interval(y);
    const double h = y_[i + 1] - y_[i], a = (y_[i + 1] - y) / h, b = (y - y_[i]) / h;
    return a * m_[i] + b * m_[i + 1];
}

} // namespace trackbed::contact
