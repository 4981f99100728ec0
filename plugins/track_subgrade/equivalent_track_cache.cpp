#include "plugins/track_subgrade/equivalent_track_cache.h"

#include "common/fnv1a.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace trackbed::track_subgrade {

namespace {

const char* const kMagic = "trackbed equivalent track 1";

void writeVector(std::ostream& out, const char* name, const std::vector<double>& v) {
    out << name << ' ' << v.size();
    for (double x : v) out << ' ' << x;
    out << '\n';
}

bool readVector(std::istream& in, const char* name, std::vector<double>& v) {
    std::string n;
    size_t count = 0;
    if (!(in >> n >> count) || n != name || count > 100000) return false;
    v.resize(count);
    for (double& x : v)
        if (!(in >> x)) return false;
    return true;
}

bool readScalar(std::istream& in, const char* name, double& x) {
    std::string n;
    return (in >> n >> x) && n == name;
}

} // namespace

std::string equivalentTrackCachePath(const std::string& cacheDir, const std::string& key) {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(key)));
    return (std::filesystem::path(cacheDir) / ("equivalent-" + std::string(hex) + ".txt")).string();
}

std::optional<EquivalentTrack> loadEquivalentTrack(const std::string& path, const std::string& key) {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    std::string line;
    if (!std::getline(in, line) || line != kMagic) return std::nullopt;
    if (!std::getline(in, line) || line != "key " + key) return std::nullopt;
    EquivalentTrack eq;
    const bool ok = readVector(in, "natural_frequency", eq.naturalFrequency) &&
                    readVector(in, "damping_ratio", eq.dampingRatio) &&
                    readVector(in, "compliance", eq.compliance) &&
                    readScalar(in, "quasi_static_compliance", eq.quasiStaticCompliance) &&
                    readScalar(in, "check_low_hz", eq.checkLowHz) &&
                    readScalar(in, "check_high_hz", eq.checkHighHz) &&
                    readScalar(in, "max_magnitude_error", eq.maxMagnitudeError) &&
                    readScalar(in, "max_phase_error", eq.maxPhaseError) &&
                    readScalar(in, "section_static_compliance", eq.sectionStaticCompliance);
    std::string end;
    if (!ok || !(in >> end) || end != "end") return std::nullopt;
    if (eq.dampingRatio.size() != eq.naturalFrequency.size() ||
        eq.compliance.size() != eq.naturalFrequency.size())
        return std::nullopt;
    return eq;
}

bool saveEquivalentTrack(const std::string& path, const std::string& key, const EquivalentTrack& eq) {
    // One temporary name per process: parallel writers of the same fit each rename a whole file.
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(tmp);
        if (!out) return false;
        out.precision(17);
        // The key is one line (its text has none of its own).
        out << kMagic << "\nkey " << key << '\n';
        writeVector(out, "natural_frequency", eq.naturalFrequency);
        writeVector(out, "damping_ratio", eq.dampingRatio);
        writeVector(out, "compliance", eq.compliance);
        out << "quasi_static_compliance " << eq.quasiStaticCompliance << "\ncheck_low_hz "
            << eq.checkLowHz << "\ncheck_high_hz " << eq.checkHighHz << "\nmax_magnitude_error "
            << eq.maxMagnitudeError << "\nmax_phase_error " << eq.maxPhaseError
            << "\nsection_static_compliance " << eq.sectionStaticCompliance << "\nend\n";
        if (!out.flush()) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            return false;
        }
    }
    std::error_code renamed, removed;
    std::filesystem::rename(tmp, path, renamed);
    if (renamed) std::filesystem::remove(tmp, removed);
    return !renamed;
}

} // namespace trackbed::track_subgrade
