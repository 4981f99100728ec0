// The Abaqus-format export of a small track, run by CalculiX (ccx), against trackbed's own
// static solution for the same wheel loads: σzz at the centres of hexahedra under the
// centreline and under a rail, from the ballast down to the foundation. At an
// element's centre trackbed's B-matrix stress equals the mean of CalculiX's eight Gauss-point
// values for a box-shaped element, so the two are comparable element by element.
#include "track/assembly.h"
#include "track/embankment_mesher.h"
#include "track/model_export.h"
#include "track/probe_recovery.h"
#include "track/static_response.h"
#include "track/track_description.h"
#include "track_text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

using namespace trackbed::track;
using namespace trackbed::track::testing;

namespace {
// Mean σzz over the integration points of each element in the .dat's *EL PRINT block.
std::map<int, double> readElementSzz(const std::string& datPath) {
    std::ifstream in(datPath);
    std::map<int, double> sum;
    std::map<int, int> count;
    std::string line;
    bool inBlock = false;
    while (std::getline(in, line)) {
        if (line.find("stresses (elem, integ.pnt.,sxx,syy,szz") != std::string::npos) {
            inBlock = true;
            continue;
        }
        if (!inBlock) continue;
        std::istringstream s(line);
        int elem = 0, ip = 0;
        double sxx = 0, syy = 0, szz = 0;
        if (s >> elem >> ip >> sxx >> syy >> szz) {
            sum[elem] += szz;
            ++count[elem];
        }
    }
    for (auto& kv : sum) kv.second /= count[kv.first];
    return sum;
}
} // namespace

TEST(CalculixComparison, StaticStressAtProbesMatchesCcx) {
    if (std::system("command -v ccx > /dev/null 2>&1") != 0) GTEST_SKIP() << "ccx not installed";
    const TrackDescription track = parseTrackDescription(smallTrackText(6.0), "small-track.toml");
    const TrackMesh mesh = buildTrackMesh(track);
    const double x = 3.3, wheel = 147.15e3; // one 30 t axle over the middle sleeper
    const std::vector<WheelLoad> loads = {{0, x, wheel}, {1, x, wheel}};

    // Probe elements: those containing points just beside the loaded section, under the
    // centreline and the left rail, at depths through every layer.
    std::vector<int> elements;
    std::vector<ProbePoint> probes;
    for (double y : {0.05, track.rail.lateralPosition + 0.05})
        for (double depth : {-0.1, 0.05, 0.4, 1.0, 2.0, 4.0, 7.0, 10.0}) {
            const ProbeLocation loc = locatePoint(mesh, {x + 0.05, y, -depth});
            ASSERT_EQ(loc.elements.size(), 1u);
            const int e = loc.elements[0];
            if (std::find(elements.begin(), elements.end(), e) != elements.end()) continue;
            Eigen::Vector3d c = Eigen::Vector3d::Zero();
            for (int v : mesh.hexahedra[e].nodes) c += mesh.nodes[v] / 8.0;
            elements.push_back(e);
            probes.push_back({-c.z(), c.y(), c.x(), "element " + std::to_string(e + 1)});
        }

    const std::string dir = std::string(TRACKBED_BINARY_DIR) + "/tests/validation/track";
    const std::string name = "calculix_small_track";
    writeAbaqusInput(dir + "/" + name + ".inp", mesh, track, loads, InpOptions{elements});
    const std::string cmd = "cd '" + dir + "' && ccx -i " + name + " > " + name + ".log 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "ccx failed; see " << dir << "/" << name << ".log";
    const std::map<int, double> ccx = readElementSzz(dir + "/" + name + ".dat");

    const FullModel model = assembleFullModel(mesh, track, probes);
    const Eigen::VectorXd u = solveStatic(model, wheelLoadVector(model, loads));
    const Eigen::VectorXd szz = model.probeStressZZ * u;
    for (size_t p = 0; p < probes.size(); ++p) {
        const auto it = ccx.find(elements[p] + 1);
        ASSERT_NE(it, ccx.end()) << "no CalculiX stress for element " << elements[p] + 1;
        std::printf("depth %6.3f y %6.3f: trackbed %9.3f kPa, CalculiX %9.3f kPa, ratio %.4f\n",
                    probes[p].depth, probes[p].lateral, -szz[p] / 1e3, -it->second / 1e3,
                    szz[p] / it->second);
        // 1 %: same solids, materials and loads; the models differ only in the rails (a solid
        // rectangle of equal I_y, I_z in CalculiX) and in the rail roll (held in CalculiX,
        // tied to the sleeper by the fastener's torsion in trackbed), which shift the load
        // spread along the rail slightly; anything larger is an error in one of the two.
        EXPECT_NEAR(szz[p] / it->second, 1.0, 0.01) << probes[p].label;
    }
}
