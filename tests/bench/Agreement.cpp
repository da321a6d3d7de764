#include "Agreement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace RaycastBench {
    namespace {
        // Tolerances for telling a real disagreement from an approximate one at distance t. Bullet's
        // sub-simplex cast reports hits on objects that the ray passes up to about 5e-4 t away; its GJK
        // cast misses box edges and corners by up to its 0.04 margin.
        double TieTolerance(double t) { return 1e-3 + 1e-4 * t; }
        double GrazeTolerance(double t) { return 0.05 + 5e-4 * t; }
        // Triangle tests that are not watertight (Embree's default) can miss a box entered this close
        // to one of its edges.
        double EdgeTolerance(double t) { return 1e-3 + 1e-4 * t; }
    }

    Agreement Compare(const Answers& a, const Answers& b, const std::vector<char>& inside, std::span<const Ray> rays,
                      std::span<const SceneObject> objects, int show, const char* what) {
        Agreement g;
        for (std::size_t i = 0; i < a.object.size(); ++i) {
            if (a.object[i] == -2 || b.object[i] == -2) {
                continue;
            }
            if (inside[i]) {
                ++g.excludedInside;
                continue;
            }
            ++g.compared;
            if (a.object[i] == b.object[i]) {
                ++g.same;
                g.identical += (a.object[i] < 0 || a.t[i] == b.t[i]) ? 1 : 0;
                continue;
            }
            auto gap = [&](int k) {
                return k < 0 ? 0.0 : static_cast<double>(ClosestApproach(objects[static_cast<std::size_t>(k)], rays[i], RayLength));
            };
            const bool bothHit = a.object[i] >= 0 && b.object[i] >= 0;
            const double ta = a.t[i], tb = b.t[i];
            // The answer nearer along the ray is the one the other engine passed over.
            const bool aNearer = b.object[i] < 0 || (a.object[i] >= 0 && ta < tb);
            const int nearer = aNearer ? a.object[i] : b.object[i];
            const double tNear = aNearer ? ta : tb;
            const double gNear = gap(nearer);
            const char* kind = "unexplained";
            if (bothHit && std::abs(ta - tb) <= TieTolerance(std::max(ta, tb))) {
                ++g.nearTies;
                kind = "near tie";
            } else if (std::abs(gNear) <= GrazeTolerance(tNear)) {
                ++g.grazing;
                kind = "grazing";
            } else if (EdgeDistance(objects[static_cast<std::size_t>(nearer)], rays[i], static_cast<float>(tNear)) <=
                       EdgeTolerance(tNear)) {
                ++g.edges;
                kind = "edge";
            } else if (tNear <= 0.05) {
                // Bullet's shapes carry a 0.04 collision margin: a ray starting that close to one is
                // treated as starting inside it, and the shape is not reported.
                ++g.nearOrigin;
                kind = "near origin";
            }
            if (show-- > 0) {
                const Vector3& p = rays[i].GetPosition();
                const Vector3& d = rays[i].GetDirection();
                std::fprintf(stderr, "%s: ray %zu (%.6g %.6g %.6g) dir (%.6g %.6g %.6g): object %d t %.7g (closest approach %.3g) "
                             "vs object %d t %.7g (closest approach %.3g): %s\n",
                             what, i, static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z),
                             static_cast<double>(d.x), static_cast<double>(d.y), static_cast<double>(d.z), a.object[i], ta,
                             gap(a.object[i]), b.object[i], tb, gap(b.object[i]), kind);
            }
        }
        return g;
    }
}
