#include "plugins/track_subgrade/reduced_model_source.h"

#include "track/assembly.h"
#include "track/model_definition.h"

#include <gtest/gtest.h>

// The cache key is computed without meshing; the assembly must write exactly that definition,
// or every cached model would be a miss (or, worse, two definitions could share a key).
TEST(ReducedModelSource, DefinitionWithoutMeshingEqualsAssembledDefinition) {
    const std::string file = std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml";
    const auto desc = trackbed::track::readTrackDescription(file);
    const std::vector<trackbed::ProbeSpec> probes = {{0.0, 0.0, -1.0, "c"}, {0.7, 0.75, 3.0, "r"}};
    const auto points = trackbed::track_subgrade::placeProbes(desc, probes);
    EXPECT_DOUBLE_EQ(points[0].x, 0.5 * desc.modelLength);
    const auto full = trackbed::track::buildFullModel(desc, points);
    EXPECT_EQ(trackbed::track::fullModelDefinition(desc, points), full.definition);
}
