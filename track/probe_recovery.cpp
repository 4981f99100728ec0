#include "track/probe_recovery.h"

#include "common/input_error.h"
#include "track/hexahedron_element.h"
#include "track/isotropic_elasticity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace trackbed::track {

ProbeLocation locatePoint(const TrackMesh& mesh, const Eigen::Vector3d& p) {
    ProbeLocation loc;
    for (size_t e = 0; e < mesh.hexahedra.size(); ++e) {
        const auto& h = mesh.hexahedra[e];
        Eigen::Vector3d lo = mesh.nodes[h.nodes[0]], hi = lo;
        for (int a = 1; a < 8; ++a) {
            lo = lo.cwiseMin(mesh.nodes[h.nodes[a]]);
            hi = hi.cwiseMax(mesh.nodes[h.nodes[a]]);
        }
        const double tol = 1e-9 * (hi - lo).norm();
        if ((p.array() < lo.array() - tol).any() || (p.array() > hi.array() + tol).any()) continue;
        HexNodes x;
        for (int a = 0; a < 8; ++a) x.row(a) = mesh.nodes[h.nodes[a]].transpose();
        Eigen::Vector3d xi;
        // 1e-7 in natural coordinates: a point on a shared face counts for both sides.
        if (hexNaturalCoordinates(x, p, xi) && xi.cwiseAbs().maxCoeff() <= 1.0 + 1e-7) {
            loc.elements.push_back(static_cast<int>(e));
            loc.natural.push_back(xi.cwiseMax(-1.0).cwiseMin(1.0));
        }
    }
    return loc;
}

namespace {

// Mean height of a hexahedron's nodes and its vertical extent.
struct VerticalExtent {
    double bottom, mid, top;
};
VerticalExtent verticalExtent(const TrackMesh& mesh, int element) {
    const Hexahedron& h = mesh.hexahedra[element];
    VerticalExtent v{1e300, 0.0, -1e300};
    for (int a = 0; a < 8; ++a) {
        const double z = mesh.nodes[h.nodes[a]].z();
        v.bottom = std::min(v.bottom, z);
        v.top = std::max(v.top, z);
        v.mid += z / 8.0;
    }
    return v;
}

// σ = D B u_e (or ε = B u_e when `strain`) at `natural` in `element`, scattered with `weight`
// into rows `row0 …` (one row for σzz only, six for the tensor).
void addStressRows(const TrackMesh& mesh, const TrackDescription& d, const DofMap& dofs,
                   int element, const Eigen::Vector3d& natural, double weight, int row,
                   bool zzOnly, std::vector<Eigen::Triplet<double>>& out, bool strain = false) {
    const Hexahedron& h = mesh.hexahedra[element];
    HexNodes x;
    for (int a = 0; a < 8; ++a) x.row(a) = mesh.nodes[h.nodes[a]].transpose();
    const Eigen::Matrix<double, 6, 24> b = hexStrainDisplacement(x, natural);
    const Eigen::Matrix<double, 6, 24> db =
        strain ? b : Eigen::Matrix<double, 6, 24>(isotropicElasticity(layerMaterial(d, h.layer)) * b);
    for (int a = 0; a < 8; ++a)
        for (int c = 0; c < 3; ++c) {
            const int dof = dofs.nodeDofs[h.nodes[a]][c];
            if (dof < 0) continue;
            if (zzOnly) {
                out.emplace_back(row, dof, weight * db(2, 3 * a + c));
            } else {
                for (int s = 0; s < 6; ++s) out.emplace_back(6 * row + s, dof, weight * db(s, 3 * a + c));
            }
        }
}

// σzz at `point` with `weight`, averaged over the hexahedra that contain it (the point may
// lie on a vertical face shared by neighbours along x or y). False if none contains it.
bool addZzAt(const TrackMesh& mesh, const TrackDescription& d, const DofMap& dofs,
             const Eigen::Vector3d& point, double weight, int row,
             std::vector<Eigen::Triplet<double>>& out) {
    const ProbeLocation loc = locatePoint(mesh, point);
    const double w = weight / static_cast<double>(std::max<size_t>(1, loc.elements.size()));
    for (size_t k = 0; k < loc.elements.size(); ++k)
        addStressRows(mesh, d, dofs, loc.elements[k], loc.natural[k], w, row, true, out);
    return !loc.elements.empty();
}

// The element holding `point` (the first found), or -1.
int elementAt(const TrackMesh& mesh, const Eigen::Vector3d& point) {
    const ProbeLocation loc = locatePoint(mesh, point);
    return loc.elements.empty() ? -1 : loc.elements[0];
}

} // namespace

void buildProbeRows(const TrackMesh& mesh, const TrackDescription& d, const DofMap& dofs,
                    FullModel& model) {
    using Triplet = Eigen::Triplet<double>;
    std::vector<Triplet> szz, stress, strain, disp;
    for (size_t p = 0; p < model.probes.size(); ++p) {
        const ProbePoint& probe = model.probes[p];
        const Eigen::Vector3d point(probe.x, probe.lateral, -probe.depth);
        const ProbeLocation loc = locatePoint(mesh, point);
        if (loc.elements.empty()) {
            char v[160];
            std::snprintf(v, sizeof v, "depth %.4g m, lateral %.4g m, x %.4g m", probe.depth,
                          probe.lateral, probe.x);
            throw InputError(InputLocation{"probe " + std::to_string(p), 0,
                                           probe.label.empty() ? "probe" : probe.label},
                             v, "a point inside the solid part of the model described by " +
                                    d.sourceFile);
        }
        // Full tensor: the element value at the point (mean over the elements that share it).
        const double w = 1.0 / static_cast<double>(loc.elements.size());
        for (size_t k = 0; k < loc.elements.size(); ++k)
            addStressRows(mesh, d, dofs, loc.elements[k], loc.natural[k], w, int(p), false, stress);
        for (size_t k = 0; k < loc.elements.size(); ++k)
            addStressRows(mesh, d, dofs, loc.elements[k], loc.natural[k], w, int(p), false, strain,
                          true);

        // σzz: a trilinear hexahedron's εzz is constant through its height, so the point value
        // is a staircase in depth. σzz is instead sampled at the mid-heights of the element
        // holding the point and of its vertical neighbour on the point's side (the element
        // centre is where a linear element's stress is most accurate: Zienkiewicz & Zhu,
        // superconvergent patch recovery, 1992) and interpolated linearly in z. σzz is the
        // traction on horizontal planes, continuous across layer interfaces, so the
        // interpolation may cross them. At the model's top or bottom the mid-height value is used.
        {
            // On an interface the point belongs to both sides: start from the lower element.
            int lower = loc.elements[0];
            for (int e : loc.elements)
                if (verticalExtent(mesh, e).mid < verticalExtent(mesh, lower).mid) lower = e;
            const VerticalExtent ext = verticalExtent(mesh, lower);
            const double gap = 1e-6 * (ext.top - ext.bottom);
            const bool upperHalf = point.z() >= ext.mid;
            const Eigen::Vector3d here(point.x(), point.y(), ext.mid);
            const int nbr = elementAt(mesh, Eigen::Vector3d(point.x(), point.y(),
                                                            upperHalf ? ext.top + gap : ext.bottom - gap));
            const double zNbr = nbr >= 0 ? verticalExtent(mesh, nbr).mid : ext.mid;
            const double t = nbr >= 0 ? (point.z() - ext.mid) / (zNbr - ext.mid) : 0.0; // in [0, 1]
            std::vector<Eigen::Triplet<double>> rows;
            bool ok = addZzAt(mesh, d, dofs, here, 1.0 - t, int(p), rows);
            if (ok && t > 0.0)
                ok = addZzAt(mesh, d, dofs, Eigen::Vector3d(point.x(), point.y(), zNbr), t, int(p), rows);
            if (ok) {
                szz.insert(szz.end(), rows.begin(), rows.end());
            } else { // not expected for points inside the solid; the point value then
                for (size_t k = 0; k < loc.elements.size(); ++k)
                    addStressRows(mesh, d, dofs, loc.elements[k], loc.natural[k], w, int(p), true, szz);
            }
        }
        // Displacement is continuous: any containing element gives the same interpolation.
        Eigen::Matrix<double, 8, 1> n;
        Eigen::Matrix<double, 8, 3> dn;
        hexShapeFunctions(loc.natural[0], n, dn);
        const Hexahedron& h0 = mesh.hexahedra[loc.elements[0]];
        for (int a = 0; a < 8; ++a)
            for (int c = 0; c < 3; ++c) {
                const int dof = dofs.nodeDofs[h0.nodes[a]][c];
                if (dof >= 0 && n[a] != 0.0) disp.emplace_back(int(3 * p + c), dof, n[a]);
            }
    }
    const int np = static_cast<int>(model.probes.size());
    model.probeStressZZ.resize(np, dofs.count);
    model.probeStressZZ.setFromTriplets(szz.begin(), szz.end());
    model.probeStress.resize(6 * np, dofs.count);
    model.probeStress.setFromTriplets(stress.begin(), stress.end());
    model.probeStrain.resize(6 * np, dofs.count);
    model.probeStrain.setFromTriplets(strain.begin(), strain.end());
    model.probeDisplacement.resize(3 * np, dofs.count);
    model.probeDisplacement.setFromTriplets(disp.begin(), disp.end());
}

} // namespace trackbed::track
