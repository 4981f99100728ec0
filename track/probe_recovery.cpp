#include "track/probe_recovery.h"

#include "common/input_error.h"
#include "track/hexahedron_element.h"
#include "track/isotropic_elasticity.h"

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

void buildProbeRows(const TrackMesh& mesh, const TrackDescription& d, const DofMap& dofs,
                    FullModel& model) {
    using Triplet = Eigen::Triplet<double>;
    std::vector<Triplet> szz, stress, disp;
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
        const double w = 1.0 / static_cast<double>(loc.elements.size());
        for (size_t k = 0; k < loc.elements.size(); ++k) {
            const Hexahedron& h = mesh.hexahedra[loc.elements[k]];
            HexNodes x;
            for (int a = 0; a < 8; ++a) x.row(a) = mesh.nodes[h.nodes[a]].transpose();
            const Eigen::Matrix<double, 6, 24> db =
                isotropicElasticity(layerMaterial(d, h.layer)) * hexStrainDisplacement(x, loc.natural[k]);
            for (int a = 0; a < 8; ++a)
                for (int c = 0; c < 3; ++c) {
                    const int dof = dofs.nodeDofs[h.nodes[a]][c];
                    if (dof < 0) continue;
                    for (int s = 0; s < 6; ++s)
                        stress.emplace_back(int(6 * p + s), dof, w * db(s, 3 * a + c));
                    szz.emplace_back(int(p), dof, w * db(2, 3 * a + c));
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
    model.probeDisplacement.resize(3 * np, dofs.count);
    model.probeDisplacement.setFromTriplets(disp.begin(), disp.end());
}

} // namespace trackbed::track
