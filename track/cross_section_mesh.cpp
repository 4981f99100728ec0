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

// Meshes one band. `columns` are the y positions on its top row, `topIds` the existing node
// ids there (−1: create). Returns the bottom row's node ids.
std::vector<int> meshBand(CrossSectionMesh& m, const Band& band, const std::vector<double>& columns,
                          const std::vector<int>& topIds, const std::vector<double>& rows) {
    const int nc = static_cast<int>(columns.size());
    std::vector<int> above(nc), current(nc);
    for (size_t i = 0; i < rows.size(); ++i) {
        for (int j = 0; j < nc; ++j) {
            if (i == 0 && topIds[j] >= 0) {
                current[j] = topIds[j];
            } else {
                current[j] = static_cast<int>(m.nodes.size());
                m.nodes.emplace_back(mappedY(band, columns[j], rows[i]), rows[i]);
            }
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
// ±outer; the new columns get id −1 (created by meshBand).
void addShoulders(std::vector<double>& columns, std::vector<int>& ids, double outer, double hFar,
                  double growth) {
    assert(columns.size() >= 2);
    const double inner = columns.back();
    if (outer <= inner + 1e-9) return;
    const double start = std::min(hFar, growth * (columns[columns.size() - 1] - columns[columns.size() - 2]));
    const std::vector<double> right = gradedPoints(inner, outer, start, growth, hFar);
    std::vector<double> merged;
    std::vector<int> mergedIds;
    for (auto it = right.rbegin(); it + 1 != right.rend(); ++it) {
        merged.push_back(-*it);
        mergedIds.push_back(-1);
    }
    merged.insert(merged.end(), columns.begin(), columns.end());
    mergedIds.insert(mergedIds.end(), ids.begin(), ids.end());
    for (size_t i = 1; i < right.size(); ++i) {
        merged.push_back(right[i]);
        mergedIds.push_back(-1);
    }
    columns = std::move(merged);
    ids = std::move(mergedIds);
}

} // namespace

CrossSectionMesh buildCrossSectionMesh(const TrackDescription& d) {
    assert(!d.layers.empty());
    CrossSectionMesh m;
    const double h = d.mesh.sizeUnderTrack, hFar = d.mesh.sizeFar, g = d.mesh.growth;
    const Layer& ballast = d.layers[0];

    // Ballast top: nodes at the centreline, the rail seats, the sleeper ends and the edges.
    std::vector<double> keys = {-0.5 * ballast.topWidth, -0.5 * d.sleeper.length,
                                -d.rail.lateralPosition, 0.0, d.rail.lateralPosition,
                                0.5 * d.sleeper.length, 0.5 * ballast.topWidth};
    std::vector<double> columns;
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
        if (keys[k + 1] - keys[k] < 1e-9) continue;
        appendUnique(columns, uniformPoints(keys[k], keys[k + 1], h));
    }
    std::vector<int> topIds(columns.size(), -1);
    std::vector<int> ballastTopIds;

    double zTop = d.ballastTop();
    double lastRowSize = h;
    std::vector<double> bottomColumns;
    std::vector<int> bottomIds;
    for (size_t k = 0; k < d.layers.size(); ++k) {
        const Layer& l = d.layers[k];
        Band band{zTop, zTop - l.thickness, 0.5 * l.topWidth, 0.5 * l.bottomWidth(),
                  static_cast<int>(k), std::min(0.5 * d.sleeper.length, 0.45 * l.topWidth)};
        if (k > 0) {
            // Inherit the band above's bottom row and add shoulder columns out to this top edge.
            columns = bottomColumns;
            topIds = bottomIds;
            addShoulders(columns, topIds, band.halfTop, hFar, g);
        }
        std::vector<double> rows =
            k == 0 ? uniformPoints(band.zBottom, band.zTop, h)
                   : gradedPoints(band.zTop, band.zBottom, std::min(hFar, std::max(h, lastRowSize)),
                                  g, hFar);
        if (k == 0) std::reverse(rows.begin(), rows.end()); // top to bottom
        lastRowSize = std::fabs(rows[rows.size() - 1] - rows[rows.size() - 2]) * g;
        const size_t firstNew = m.nodes.size();
        bottomIds = meshBand(m, band, columns, topIds, rows);
        if (k == 0) {
            // The ballast's top row was created first, in column order.
            for (size_t j = 0; j < columns.size(); ++j) ballastTopIds.push_back(int(firstNew + j));
        }
        bottomColumns.clear();
        for (int id : bottomIds) bottomColumns.push_back(m.nodes[id].x());
        zTop = band.zBottom;
    }

    // Foundation: vertical columns, out to its full width.
    {
        const double half = 0.5 * d.foundation.width;
        Band band{zTop, zTop - d.foundation.thickness, half, half, kFoundation, half};
        columns = bottomColumns;
        topIds = bottomIds;
        addShoulders(columns, topIds, half, hFar, g);
        std::vector<double> rows = gradedPoints(band.zTop, band.zBottom,
                                                std::min(hFar, std::max(h, lastRowSize)), g, hFar);
        const size_t firstQuad = m.quads.size();
        m.baseNodes = meshBand(m, band, columns, topIds, rows);
        const int nq = static_cast<int>(columns.size()) - 1;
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
        const std::vector<double> rows = uniformPoints(
            d.ballastTop(), d.ballastTop() + d.sleeper.height, std::min(h, 0.5 * d.sleeper.height));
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
