#include "bench/coupled/bench_support.h"

#include "common/writable_folder.h"
#include "framework/api/scenario.h"
#include "framework/api/registry.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <sys/resource.h>

namespace fs = std::filesystem;

namespace trackbed::bench {

double peakRssGiB() {
    struct rusage u {};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / (1024.0 * 1024.0);
}

std::string scratchFolder(const std::string& name) {
    const char* variable = std::getenv("TMPDIR");
    const std::string base = variable != nullptr && *variable != '\0' ? variable : "/tmp";
    prepareWritableFolder("TMPDIR", base, FolderCreation::Later, "environment");
    return (fs::path(base) / name).string();
}

CaseSpec studyCase(Registry& registry, double axleLoadT, double speedKmh,
                   const std::vector<std::pair<std::string, std::string>>& overrides,
                   const std::string& where) {
    std::unique_ptr<Scenario> study = registry.makeScenario(kStudyScenario);
    ParameterSet params(study->parameters());
    params.set("axle_loads", formatValue(axleLoadT), where);
    // The study adds its static reference (reference_speed, 5 km/h) itself; listing it keeps
    // the case list explicit.
    params.set("speeds", "5," + formatValue(speedKmh), where);
    for (const auto& kv : overrides) params.set(kv.first, kv.second, where);
    for (const CaseSpec& c : study->cases(params))
        if (!c.quasiStatic && c.speedKmh == speedKmh) return c;
    throw std::runtime_error(std::string(kStudyScenario) + " returned no dynamic case at " + formatValue(speedKmh) +
                             " km/h");
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double fittedExponent(const std::vector<double>& x, const std::vector<double>& y) {
    assert(x.size() == y.size() && x.size() >= 2);
    double mx = 0, my = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        mx += std::log(x[i]);
        my += std::log(y[i]);
    }
    mx /= x.size();
    my /= y.size();
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < x.size(); ++i) {
        const double dx = std::log(x[i]) - mx;
        sxy += dx * (std::log(y[i]) - my);
        sxx += dx * dx;
    }
    return sxy / sxx;
}

} // namespace trackbed::bench
