#include "run_helpers.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace trackbed::testing {

std::string workDir(const std::string& name, bool fresh) {
    const fs::path dir = fs::path(TRACKBED_TEST_WORK_DIR) / name;
    if (fresh) fs::remove_all(dir);
    fs::create_directories(dir);
    return dir.string();
}

int runStudy(const std::string& out, const std::vector<std::string>& sets) {
    std::ostringstream cmd;
    // A shared cache: every test on the small track reuses one reduced model.
    cmd << "'" << TRACKBED_BIN << "' run heavy-haul-study --quiet --jobs 1 --out '" << out
        << "' --cache '" << workDir("cache", false) << "'"
        << " --set track=" << TRACKBED_SOURCE_DIR << "/tests/data/small-track.toml";
    for (const auto& s : sets) cmd << " --set " << s;
    const int status = std::system(cmd.str().c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json readJson(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

std::map<std::string, std::vector<double>> readCsvColumns(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    {
        std::istringstream ls(line);
        std::string n;
        while (std::getline(ls, n, ',')) names.push_back(n);
    }
    std::map<std::string, std::vector<double>> cols;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string v;
        for (size_t i = 0; i < names.size() && std::getline(ls, v, ','); ++i)
            cols[names[i]].push_back(std::atof(v.c_str()));
    }
    return cols;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq) {
    if (xq <= x.front()) return y.front();
    if (xq >= x.back()) return y.back();
    const size_t k = std::upper_bound(x.begin(), x.end(), xq) - x.begin();
    const double t = (xq - x[k - 1]) / (x[k] - x[k - 1]);
    return (1 - t) * y[k - 1] + t * y[k];
}

} // namespace trackbed::testing
