// From the theory (optional): ray/plane and ray/triangle. The plane section grades the point
// only: the tutorial's formula gives collidedAt; its distance, and planes and triangles behind the
// ray, are graded in "beyond the tutorial".
#include "Sections.h"
#include "ShapeCases.h"

namespace NCL::CSC8503::Grader {
    namespace {
        using Maths::Vector3;
        const Vector3 Origin(0, 0, 0);

        SectionDef PlaneSection() {
            SectionDef s{"plane", "Ray / Plane Intersections (from the theory)", SectionKind::Theory, "RayPlaneIntersection",
                         "t = -(Dot(origin, n) + d) / Dot(direction, n), the point origin + t direction; a ray "
                         "parallel to the plane never meets it.", {}};
            s.checks.push_back({"front", "a ray towards the plane's front meets it", [](CheckContext& ctx) {
                if (!PlaneCase(ctx, "the floor y = -2 from above", Ray(Vector3(1, 5, 1), Vector3(0, -1, 0)), Vector3(0, 1, 0), 2, false)) return;
                PlaneCase(ctx, "a slanted ray", Ray(Vector3(1, 5, 1), Vector3(1, -2, -1)), Vector3(0, 1, 0), 2, false);
            }});
            s.checks.push_back({"back", "a plane is met from behind too (two-sided)", [](CheckContext& ctx) {
                PlaneCase(ctx, "the floor y = -2 from below", Ray(Vector3(0, -6, 0), Vector3(0.5f, 1, 0)), Vector3(0, 1, 0), 2, false);
            }});
            s.checks.push_back({"tilted", "a tilted plane, not through the origin", [](CheckContext& ctx) {
                PlaneCase(ctx, "normal (1, 1, 1), distance -6", Ray(Vector3(0, 0, 0), Vector3(0.2f, 0.3f, 1)), Vector3(1, 1, 1),
                          -6, false);
            }});
            s.checks.push_back({"parallel", "a ray parallel to the plane misses", [](CheckContext& ctx) {
                if (!PlaneCase(ctx, "towards the plane x = 4", Ray(Origin, Vector3(1, 0, 0)), Vector3(1, 0, 0), -4, false)) return;
                PlaneCase(ctx, "along the plane x = 4's direction", Ray(Origin, Vector3(0, 0.6f, 0.8f)), Vector3(1, 0, 0), -4, false,
                          "Dot(direction, normal) is 0: no crossing (and no division by zero)");
            }});
            return s;
        }

        SectionDef TriangleSection() {
            SectionDef s{"triangle", "Ray / Triangles (from the theory)", SectionKind::Theory, "RayTriangleIntersection",
                         "The triangle's plane, then the point kept only inside the three edge planes (edges "
                         "included); both sides count.", {}};
            static const Vector3 a(0, 0, -5), b(4, 0, -5), c(0, 4, -5);  // counter-clockwise seen from +z
            s.checks.push_back({"inside", "a ray through the triangle hits it", [](CheckContext& ctx) {
                if (!TriangleCase(ctx, "through the middle", Ray(Vector3(1, 1, 0), Vector3(0, 0, -1)), a, b, c)) return;
                TriangleCase(ctx, "slanted, a triangle off the axes", Ray(Vector3(0, 0, 0), Vector3(1, 1, -1)), Vector3(2, -1, -6),
                             Vector3(6, 3, -2), Vector3(1, 5, -4));
            }});
            s.checks.push_back({"edges", "a ray just outside each edge misses", [](CheckContext& ctx) {
                if (!TriangleCase(ctx, "just inside the slanted edge", Ray(Vector3(1.9f, 1.9f, 0), Vector3(0, 0, -1)), a, b, c)) return;
                if (!TriangleCase(ctx, "just outside the slanted edge", Ray(Vector3(2.1f, 2.1f, 0), Vector3(0, 0, -1)), a, b, c)) return;
                if (!TriangleCase(ctx, "just outside the edge y = 0", Ray(Vector3(1, -0.1f, 0), Vector3(0, 0, -1)), a, b, c)) return;
                TriangleCase(ctx, "just outside the edge x = 0", Ray(Vector3(-0.1f, 1, 0), Vector3(0, 0, -1)), a, b, c);
            }});
            s.checks.push_back({"back", "the back face is hit too", [](CheckContext& ctx) {
                TriangleCase(ctx, "from behind (z < -5)", Ray(Vector3(1, 1, -10), Vector3(0, 0, 1)), a, b, c);
            }});
            return s;
        }
    }

    std::vector<SectionDef> TheorySections() { return {PlaneSection(), TriangleSection()}; }
}
