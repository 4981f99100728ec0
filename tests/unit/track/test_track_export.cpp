// The VTK export of a small track: point and cell counts, one layer id per cell matching the
// mesh's element sets, and the static displacement field equal to the solution it was given.
#include "track/assembly.h"
#include "track/embankment_mesher.h"
#include "track/model_export.h"
#include "track/static_response.h"
#include "track/track_description.h"
#include "track_text.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

using namespace trackbed::track;
using namespace trackbed::track::testing;

namespace {
// The whitespace-separated values of the DataArray named `name`.
std::vector<double> dataArray(const std::string& xml, const std::string& name) {
    const size_t at = xml.find("Name=\"" + name + "\"");
    if (at == std::string::npos) return {};
    const size_t begin = xml.find('>', at) + 1, end = xml.find("</DataArray>", begin);
    std::istringstream in(xml.substr(begin, end - begin));
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    return v;
}
} // namespace

TEST(TrackExport, VtkHasLayersAndStaticField) {
    const TrackDescription d = parseTrackDescription(smallTrackText(6.0), "small.toml");
    const TrackMesh mesh = buildTrackMesh(d);
    const DofMap dofs = numberDofs(mesh);
    const FullModel model = assembleFullModel(mesh, d, {});
    VtkFields fields;
    fields.displacement = solveStatic(model, wheelLoadVector(model, {{0, 3.3, 1e5}, {1, 3.3, 1e5}}));
    const std::string path = std::string(TRACKBED_BINARY_DIR) + "/tests/unit/track/small_track.vtu";
    writeVtk(path, mesh, d, dofs, fields);
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    const std::string xml = s.str();
    const size_t beams = 2 * (mesh.rails[0].nodes.size() - 1);
    EXPECT_NE(xml.find("NumberOfPoints=\"" + std::to_string(mesh.nodes.size()) + "\""), std::string::npos);
    EXPECT_NE(xml.find("NumberOfCells=\"" + std::to_string(mesh.hexahedra.size() + beams) + "\""),
              std::string::npos);
    std::map<int, size_t> count;
    for (double l : dataArray(xml, "layer")) ++count[static_cast<int>(l)];
    for (int l = 0; l < kLayerCount; ++l)
        EXPECT_EQ(count[l], mesh.elementSets.at(mesh.layerNames[l]).size()) << mesh.layerNames[l];
    EXPECT_EQ(count[kLayerCount], beams);
    const std::vector<double> disp = dataArray(xml, "displacement");
    ASSERT_EQ(disp.size(), 3 * mesh.nodes.size());
    const int railNode = mesh.rails[0].nodes[11]; // x = 3.3 m, under the load
    // Written with 12 significant digits.
    EXPECT_NEAR(disp[3 * railNode + 2], fields.displacement[dofs.nodeDofs[railNode][2]], 1e-14);
    EXPECT_LT(disp[3 * railNode + 2], 0.0);
}
