#include "framework/run/vtk_field_series.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace trackbed {

namespace {

const char* byteOrder() {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 1 ? "LittleEndian" : "BigEndian";
}

// Base64 (RFC 4648 §4, with padding) of `bytes`.
void appendBase64(std::string& out, const std::string& bytes) {
    static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    const size_t n = bytes.size();
    out.reserve(out.size() + 4 * ((n + 2) / 3));
    size_t i = 0;
    for (; i + 2 < n; i += 3) {
        const std::uint32_t v = (b[i] << 16) | (b[i + 1] << 8) | b[i + 2];
        out += digits[v >> 18];
        out += digits[(v >> 12) & 63];
        out += digits[(v >> 6) & 63];
        out += digits[v & 63];
    }
    if (i < n) {
        const std::uint32_t v = (b[i] << 16) | (i + 1 < n ? b[i + 1] << 8 : 0);
        out += digits[v >> 18];
        out += digits[(v >> 12) & 63];
        out += i + 1 < n ? digits[(v >> 6) & 63] : '=';
        out += '=';
    }
}

// One binary DataArray: base64 of the UInt32 byte count, then the values.
template <class T>
void appendArray(std::string& xml, const char* type, const std::string& name, int components,
                 const std::vector<T>& values, const char* const* componentNames = nullptr) {
    xml += "<DataArray type=\"";
    xml += type;
    xml += "\" Name=\"" + name + "\" NumberOfComponents=\"" + std::to_string(components) +
           "\" NumberOfTuples=\"" + std::to_string(values.size() / components) + "\"";
    for (int c = 0; componentNames && c < components; ++c)
        xml += " ComponentName" + std::to_string(c) + "=\"" + componentNames[c] + "\"";
    xml += " format=\"binary\">\n";
    const std::uint64_t size = sizeof(T) * values.size();
    if (size > UINT32_MAX) throw std::runtime_error("field array " + name + " exceeds 4 GB");
    const std::uint32_t header = static_cast<std::uint32_t>(size);
    std::string bytes(reinterpret_cast<const char*>(&header), sizeof header);
    bytes.append(reinterpret_cast<const char*>(values.data()), size);
    appendBase64(xml, bytes);
    xml += "\n</DataArray>\n";
}

std::vector<float> singlePrecision(const std::vector<double>& v) { return {v.begin(), v.end()}; }

// What the file holds, for a reader of the XML: an XML comment (which may not hold "--").
std::string headerComment(const FieldGeometry& g) {
    std::string text = "trackbed fields: " + g.description +
                       "; track frame (x along the track, y left, z up, z = 0 the top of the bedding "
                       "surface), m; displacement up positive, stress Pa compression positive";
    for (size_t at; (at = text.find("--")) != std::string::npos;) text.replace(at, 2, "- ");
    return "<!-- " + text + " -->\n";
}

} // namespace

std::size_t writeFieldVtu(const std::string& path, const FieldGeometry& g, const FieldSample& s) {
    const size_t np = g.points.size(), nc = g.quads.size();
    std::string xml = "<?xml version=\"1.0\"?>\n" + headerComment(g) +
                      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"";
    xml += byteOrder();
    xml += "\" header_type=\"UInt32\">\n<UnstructuredGrid>\n<FieldData>\n";
    appendArray(xml, "Float64", "TimeValue", 1, std::vector<double>{s.time});
    xml += "</FieldData>\n<Piece NumberOfPoints=\"" + std::to_string(np) + "\" NumberOfCells=\"" +
           std::to_string(nc) + "\">\n<Points>\n";
    std::vector<float> xyz;
    xyz.reserve(3 * np);
    for (const auto& p : g.points) xyz.insert(xyz.end(), p.begin(), p.end());
    appendArray(xml, "Float32", "Points", 3, xyz);
    xml += "</Points>\n<Cells>\n";
    std::vector<std::int32_t> connectivity, offsets;
    for (const auto& q : g.quads) {
        connectivity.insert(connectivity.end(), q.begin(), q.end());
        offsets.push_back(static_cast<std::int32_t>(connectivity.size()));
    }
    appendArray(xml, "Int32", "connectivity", 1, connectivity);
    appendArray(xml, "Int32", "offsets", 1, offsets);
    appendArray(xml, "UInt8", "types", 1, std::vector<std::uint8_t>(nc, 9)); // VTK_QUAD
    xml += "</Cells>\n<CellData Scalars=\"layer\">\n";
    appendArray(xml, "Int32", "layer", 1, std::vector<std::int32_t>(g.quadLayer.begin(), g.quadLayer.end()));
    xml += "</CellData>\n<PointData Scalars=\"sigma_zz_Pa\" Vectors=\"displacement_m\">\n";
    static const char* const voigt[] = {"xx", "yy", "zz", "yz", "xz", "xy"};
    const struct {
        const std::vector<double>& values;
        const char* name;
        int components;
    } arrays[] = {{s.displacement, "displacement_m", 3}, {s.velocity, "velocity_m_s", 3},
                  {s.acceleration, "acceleration_m_s2", 3}, {s.stress, "stress_Pa", 6},
                  {s.sigmaZZ, "sigma_zz_Pa", 1}};
    for (const auto& a : arrays) {
        if (a.values.empty()) continue;
        if (a.values.size() != np * a.components)
            throw std::logic_error(std::string("field ") + a.name + ": " + std::to_string(a.values.size()) +
                                   " values for " + std::to_string(np) + " points");
        appendArray(xml, "Float32", a.name, a.components, singlePrecision(a.values),
                    a.components == 6 ? voigt : nullptr);
    }
    xml += "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(xml.data(), static_cast<std::streamsize>(xml.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path);
    return xml.size();
}

VtkFieldSeries::VtkFieldSeries(const std::string& folder, FieldGeometry geometry)
    : folder_(folder), geometry_(std::move(geometry)) {
    fs::create_directories(fs::path(folder_) / "fields");
}

void VtkFieldSeries::write(const FieldSample& sample) {
    char name[40];
    std::snprintf(name, sizeof name, "fields/field_%05zu.vtu", times_.size() + 1);
    bytes_ += writeFieldVtu((fs::path(folder_) / name).string(), geometry_, sample);
    times_.emplace_back(sample.time, name);
}

void VtkFieldSeries::finish() {
    const std::string path = (fs::path(folder_) / "fields.pvd").string();
    std::ofstream out(path, std::ios::trunc);
    out << "<?xml version=\"1.0\"?>\n" << headerComment(geometry_)
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\""
        << byteOrder() << "\">\n<Collection>\n";
    char time[32];
    for (const auto& [t, file] : times_) {
        std::snprintf(time, sizeof time, "%.12g", t);
        out << "<DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
    }
    out << "</Collection>\n</VTKFile>\n";
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path);
}

} // namespace trackbed
