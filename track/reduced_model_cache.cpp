// Binary cache of a ReducedModel; see reduced_model_cache.h for the layout.
#include "track/reduced_model_cache.h"

#include "common/fnv1a.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace trackbed::track {

namespace {

constexpr char magic[8] = {'T', 'B', 'R', 'E', 'D', 'M', 'D', 'L'};
// Bump when the payload layout or the meaning of a ReducedModel field changes.
constexpr std::uint32_t formatVersion = 3; // 2: the probes' stress and strain tensors; 3: fields
constexpr size_t hashLength = 16;
constexpr size_t headerSize = sizeof magic + sizeof(std::uint32_t) + hashLength +
                              sizeof(std::uint64_t) + sizeof(std::uint64_t);

class Writer {
public:
    template <class T> void pod(const T& v) {
        buf_.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    void text(const std::string& s) {
        pod<std::uint64_t>(s.size());
        buf_.append(s);
    }
    void matrix(const Eigen::MatrixXd& m) {
        pod<std::int64_t>(m.rows());
        pod<std::int64_t>(m.cols());
        if (m.size() > 0) buf_.append(reinterpret_cast<const char*>(m.data()), sizeof(double) * m.size());
    }
    void vector(const Eigen::VectorXd& v) { matrix(Eigen::MatrixXd(v)); }
    void doubles(const std::vector<double>& v) {
        pod<std::uint64_t>(v.size());
        if (!v.empty()) buf_.append(reinterpret_cast<const char*>(v.data()), sizeof(double) * v.size());
    }
    const std::string& bytes() const { return buf_; }

private:
    std::string buf_;
};

struct Malformed {};

class Reader {
public:
    Reader(const char* data, size_t size) : p_(data), end_(data + size) {}
    template <class T> T pod() {
        T v;
        take(&v, sizeof v);
        return v;
    }
    std::string text() {
        const auto n = pod<std::uint64_t>();
        need(n);
        std::string s(p_, n);
        p_ += n;
        return s;
    }
    Eigen::MatrixXd matrix() {
        const auto r = pod<std::int64_t>(), c = pod<std::int64_t>();
        if (r < 0 || c < 0 || (r > 0 && static_cast<std::uint64_t>(c) > remaining() / 8 / r))
            throw Malformed{};
        Eigen::MatrixXd m(r, c);
        take(m.data(), sizeof(double) * m.size());
        return m;
    }
    Eigen::VectorXd vector() {
        Eigen::MatrixXd m = matrix();
        if (m.cols() != 1 && m.size() != 0) throw Malformed{};
        return Eigen::Map<Eigen::VectorXd>(m.data(), m.size());
    }
    std::vector<double> doubles() {
        const auto n = pod<std::uint64_t>();
        if (n > remaining() / 8) throw Malformed{};
        std::vector<double> v(n);
        take(v.data(), sizeof(double) * n);
        return v;
    }
    bool atEnd() const { return p_ == end_; }

private:
    size_t remaining() const { return static_cast<size_t>(end_ - p_); }
    void need(size_t n) const {
        if (n > remaining()) throw Malformed{};
    }
    void take(void* out, size_t n) {
        need(n);
        if (n == 0) return; // an empty matrix has no storage: memcpy(nullptr, …) is undefined
        std::memcpy(out, p_, n);
        p_ += n;
    }
    const char* p_;
    const char* end_;
};

std::string encode(const ReducedModel& m) {
    Writer w;
    w.vector(m.omegaSquared);
    w.pod<std::int32_t>(m.dynamicCount);
    w.matrix(m.damping);
    w.pod<std::uint8_t>(m.dampingIsDiagonal ? 1 : 0);
    for (const auto& r : m.rails) {
        w.pod(r.y);
        w.pod(r.zTop);
        w.doubles(r.x);
        w.matrix(r.uzRows);
        w.matrix(r.thetaYRows);
    }
    w.pod<std::uint64_t>(m.probes.size());
    for (const auto& p : m.probes) {
        w.pod(p.depth);
        w.pod(p.lateral);
        w.pod(p.x);
        w.text(p.label);
    }
    w.matrix(m.probeStressZZRows);
    w.matrix(m.probeDisplacementZRows);
    w.matrix(m.quasiStaticRailFlexibility);
    w.matrix(m.quasiStaticProbeStressZZ);
    w.matrix(m.quasiStaticProbeDisplacementZ);
    w.matrix(m.probeStressRows);
    w.matrix(m.probeStrainRows);
    w.matrix(m.quasiStaticProbeStress);
    w.matrix(m.quasiStaticProbeStrain);
    const FieldPoints& f = m.fieldPoints;
    w.pod<std::uint64_t>(f.points.size());
    for (const auto& p : f.points)
        for (int c = 0; c < 3; ++c) w.pod<double>(p[c]);
    w.pod<std::uint64_t>(f.quads.size());
    for (size_t q = 0; q < f.quads.size(); ++q) {
        for (int i : f.quads[q]) w.pod<std::int32_t>(i);
        w.pod<std::int32_t>(f.quadLayer[q]);
    }
    w.pod(f.sectionX);
    w.pod<std::uint64_t>(f.layerNames.size());
    for (const std::string& name : f.layerNames) w.text(name);
    for (const Eigen::MatrixXd* rows : {&m.fieldDisplacementRows, &m.fieldStressRows, &m.fieldStressZZRows,
                                        &m.quasiStaticFieldDisplacement, &m.quasiStaticFieldStress,
                                        &m.quasiStaticFieldStressZZ})
        w.matrix(*rows);
    w.text(m.hash);
    w.text(m.method);
    return w.bytes();
}

// Decodes and checks that the sizes agree with each other.
ReducedModel decode(const char* data, size_t size) {
    Reader r(data, size);
    ReducedModel m;
    m.omegaSquared = r.vector();
    m.dynamicCount = r.pod<std::int32_t>();
    m.damping = r.matrix();
    m.dampingIsDiagonal = r.pod<std::uint8_t>() != 0;
    const Eigen::Index n = m.omegaSquared.size();
    if (m.dynamicCount < 0 || m.dynamicCount > n || m.damping.rows() != m.dynamicCount ||
        m.damping.cols() != m.dynamicCount)
        throw Malformed{};
    for (auto& rail : m.rails) {
        rail.y = r.pod<double>();
        rail.zTop = r.pod<double>();
        rail.x = r.doubles();
        rail.uzRows = r.matrix();
        rail.thetaYRows = r.matrix();
        const auto nodes = static_cast<Eigen::Index>(rail.x.size());
        if (nodes < 2 || rail.uzRows.rows() != nodes || rail.thetaYRows.rows() != nodes ||
            rail.uzRows.cols() != n || rail.thetaYRows.cols() != n)
            throw Malformed{};
    }
    const auto probes = r.pod<std::uint64_t>();
    if (probes > size) throw Malformed{};
    m.probes.resize(probes);
    for (auto& p : m.probes) {
        p.depth = r.pod<double>();
        p.lateral = r.pod<double>();
        p.x = r.pod<double>();
        p.label = r.text();
    }
    m.probeStressZZRows = r.matrix();
    m.probeDisplacementZRows = r.matrix();
    m.quasiStaticRailFlexibility = r.matrix();
    m.quasiStaticProbeStressZZ = r.matrix();
    m.quasiStaticProbeDisplacementZ = r.matrix();
    m.probeStressRows = r.matrix();
    m.probeStrainRows = r.matrix();
    m.quasiStaticProbeStress = r.matrix();
    m.quasiStaticProbeStrain = r.matrix();
    FieldPoints& f = m.fieldPoints;
    const auto points = r.pod<std::uint64_t>();
    if (points > size) throw Malformed{};
    f.points.resize(points);
    for (auto& p : f.points)
        for (int c = 0; c < 3; ++c) p[c] = r.pod<double>();
    const auto quads = r.pod<std::uint64_t>();
    if (quads > size) throw Malformed{};
    f.quads.resize(quads);
    f.quadLayer.resize(quads);
    for (size_t q = 0; q < quads; ++q) {
        for (int& i : f.quads[q]) {
            i = r.pod<std::int32_t>();
            if (i < 0 || static_cast<std::uint64_t>(i) >= points) throw Malformed{};
        }
        f.quadLayer[q] = r.pod<std::int32_t>();
    }
    f.sectionX = r.pod<double>();
    const auto layers = r.pod<std::uint64_t>();
    if (layers > size) throw Malformed{};
    for (std::uint64_t l = 0; l < layers; ++l) f.layerNames.push_back(r.text());
    for (Eigen::MatrixXd* rows : {&m.fieldDisplacementRows, &m.fieldStressRows, &m.fieldStressZZRows,
                                  &m.quasiStaticFieldDisplacement, &m.quasiStaticFieldStress,
                                  &m.quasiStaticFieldStressZZ})
        *rows = r.matrix();
    m.hash = r.text();
    m.method = r.text();
    const auto P = static_cast<Eigen::Index>(probes);
    const Eigen::Index d = m.railDofCount();
    if (!r.atEnd() || m.probeStressZZRows.rows() != P || m.probeStressZZRows.cols() != n ||
        m.probeDisplacementZRows.rows() != P || m.probeDisplacementZRows.cols() != n ||
        m.quasiStaticRailFlexibility.rows() != d || m.quasiStaticRailFlexibility.cols() != d ||
        m.quasiStaticProbeStressZZ.rows() != P || m.quasiStaticProbeDisplacementZ.rows() != P ||
        m.quasiStaticProbeStressZZ.cols() != d || m.quasiStaticProbeDisplacementZ.cols() != d)
        throw Malformed{};
    for (const Eigen::MatrixXd* rows : {&m.probeStressRows, &m.probeStrainRows})
        if (rows->rows() != 6 * P || rows->cols() != n) throw Malformed{};
    for (const Eigen::MatrixXd* qs : {&m.quasiStaticProbeStress, &m.quasiStaticProbeStrain})
        if (qs->rows() != 6 * P || qs->cols() != d) throw Malformed{};
    // Field rows: none, or 3, 6 and 1 rows per point over the dynamic coordinates, and as many
    // over the rail DOFs (the quasi-static part).
    const auto F = static_cast<Eigen::Index>(points);
    const auto fieldShape = [F](const Eigen::MatrixXd& a, Eigen::Index perPoint, Eigen::Index cols) {
        return F == 0 ? a.size() == 0 : a.rows() == perPoint * F && a.cols() == cols;
    };
    const Eigen::Index nd = m.dynamicCount;
    if (!fieldShape(m.fieldDisplacementRows, 3, nd) || !fieldShape(m.fieldStressRows, 6, nd) ||
        !fieldShape(m.fieldStressZZRows, 1, nd) || !fieldShape(m.quasiStaticFieldDisplacement, 3, d) ||
        !fieldShape(m.quasiStaticFieldStress, 6, d) || !fieldShape(m.quasiStaticFieldStressZZ, 1, d))
        throw Malformed{};
    return m;
}

} // namespace

const char* describe(CacheMiss miss) {
    switch (miss) {
    case CacheMiss::none: return "used";
    case CacheMiss::missing: return "no cached file";
    case CacheMiss::unreadable: return "cached file unreadable";
    case CacheMiss::badMagic: return "not a reduced-model file";
    case CacheMiss::otherVersion: return "written by another format version";
    case CacheMiss::otherHash: return "cached model is of another track or settings";
    case CacheMiss::truncated: return "cached file truncated";
    case CacheMiss::badChecksum: return "cached file corrupted (checksum)";
    case CacheMiss::malformed: return "cached file inconsistent";
    }
    return "unknown";
}

std::string reducedModelCachePath(const std::string& directory, const std::string& hash) {
    return directory + "/reduced-" + hash + ".bin";
}

void saveReducedModel(const ReducedModel& model, const std::string& path) {
    if (model.hash.size() != hashLength)
        throw std::runtime_error("saveReducedModel: hash '" + model.hash + "' is not " +
                                 std::to_string(hashLength) + " hex digits");
    const std::string payload = encode(model);
    std::string header(magic, sizeof magic);
    const std::uint32_t version = formatVersion;
    header.append(reinterpret_cast<const char*>(&version), sizeof version);
    header.append(model.hash);
    const std::uint64_t size = payload.size();
    const std::uint64_t sum = fnv1a64(payload);
    header.append(reinterpret_cast<const char*>(&size), sizeof size);
    header.append(reinterpret_cast<const char*>(&sum), sizeof sum);

    const std::string temporary = path + ".tmp." + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out.write(header.data(), static_cast<std::streamsize>(header.size()));
        out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
        out.flush();
        if (!out) {
            std::remove(temporary.c_str());
            throw std::runtime_error("saveReducedModel: cannot write " + temporary);
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::remove(temporary.c_str());
        throw std::runtime_error("saveReducedModel: cannot rename " + temporary + " to " + path);
    }
}

std::optional<ReducedModel> loadReducedModel(const std::string& path,
                                             const std::string& expectedHash, CacheMiss* why) {
    auto miss = [why](CacheMiss m) -> std::optional<ReducedModel> {
        if (why) *why = m;
        return std::nullopt;
    };
    std::ifstream in(path, std::ios::binary);
    if (!in) return miss(CacheMiss::missing);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) return miss(CacheMiss::unreadable);
    if (bytes.size() < sizeof magic) return miss(CacheMiss::truncated);
    if (std::memcmp(bytes.data(), magic, sizeof magic) != 0) return miss(CacheMiss::badMagic);
    if (bytes.size() < headerSize) return miss(CacheMiss::truncated);
    size_t at = sizeof magic;
    std::uint32_t version;
    std::memcpy(&version, bytes.data() + at, sizeof version);
    at += sizeof version;
    if (version != formatVersion) return miss(CacheMiss::otherVersion);
    if (bytes.compare(at, hashLength, expectedHash) != 0 || expectedHash.size() != hashLength)
        return miss(CacheMiss::otherHash);
    at += hashLength;
    std::uint64_t size, sum;
    std::memcpy(&size, bytes.data() + at, sizeof size);
    at += sizeof size;
    std::memcpy(&sum, bytes.data() + at, sizeof sum);
    at += sizeof sum;
    if (bytes.size() - headerSize < size) return miss(CacheMiss::truncated);
    if (bytes.size() - headerSize > size) return miss(CacheMiss::malformed);
    if (fnv1a64(std::string_view(bytes).substr(headerSize, size)) != sum)
        return miss(CacheMiss::badChecksum);
    try {
        ReducedModel model = decode(bytes.data() + headerSize, size);
        if (model.hash != expectedHash) return miss(CacheMiss::otherHash);
        if (why) *why = CacheMiss::none;
        return model;
    } catch (const Malformed&) {
        return miss(CacheMiss::malformed);
    }
}

} // namespace trackbed::track
