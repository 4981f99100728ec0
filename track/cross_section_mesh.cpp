#include "track/cross_section_mesh.h"

#include "track/graded_spacing.h"
#include "track/track_mesh.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace trackbed::track {

namespace {

struct Band {
    double zTop, zBottom, halfTop, halfBottom;
    int layer;
    double core; ///< columns with |y| ≤ core stay vertical
};

// Lateral position at height z of the column that starts at yTop on the band's top: inner
// columns (under the sleepers) stay vertical, the outer ones fan out to the slope. Keeping
// the core no wider than the sleeper spreads the fan over as many columns as possible, which
// keeps the far elements at the toe of the slope from growing too wide.
double mappedY(const Band& b, double yTop, double z) {
    const double t = (b.zTop - z) / (b.zTop - b.zBottom);
    const double half = b.halfTop + (b.halfBottom - b.halfTop) * t;
    const double core = b.core;
    const double a = std::fabs(yTop);
    if (a <= core || b.halfBottom == b.halfTop) return yTop;
    return std::copysign(core + (a - core) * (half - core) / (b.halfTop - core), yTop);
}

void appendUnique(std::vector<double>& v, const std::vector<double>& pts) {
    for (double p : pts)
        if (v.empty() || p > v.back() + 1e-9) v.push_back(p);
}

// Meshes one band. `coarse` are the y positions on its top row before subdivision; each of
// its pieces holds `pieces` columns, whose nodes lie on the straight line between the coarse
// columns' nodes of the same row, so that a subdivided quad is exactly its coarse quad split
// (mappedY has a kink at the core's edge). `topIds` are the existing node ids on the top row
// (−1: create), `rows` the subdivided rows. Returns the bottom row's node ids.
std::vector<int> meshBand(CrossSectionMesh& m, const Band& band, const std::vector<double>& coarse,
                          int pieces, const std::vector<int>& topIds, const std::vector<double>& rows) {
    const int nc = static_cast<int>(pieces * (coarse.size() - 1) + 1);
    assert(static_cast<int>(topIds.size()) == nc);
    std::vector<int> above(nc), current(nc);
    for (size_t i = 0; i < rows.size(); ++i) {
        for (int j = 0; j < nc; ++j) {
            if (i == 0 && topIds[j] >= 0) {
                current[j] = topIds[j];
                continue;
            }
            const int c = j / pieces, r = j % pieces;
            double y = mappedY(band, coarse[c], rows[i]);
            if (r > 0) y += (mappedY(band, coarse[c + 1], rows[i]) - y) * r / pieces;
            current[j] = static_cast<int>(m.nodes.size());
            m.nodes.emplace_back(y, rows[i]);
        }
        if (i > 0) {
            for (int j = 0; j + 1 < nc; ++j) {
                m.quads.push_back({{current[j], current[j + 1], above[j + 1], above[j]}, band.layer});
            }
        }
        above = current;
    }
    return current;
}

// Extends a row of columns (y ascending, symmetric) with graded shoulder columns out to
// ±outer.
void addShoulders(std::vector<double>& columns, double outer, double hFar, double growth) {
    assert(columns.size() >= 2);
    const double inner = columns.back();
    if (outer <= inner + 1e-9) return;
    const double start = std::min(hFar, growth * (columns[columns.size() - 1] - columns[columns.size() - 2]));
    const std::vector<double> right = gradedPoints(inner, outer, start, growth, hFar);
    std::vector<double> merged;
    for (auto it = right.rbegin(); it + 1 != right.rend(); ++it) merged.push_back(-*it);
    merged.insert(merged.end(), columns.begin(), columns.end());
    merged.insert(merged.end(), right.begin() + 1, right.end());
    columns = std::move(merged);
}

} // namespace

CrossSectionMesh buildCrossSectionMesh(const TrackDescription& d) {
    assert(!d.layers.empty());
    CrossSectionMesh m;
    const double h = d.mesh.sizeUnderTrack, hFar = d.mesh.sizeFar, g = d.mesh.growth;
    // Element heights (rows) have their own size, grading and largest size under the track.
    const double hRow = d.mesh.heightUnderTrack, gRow = d.mesh.heightGrowth, hRowMax = d.mesh.heightMax;
    const int ny = d.mesh.subdivision[1], nz = d.mesh.subdivision[2];
    const Layer& ballast = d.layers[0];

    // The mesh is laid out on the unsubdivided ("coarse") lines, which the grading rules act
    // on, and then every column is split into ny and every row into nz equal pieces: 2 and 2
    // halve every element of the section, nested in the coarse mesh.
    // Ballast top: nodes at the centreline, the rail seats, the sleeper ends and the edges.
    std::vector<double> keys = {-0.5 * ballast.topWidth, -0.5 * d.sleeper.length,
                                -d.rail.lateralPosition, 0.0, d.rail.lateralPosition,
                                0.5 * d.sleeper.length, 0.5 * ballast.topWidth};
    std::vector<double> coarse;
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
        if (keys[k + 1] - keys[k] < 1e-9) continue;
        appendUnique(coarse, uniformPoints(keys[k], keys[k + 1], h));
    }
    // Columns of the subdivided line.
    auto fineCount = [&] { return ny * (coarse.size() - 1) + 1; };
    std::vector<int> topIds(fineCount(), -1);
    std::vector<int> ballastTopIds;

    // Shoulder columns out to ±outer on the coarse line; the fine line inherits the ids of the
    // band above's bottom row in its middle.
    auto widen = [&](double outer, double maxSize, const std::vector<int>& aboveIds) {
        addShoulders(coarse, outer, maxSize, g);
        const size_t n = fineCount();
        assert(n >= aboveIds.size() && (n - aboveIds.size()) % 2 == 0);
        const size_t added = (n - aboveIds.size()) / 2;
        topIds.assign(n, -1);
        for (size_t j = 0; j < aboveIds.size(); ++j) topIds[added + j] = aboveIds[j];
    };
    auto takeBottom = [&](const std::vector<int>& bottomIds) {
        // The coarse line at the band's bottom: every ny-th node of the fine bottom row.
        coarse.clear();
        for (size_t j = 0; j < bottomIds.size(); j += ny) coarse.push_back(m.nodes[bottomIds[j]].x());
    };

    double zTop = d.ballastTop();
    double lastRowSize = hRow;
    std::vector<int> bottomIds;
    for (size_t k = 0; k < d.layers.size(); ++k) {
        const Layer& l = d.layers[k];
        Band band{zTop, zTop - l.thickness, 0.5 * l.topWidth, 0.5 * l.bottomWidth(),
                  static_cast<int>(k), std::min(0.5 * d.sleeper.length, 0.45 * l.topWidth)};
        // Inherit the band above's bottom row and add shoulder columns out to this top edge.
        if (k > 0) widen(band.halfTop, hFar, bottomIds);
        // Rows: the ballast uniform, every lower band graded on from the band above's last row.
        std::vector<double> rows =
            k == 0 ? uniformPoints(band.zBottom, band.zTop, hRow)
                   : gradedPoints(band.zTop, band.zBottom,
                                  std::min(hRowMax, std::max(hRow, lastRowSize)), gRow, hRowMax);
        if (k == 0) std::reverse(rows.begin(), rows.end()); // top to bottom
        lastRowSize = std::fabs(rows[rows.size() - 1] - rows[rows.size() - 2]) * gRow;
        rows = subdividedPoints(rows, nz);
        const size_t firstNew = m.nodes.size();
        bottomIds = meshBand(m, band, coarse, ny, topIds, rows);
        if (k == 0) {
            // The ballast's top row was created first, in column order.
            for (size_t j = 0; j < fineCount(); ++j) ballastTopIds.push_back(int(firstNew + j));
        }
        takeBottom(bottomIds);
        zTop = band.zBottom;
    }

    // Foundation: vertical columns, out to its full width.
    {
        const double half = 0.5 * d.foundation.width;
        Band band{zTop, zTop - d.foundation.thickness, half, half, kFoundation, half};
        widen(half, hFar, bottomIds);
        // Below the probes' depths: the rows grow on from the embankment's last row to size_far.
        std::vector<double> rows = gradedPoints(band.zTop, band.zBottom,
                                                std::min(hFar, std::max(hRow, lastRowSize)), gRow, hFar);
        rows = subdividedPoints(rows, nz);
        const size_t firstQuad = m.quads.size();
        m.baseNodes = meshBand(m, band, coarse, ny, topIds, rows);
        const int nq = static_cast<int>(fineCount()) - 1;
        for (size_t q = firstQuad; q < m.quads.size(); ++q) {
            const int j = static_cast<int>((q - firstQuad) % nq);
            if (j == 0) m.leftEdgeQuads.push_back(static_cast<int>(q));
            if (j == nq - 1) m.rightEdgeQuads.push_back(static_cast<int>(q));
        }
    }

    // Sleeper: the ballast-top columns under it, rows up to its top.
    {
        const double half = 0.5 * d.sleeper.length;
        std::vector<int> cols;
        for (size_t j = 0; j < ballastTopIds.size(); ++j) {
            if (std::fabs(m.nodes[ballastTopIds[j]].x()) <= half + 1e-9) cols.push_back(int(j));
        }
        // At least two elements through the sleeper's height: a single fully integrated
        // trilinear hexahedron through a bending member locks in shear and is far too stiff.
        const std::vector<double> rows = subdividedPoints(
            uniformPoints(d.ballastTop(), d.ballastTop() + d.sleeper.height,
                          std::min(hRow, 0.5 * d.sleeper.height)),
            nz);
        const int nc = static_cast<int>(cols.size());
        std::vector<int> below(nc), current(nc);
        for (size_t i = 0; i < rows.size(); ++i) {
            for (int j = 0; j < nc; ++j) {
                current[j] = static_cast<int>(m.sleeperNodes.size());
                const Eigen::Vector2d& base = m.nodes[ballastTopIds[cols[j]]];
                m.sleeperNodes.emplace_back(base.x(), rows[i]);
                m.sleeperShared.push_back(i == 0 ? ballastTopIds[cols[j]] : -1);
            }
            if (i > 0) {
                for (int j = 0; j + 1 < nc; ++j)
                    m.sleeperQuads.push_back(
                        {{below[j], below[j + 1], current[j + 1], current[j]}, kSleeper});
            }
            below = current;
        }
        m.sleeperTopRow = current;
    }
    return m;
}

} // namespace trackbed::track
