// A wheel or rail profile read from a CSV data file (contact/profiles/*.csv), held as a
// natural cubic spline so that slope and curvature are continuous.
//
// File format: lines starting with '#' are comments (the source of the geometry goes
// there); the first other line names the two columns; then one "y,value" pair per line,
// metres, with y strictly increasing. Wheel files: y_m (lateral from the tape circle, +
// towards the field side), dr_m (radius minus the tape-circle radius). Rail files: y_m
// (lateral from the head centre line, + towards the field side), z_m (height relative to
// the crown). These are profile-local coordinates; contact_geometry.h places them in the
// track frame.
#pragma once

#include <string>
#include <vector>

namespace trackbed::contact {

class ProfileCurve {
public:
    /// Reads a profile file. `valueColumn` is the expected second column name ("dr_m" or
    /// "z_m"). Throws InputError naming the file and line for: a missing file, a wrong
    /// header, a malformed number, a non-monotonic y, fewer than 4 points.
    static ProfileCurve readCsv(const std::string& path, const std::string& valueColumn);
    /// From points (y strictly increasing, >= 4 points; asserted).
    ProfileCurve(std::vector<double> y, std::vector<double> value, std::string name);

    double value(double y) const;
    double slope(double y) const;
    double secondDerivative(double y) const;
    double yMin() const { return y_.front(); }
    double yMax() const { return y_.back(); }
    const std::string& name() const { return name_; }
    /// Profile points as read.
    const std::vector<double>& points() const { return y_; }

private:
    std::size_t interval(double y) const;
    std::vector<double> y_, v_, m_; ///< m_: spline second derivatives at the knots
    std::string name_;
};

} // namespace trackbed::contact
