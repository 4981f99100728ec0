// `trackbed irregularity`: writes a random track irregularity sample for both rails (and,
// with --psd, its Welch PSD beside the target) as CSV. Conventions: contact/irregularity.h
// (one-sided PSD; rail 0 = left; vertical positive = rail top higher; lateral positive =
// rail shifted to +y; metres). Bad input throws InputError (exit 2) naming the option.
#include "framework/cli/commands.h"

#include "common/input_error.h"
#include "common/writable_folder.h"
#include "contact/irregularity.h"
#include "contact/welch_psd.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace trackbed::cli {
namespace {

struct IrregularityOptions {
    int fraClass = 0;
    double satoA = 0.0;
    double lambdaMin = -1.0; // < 0: the spec's default (0.1 m with Sato, else 1 m)
    double lambdaMax = 304.8;
    double lambdaSwitch = 1.0;
    double length = 0.0;
    double dx = 0.0;
    std::uint64_t seed = 1;
    std::string out;
    bool psd = false;
};

// Writes through a temporary file renamed at the end, so a failed run leaves no half file.
class AtomicCsv {
public:
    explicit AtomicCsv(const std::string& path) : path_(path), tmp_(path + ".tmp") {
        file_ = std::fopen(tmp_.c_str(), "w");
        if (!file_)
            throw InputError({"command line", 0, "--out"}, path, "a file that can be written");
    }
    ~AtomicCsv() {
        if (file_) {
            std::fclose(file_);
            std::remove(tmp_.c_str());
        }
    }
    std::FILE* get() { return file_; }
    void commit() {
        const bool ok = std::fflush(file_) == 0 && std::ferror(file_) == 0;
        std::fclose(file_);
        file_ = nullptr;
        if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
            std::remove(tmp_.c_str());
            throw std::runtime_error("could not write " + path_);
        }
    }

private:
    std::string path_, tmp_;
    std::FILE* file_ = nullptr;
};

std::string psdPathFor(const std::string& out) {
    const std::string ext = ".csv";
    if (out.size() > ext.size() && out.compare(out.size() - ext.size(), ext.size(), ext) == 0)
        return out.substr(0, out.size() - ext.size()) + "_psd.csv";
    return out + "_psd.csv";
}

void runIrregularity(const IrregularityOptions& o) {
    using namespace trackbed::contact;
    IrregularitySpec spec;
    spec.fraClass = o.fraClass;
    spec.satoA = o.satoA;
    spec.lambdaMin = o.lambdaMin >= 0.0 ? o.lambdaMin : (o.satoA > 0.0 ? 0.1 : 1.0);
    spec.lambdaMax = o.lambdaMax;
    spec.lambdaSwitch = o.lambdaSwitch;
    spec.length = o.length;
    spec.dx = o.dx;
    spec.seed = o.seed;
    const std::map<std::string, std::string> optionOf = {
        {"class", "--class"},           {"sato_A", "--sato"}, {"lambda_min", "--lambda-min"},
        {"lambda_max", "--lambda-max"}, {"lambda_switch", "--lambda-switch"},
        {"length", "--length"},         {"dx", "--dx"}};
    validateIrregularitySpec(spec, [&](const std::string& key) {
        const auto it = optionOf.find(key);
        return InputLocation{"command line", 0, it == optionOf.end() ? key : it->second};
    });
    const auto points = static_cast<std::size_t>(std::floor(spec.length / spec.dx + 1e-9)) + 1;
    if (o.psd && points < 256)
        throw InputError({"command line", 0, "--length"}, formatValue(spec.length),
                         "at least 256 points (length/dx >= 255) for --psd");

    prepareFolderForFile("--out", o.out, FolderCreation::Now);
    const IrregularitySample sample(spec);
    AtomicCsv csv(o.out);
    std::fprintf(csv.get(), "x_m,left_vertical_m,left_lateral_m,right_vertical_m,right_lateral_m\n");
    for (std::size_t j = 0; j < points; ++j) {
        const double x = static_cast<double>(j) * spec.dx;
        std::fprintf(csv.get(), "%.6f,%.9e,%.9e,%.9e,%.9e\n", x, sample.vertical(0, x),
                     sample.lateral(0, x), sample.vertical(1, x), sample.lateral(1, x));
    }
    csv.commit();

    using C = IrregularityChannel;
    const C channels[] = {C::VerticalProfile, C::Alignment, C::CrossLevel,
                          C::Gauge,           C::SatoLeft,  C::SatoRight};
    const char* names[] = {"vertical", "alignment", "cross_level", "gauge", "sato_left", "sato_right"};
    std::printf("irregularity: FRA class %d, Sato A = %g, %g–%g m (switch %g m), seed %llu\n",
                spec.fraClass, spec.satoA, spec.lambdaMin, spec.lambdaMax, spec.lambdaSwitch,
                static_cast<unsigned long long>(spec.seed));
    std::printf("%zu points at %g m written to %s (sample period %g m)\n", points, spec.dx,
                o.out.c_str(), sample.period());
    std::printf("%-12s %14s %14s\n", "channel", "target RMS mm", "period RMS mm");
    for (int c = 0; c < 6; ++c)
        std::printf("%-12s %14.4f %14.4f\n", names[c], 1e3 * std::sqrt(sample.targetVariance(channels[c])),
                    1e3 * std::sqrt(sample.lineVariance(channels[c])));

    if (!o.psd) return;
    // Welch over the written record: segments of the largest power of two <= points/4.
    std::size_t segment = 8;
    while (segment * 2 <= points / 4) segment *= 2;
    std::vector<PsdEstimate> est;
    for (C c : channels) {
        const auto& g = sample.channel(c);
        est.push_back(welchPsd(std::vector<double>(g.begin(), g.begin() + points), spec.dx, segment));
    }
    const std::string psdPath = psdPathFor(o.out);
    AtomicCsv psd(psdPath);
    std::fprintf(psd.get(), "omega_rad_per_m,wavelength_m");
    for (const char* n : names) std::fprintf(psd.get(), ",%s_estimate_m2_per_rad_per_m,%s_target_m2_per_rad_per_m", n, n);
    std::fprintf(psd.get(), "\n");
    for (std::size_t k = 0; k < est[0].omega.size(); ++k) {
        const double w = est[0].omega[k];
        std::fprintf(psd.get(), "%.9e,%.9e", w, 2.0 * M_PI / w);
        for (int c = 0; c < 6; ++c)
            std::fprintf(psd.get(), ",%.9e,%.9e", est[c].psd[k], sample.targetPsd(channels[c], w));
        std::fprintf(psd.get(), "\n");
    }
    psd.commit();
    std::printf("PSD (Welch, Hann, %zu-point segments, 50 %% overlap, one-sided) written to %s\n",
                segment, psdPath.c_str());
}

} // namespace

void addIrregularityCommand(CLI::App& app) {
    auto opts = std::make_shared<IrregularityOptions>();
    CLI::App* cmd = app.add_subcommand(
        "irregularity",
        "Write a random track irregularity sample (FRA class + Sato) for both rails as CSV");
    cmd->add_option("--class", opts->fraClass, "FRA track class 1…6")->required();
    cmd->add_option("--sato", opts->satoA, "Sato coefficient A, m²(rad/m)² (0 or absent: no short waves)");
    cmd->add_option("--lambda-min", opts->lambdaMin,
                    "shortest wavelength, m (default 0.1 with --sato, else 1)");
    cmd->add_option("--lambda-max", opts->lambdaMax, "longest wavelength, m (default 304.8)");
    cmd->add_option("--lambda-switch", opts->lambdaSwitch,
                    "FRA above, Sato below this wavelength, m (default 1)");
    cmd->add_option("--length", opts->length, "length of track written, m")->required();
    cmd->add_option("--dx", opts->dx, "spacing of the written points, m (<= lambda-min/2)")->required();
    cmd->add_option("--seed", opts->seed, "random seed (same seed, same sample)")->required();
    cmd->add_option("--out", opts->out, "output CSV file")->required();
    cmd->add_flag("--psd", opts->psd, "also write FILE_psd.csv: Welch estimate and target PSD");
    cmd->callback([opts] { runIrregularity(*opts); });
}

} // namespace trackbed::cli
