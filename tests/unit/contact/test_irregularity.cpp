// Irregularity spectra (closed forms against docs/reference/irregularity-spectra.md §2–3),
// generated samples (exact variance over whole periods, Welch PSD in octave bands),
// reproducibility, spec reading.
#include "contact/irregularity.h"
#include "contact/random_stream.h"
#include "contact/welch_psd.h"

#include "common/input_error.h"
#include "common/toml_input.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace trackbed::contact;
using trackbed::InputError;
using trackbed::TomlTable;

namespace {
double meanSquare(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x * x;
    return s / static_cast<double>(v.size());
}
constexpr double kTwoPi = 2.0 * M_PI;
} // namespace

TEST(IrregularitySpectra, PsdValuesOfSection11) {
    // docs/reference/irregularity-spectra.md §2.3, in cm²/(rad/m), 5 significant digits: 1e-4
    // relative is its rounding.
    struct Row { int cls; double omega, sv, sa, sc; };
    const Row rows[] = {{1, 0.1, 2.9829e+01, 8.2866e+01, 3.1771e+00},
                        {1, 1.0, 1.2249e-01, 3.4028e-01, 3.5880e-01},
                        {5, 5.0, 5.5459e-05, 2.0172e-05, 2.1601e-04},
                        {6, 1.0, 3.4298e-03, 3.4298e-03, 1.1511e-02}};
    for (const Row& r : rows) {
        SCOPED_TRACE(testing::Message() << "class " << r.cls << " omega " << r.omega);
        const double cm2 = 1e-4;
        const double v = FraSpectrum(r.cls, IrregularityComponent::VerticalProfile).psd(r.omega);
        const double a = FraSpectrum(r.cls, IrregularityComponent::Alignment).psd(r.omega);
        const double c = FraSpectrum(r.cls, IrregularityComponent::CrossLevel).psd(r.omega);
        EXPECT_NEAR(v, r.sv * cm2, 1e-4 * r.sv * cm2);
        EXPECT_NEAR(a, r.sa * cm2, 1e-4 * r.sa * cm2);
        EXPECT_NEAR(c, r.sc * cm2, 1e-4 * r.sc * cm2);
    }
}

TEST(IrregularitySpectra, BandRmsOfSection11OneSided) {
    // docs/reference/irregularity-spectra.md §2.5: RMS (mm) over 1–50 m, one-sided reading;
    // printed to 1 µm, so 0.6 µm absolute.
    const double rms[6][3] = {{13.738, 22.897, 11.859}, {12.598, 13.738, 8.127},
                              {10.308, 8.022, 7.079},   {9.154, 6.869, 5.119},
                              {5.715, 3.446, 4.028},    {2.299, 2.299, 2.406}};
    const double w1 = kTwoPi / 50.0, w2 = kTwoPi / 1.0;
    const IrregularityComponent comps[3] = {IrregularityComponent::VerticalProfile,
                                            IrregularityComponent::Alignment,
                                            IrregularityComponent::CrossLevel};
    for (int cls = 1; cls <= 6; ++cls)
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(1e3 * std::sqrt(FraSpectrum(cls, comps[c]).bandVariance(w1, w2)),
                        rms[cls - 1][c], 6e-4)
                << "class " << cls << " " << componentName(comps[c]);
    // Sato over 0.1–1 m (docs/reference/irregularity-spectra.md §3.2): 0.0228 mm
    // (A = 4.15e-8) and 0.0792 mm (A = 5e-7), 3 digits.
    EXPECT_NEAR(1e3 * std::sqrt(SatoSpectrum(4.15e-8).bandVariance(kTwoPi, 10 * kTwoPi)), 0.0228, 6e-5);
    EXPECT_NEAR(1e3 * std::sqrt(SatoSpectrum(5e-7).bandVariance(kTwoPi, 10 * kTwoPi)), 0.0792, 6e-5);
}

TEST(IrregularitySpectra, ClosedFormMatchesNumericalIntegral) {
    // Composite Simpson in ln Ω with 20 000 panels: error ~1e-12 relative for these smooth
    // integrands; 1e-8 leaves margin while catching any wrong term in the antiderivatives.
    for (auto comp : {IrregularityComponent::VerticalProfile, IrregularityComponent::Gauge}) {
        for (int cls : {1, 5}) {
            const FraSpectrum s(cls, comp);
            const double a = std::log(0.02), b = std::log(60.0);
            const int n = 20000;
            const double h = (b - a) / n;
            double sum = 0.0;
            for (int i = 0; i <= n; ++i) {
                const double w = std::exp(a + i * h);
                const double f = s.psd(w) * w; // dΩ = Ω d(ln Ω)
                sum += f * ((i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0));
            }
            const double numeric = sum * h / 3.0;
            EXPECT_NEAR(s.bandVariance(0.02, 60.0), numeric, 1e-8 * numeric);
        }
    }
}

TEST(RandomStream, ReferenceValuesAndReproducible) {
    // SplitMix64 from seed 0: first output of the published reference implementation.
    SplitMix64 sm(0);
    EXPECT_EQ(sm.next(), 0xE220A8397B1DCDAFull);
    RandomStream a(42, 3), b(42, 3), c(42, 4);
    bool differs = false;
    for (int i = 0; i < 100; ++i) {
        const double ua = a.uniform();
        EXPECT_EQ(ua, b.uniform()); // same seed and stream: identical sequence
        EXPECT_GE(ua, 0.0);
        EXPECT_LT(ua, 1.0);
        differs |= ua != c.uniform();
    }
    EXPECT_TRUE(differs);
}

TEST(IrregularitySample, WholePeriodRmsEqualsDiscreteSum) {
    IrregularitySpec s;
    s.fraClass = 6;
    s.lambdaMin = 1.0;
    s.lambdaMax = 50.0;
    s.length = 2000.0;
    s.dx = 0.125;
    s.satoA = 0.0;
    const IrregularitySample sample(s);
    using C = IrregularityChannel;
    for (C c : {C::VerticalProfile, C::Alignment, C::CrossLevel, C::Gauge}) {
        SCOPED_TRACE(static_cast<int>(c));
        // Over one whole period the cross terms of distinct lines vanish exactly, so the
        // mean square equals Σ a_k²/2 to round-off of a 16 384-point FFT (~1e-13); 1e-6 is
        // the required bound (docs/reference/acceptance-bounds.md §1.4).
        const double ms = meanSquare(sample.channel(c));
        EXPECT_NEAR(std::sqrt(ms), std::sqrt(sample.lineVariance(c)), 1e-6 * std::sqrt(ms));
        // Σ of Simpson cell integrals vs the closed form: Simpson error on cells of
        // ΔΩ = 2π/2048 is < 1e-9 relative.
        EXPECT_NEAR(sample.lineVariance(c), sample.targetVariance(c), 1e-8 * sample.targetVariance(c));
    }
    // docs/reference/irregularity-spectra.md §4.3: class 6 vertical, 1–50 m, σ = 2.2988 mm
    // (one-sided); 4 decimals of a mm.
    EXPECT_NEAR(1e3 * std::sqrt(sample.lineVariance(C::VerticalProfile)), 2.2988, 1e-4);
    // Rails: vertical(L) − vertical(R) is the cross-level channel at grid points; Catmull–Rom
    // interpolates, so the grid value comes back to round-off.
    const auto& cl = sample.channel(C::CrossLevel);
    for (std::size_t j : {0ul, 17ul, 5000ul}) {
        const double x = j * s.dx;
        EXPECT_NEAR(sample.vertical(0, x) - sample.vertical(1, x), cl[j], 1e-15);
    }
    // Periodic in x with period P.
    EXPECT_NEAR(sample.lateral(1, 12.34), sample.lateral(1, 12.34 + sample.period()), 1e-12);
    EXPECT_NEAR(sample.lateral(1, 12.34), sample.lateral(1, 12.34 - 3 * sample.period()), 1e-12);
    EXPECT_GE(sample.period(), s.length);
}

TEST(IrregularitySample, SameSeedSameSampleOtherSeedOther) {
    IrregularitySpec s;
    s.length = 500.0;
    s.dx = 0.05;
    s.lambdaMin = 0.1;
    s.satoA = 4.15e-8;
    s.seed = 7;
    const IrregularitySample a(s), b(s);
    s.seed = 8;
    const IrregularitySample c(s);
    double maxDiff = 0.0;
    for (double x = 0.0; x < 500.0; x += 0.37) {
        EXPECT_EQ(a.vertical(0, x), b.vertical(0, x));
        EXPECT_EQ(a.lateral(1, x), b.lateral(1, x));
        maxDiff = std::max(maxDiff, std::fabs(a.vertical(0, x) - c.vertical(0, x)));
    }
    EXPECT_GT(maxDiff, 1e-4); // σ ≈ 6 mm: two seeds differ by millimetres somewhere
}

namespace {
// Ratio of the Welch estimate to the target PSD, averaged over the bins of each octave
// [Ω_l 2^i, Ω_l 2^{i+1}) of a channel's band. Bins within 3 bins of the band's ends are left
// out: there the Hann window's main lobe (±2 bins) straddles the step of the band-limited
// target and the estimate is smoothed, not wrong.
std::vector<double> octaveRatios(const IrregularitySample& sample, IrregularityChannel c,
                                 std::size_t points, std::size_t segment) {
    const auto& full = sample.channel(c);
    const std::vector<double> record(full.begin(), full.begin() + points);
    const PsdEstimate est = welchPsd(record, sample.dx(), segment);
    const auto band = sample.band(c);
    std::vector<double> ratios;
    for (double lo = band[0]; lo * 2.0 <= band[1] * (1 + 1e-12); lo *= 2.0) {
        double e = 0.0, t = 0.0;
        for (std::size_t k = 0; k < est.omega.size(); ++k) {
            const double w = est.omega[k];
            if (w < lo || w >= 2.0 * lo) continue;
            if (w < band[0] + 3 * est.deltaOmega || w > band[1] - 3 * est.deltaOmega) continue;
            e += est.psd[k];
            t += sample.targetPsd(c, w);
        }
        ratios.push_back(t > 0.0 ? e / t : 0.0);
    }
    return ratios;
}

// Relative standard error of a band-power estimate from a record of length L: the band
// holds about ΔΩ·L/(2π) independent Fourier components, each a χ²₂-like variable.
double expectedScatter(double omegaLo, double omegaHi, double length) {
    return 1.0 / std::sqrt((omegaHi - omegaLo) * length / kTwoPi);
}
} // namespace

TEST(IrregularitySample, WelchPsdOfTwentyKilometresInOctaveBands) {
    // The study's combination: FRA class 6 above 1 m, Sato A = 4.15e-8 below, 0.1–304.8 m,
    // one 20 km sample (seed 1, the default), Welch with 3.3 km segments (>= 10 bins in the
    // longest-wave octave).
    IrregularitySpec s;
    s.fraClass = 6;
    s.satoA = 4.15e-8;
    s.lambdaMin = 0.1;
    s.lambdaMax = 304.8;
    s.lambdaSwitch = 1.0;
    s.length = 20000.0;
    s.dx = 0.05;
    s.seed = 1;
    const IrregularitySample sample(s);
    const std::size_t n = static_cast<std::size_t>(s.length / s.dx);
    using C = IrregularityChannel;
    int checked = 0, skipped = 0;
    for (C c : {C::VerticalProfile, C::Alignment, C::CrossLevel, C::Gauge, C::SatoLeft, C::SatoRight}) {
        const auto ratios = octaveRatios(sample, c, n, 1u << 16);
        const double lo0 = sample.band(c)[0];
        ASSERT_GE(ratios.size(), 3u);
        for (std::size_t i = 0; i < ratios.size(); ++i) {
            const double lo = lo0 * std::pow(2.0, static_cast<double>(i));
            // ±15 % is the required bound (docs/reference/acceptance-bounds.md §1.5). It is a
            // 3σ bound only where the expected scatter of one 20 km record is <= 5 %; the
            // longest-wave octaves (150–305 m: ≈ 12 %) are checked on an ensemble below
            // instead, since no single 20 km record can promise ±15 % there.
            if (expectedScatter(lo, 2 * lo, s.length) > 0.05) {
                ++skipped;
                continue;
            }
            ++checked;
            EXPECT_NEAR(ratios[i], 1.0, 0.15)
                << "channel " << static_cast<int>(c) << " octave from " << lo << " rad/m";
        }
    }
    // 4 FRA channels × 8 octaves + 2 Sato channels × 3 octaves; only the three longest-wave
    // octaves of each FRA channel may be left to the ensemble test.
    EXPECT_EQ(checked + skipped, 38);
    EXPECT_LE(skipped, 12);
}

TEST(IrregularitySample, WelchPsdLongWaveOctavesOverEightRecords) {
    // The octaves a single 20 km record cannot pin down: mean ratio over eight independent
    // seeds (scatter ≈ 12 %/√8 ≈ 4.3 %, so ±15 % is a 3.5σ bound). FRA only, dx = 0.25 m.
    IrregularitySpec s;
    s.fraClass = 6;
    s.lambdaMin = 1.0;
    s.lambdaMax = 304.8;
    s.length = 20000.0;
    s.dx = 0.25;
    const std::size_t n = static_cast<std::size_t>(s.length / s.dx);
    using C = IrregularityChannel;
    const C channels[4] = {C::VerticalProfile, C::Alignment, C::CrossLevel, C::Gauge};
    std::vector<std::vector<double>> mean(4);
    const int seeds = 8;
    for (int seed = 1; seed <= seeds; ++seed) {
        s.seed = static_cast<std::uint64_t>(seed);
        const IrregularitySample sample(s);
        for (int c = 0; c < 4; ++c) {
            const auto r = octaveRatios(sample, channels[c], n, 1u << 14);
            mean[c].resize(r.size(), 0.0);
            for (std::size_t i = 0; i < r.size(); ++i) mean[c][i] += r[i] / seeds;
        }
    }
    for (int c = 0; c < 4; ++c) {
        ASSERT_GE(mean[c].size(), 3u);
        for (std::size_t i = 0; i < 3; ++i)
            EXPECT_NEAR(mean[c][i], 1.0, 0.15) << "channel " << c << " octave " << i;
    }
}

TEST(IrregularitySpec, ReadsTomlAndRejectsBadValues) {
    auto t = TomlTable::parseString(
        "class = 5\nsato_A = 5e-7\nlambda_max = 100.0\nseed = 12\nlength = 300.0\ndx = 0.02\n"
        "components = [\"vertical\", \"gauge\"]\n",
        "irr.toml");
    const IrregularitySpec s = readIrregularitySpec(t);
    EXPECT_EQ(s.fraClass, 5);
    EXPECT_EQ(s.seed, 12u);
    EXPECT_DOUBLE_EQ(s.lambdaMin, 0.1); // default with Sato on
    EXPECT_TRUE(s.vertical && s.gauge && !s.alignment && !s.crossLevel);

    auto expectMessage = [](const std::string& text, const std::string& piece) {
        auto tt = TomlTable::parseString(text, "bad.toml");
        try {
            readIrregularitySpec(tt);
            ADD_FAILURE() << "accepted: " << text;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(piece), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("bad.toml"), std::string::npos) << e.what();
        }
    };
    expectMessage("class = 7\n", "class");
    expectMessage("class = 6\nsato_A = -1e-8\n", "sato_A");
    expectMessage("class = 6\nlambda_min = 50.0\nlambda_max = 20.0\n", "lambda_max");
    expectMessage("class = 6\nlambda_min = 0.2\ndx = 0.15\n", "Nyquist");
    expectMessage("class = 6\ncomponents = [\"vertikal\"]\n", "vertikal");
    expectMessage("class = 6\nseeds = 3\n", "seeds");
}
