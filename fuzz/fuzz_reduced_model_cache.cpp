// libFuzzer target: the reduced-model cache loader (loadReducedModel) on arbitrary bytes.
// Byte 0 picks the mode: even = the input is the whole file (header checks); odd = the rest
// is a payload wrapped in a valid header with its checksum, so the decoder itself is reached
// (a random file never gets past the checksum). A model the loader accepts must have the
// sizes its users index with (reduced_model.h); otherwise the only answer is a miss.
#include "common/fnv1a.h"
#include "track/reduced_model.h"
#include "track/reduced_model_cache.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {
const std::string kHash = "0123456789abcdef";

std::string scratchPath() {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir ? dir : "/tmp") + "/trackbed-fuzz-cache-" + std::to_string(::getpid()) + ".bin";
}

// The header of track/reduced_model_cache.h: magic, version 2, hash, size, FNV-1a 64.
std::string wrap(const std::string& payload) {
    const std::uint64_t h = trackbed::fnv1a64(payload);
    std::string out = "TBREDMDL";
    const std::uint32_t version = 2;
    out.append(reinterpret_cast<const char*>(&version), sizeof version);
    out += kHash;
    const std::uint64_t size = payload.size();
    out.append(reinterpret_cast<const char*>(&size), sizeof size);
    out.append(reinterpret_cast<const char*>(&h), sizeof h);
    return out + payload;
}

void check(const trackbed::track::ReducedModel& m) {
    const long n = m.size(), d = m.railDofCount(), P = static_cast<long>(m.probes.size());
    if (m.dynamicCount < 0 || m.dynamicCount > n) std::abort();
    if (m.damping.rows() != m.dynamicCount || m.damping.cols() != m.dynamicCount) std::abort();
    for (const auto& r : m.rails)
        if (r.x.size() < 2 || r.uzRows.rows() != static_cast<long>(r.x.size()) ||
            r.uzRows.cols() != n || r.thetaYRows.rows() != r.uzRows.rows() || r.thetaYRows.cols() != n)
            std::abort();
    if (m.probeStressZZRows.rows() != P || m.probeStressZZRows.cols() != n) std::abort();
    if (m.quasiStaticRailFlexibility.rows() != d || m.quasiStaticRailFlexibility.cols() != d)
        std::abort();
    if (m.quasiStaticProbeStressZZ.rows() != P || m.quasiStaticProbeStressZZ.cols() != d ||
        m.quasiStaticProbeDisplacementZ.rows() != P || m.quasiStaticProbeDisplacementZ.cols() != d)
        std::abort();
    if (m.probeStressRows.rows() != 6 * P || m.probeStrainRows.cols() != n ||
        m.quasiStaticProbeStress.rows() != 6 * P || m.quasiStaticProbeStrain.cols() != d)
        std::abort();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    static const std::string path = scratchPath();
    const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
    const std::string file = (data[0] & 1) ? wrap(rest) : rest;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(file.data(), 1, file.size(), f);
    std::fclose(f);
    trackbed::track::CacheMiss why = trackbed::track::CacheMiss::none;
    const auto model = trackbed::track::loadReducedModel(path, kHash, &why);
    if (model) check(*model);
    else if (why == trackbed::track::CacheMiss::none) std::abort(); // a miss must say why
    return 0;
}
