// Beyond the tutorial (optional): where the tutorial's own listings are wrong. Typed as printed
// they pass every required section and fail exactly these checks; each note says what goes wrong
// and what a fix looks like.
#include "Sections.h"
#include "ShapeCases.h"
#include "WorldCases.h"

namespace NCL::CSC8503::Grader {
    namespace {
        using Maths::Vector3;
        const Vector3 Origin(0, 0, 0);
        const Vector3 Forward(0, 0, -1);
    }

    SectionDef BeyondSection() {
        SectionDef s{"beyond", "Beyond the tutorial: where its own code is wrong", SectionKind::Beyond,
                     "GameWorld::Raycast, RaySphereIntersection, RayBoxIntersection, RayPlaneIntersection, "
                     "RayTriangleIntersection",
                     "The tutorial's listings, typed as printed, fail these checks: each note names the bug and a "
                     "fix.", {}};
        s.checks.push_back({"first-hit-copy", "first-hit mode returns the hit's point and distance", [](CheckContext& ctx) {
            Scene w;
            w.Sphere("aside", Vector3(5, 0, -10), 1);
            w.Sphere("ball", Vector3(0, 0, -10), 2);
            const Ray r(Origin, Forward);
            w.Cast(ctx, "one sphere on the ray, closestObject = false", r, false, w.Expected(r), std::nullopt,
                   "the tutorial's loop copies its empty accumulator (`closestCollision = collision;`) in first-hit "
                   "mode: the right node, but collidedAt (0, 0, 0) and rayDistance FLT_MAX. Copy thisCollision "
                   "instead.");
        }});
        s.checks.push_back({"inside-sphere", "a ray starting inside a sphere", [](CheckContext& ctx) {
            const char* note = "the listing subtracts the offset from the projection: from inside it gives a "
                               "negative distance (a point behind the origin) when the centre is ahead, and a miss "
                               "when it is behind. Fix: if the origin is inside (|origin - centre| < radius) "
                               "return false (this project's rule, as Unity and Box2D), or report distance 0 at the "
                               "origin (Jolt's, PhysX's); never a negative distance.";
            if (!SphereCase(ctx, "from outside", Ray(Origin, Forward), Vector3(0, 0, -10), 2)) return;
            if (!SphereCase(ctx, "from the centre", Ray(Vector3(0, 0, -10), Forward), Vector3(0, 0, -10), 2, note,
                            InsideRule::NoHitOrZero)) return;
            SphereCase(ctx, "from inside, the centre ahead", Ray(Vector3(0, 0, -9), Forward), Vector3(0, 0, -10), 2, note,
                       InsideRule::NoHitOrZero);
        }});
        s.checks.push_back({"box-leeway", "a ray passing 0.00005 outside a box misses", [](CheckContext& ctx) {
            const char* note = "the listing's epsilon of 0.0001 accepts points up to 0.0001 outside the box, so rays "
                               "that pass the box by are reported as hits. Fix: compare against boxMin and boxMax "
                               "without leeway (and miss at once when a direction component is 0 and the origin is "
                               "outside that slab).";
            const Vector3 c(5, 0, -10), h(1, 2, 3);
            if (!AABBCase(ctx, "on the +x face", Ray(Vector3(6, 0, 0), Forward), c, h)) return;
            if (!AABBCase(ctx, "parallel, 0.00005 beyond the +x face", Ray(Vector3(6.00005f, 0, 0), Forward), c, h, note)) return;
            AABBCase(ctx, "slanted, crossing the +z face's plane 0.00005 beyond the box", Ray(Vector3(5.30005f, 0, 0),
                     Vector3(0.1f, 0, -1)), c, h, note);
        }});
        s.checks.push_back({"plane-distance", "ray/plane sets rayDistance", [](CheckContext& ctx) {
            PlaneCase(ctx, "the floor y = -2 from above", Ray(Vector3(1, 5, 1), Vector3(1, -2, -1)), Vector3(0, 1, 0), 2, true,
                      "the tutorial's ray/plane code sets collidedAt only: rayDistance keeps whatever it held "
                      "(FLT_MAX), so a world query cannot compare it. Fix: collision.rayDistance = t.");
        }});
        s.checks.push_back({"plane-behind", "a plane behind the ray is not hit", [](CheckContext& ctx) {
            if (!PlaneCase(ctx, "the floor y = -2 from above, looking down", Ray(Vector3(1, 5, 1), Vector3(0, -1, 0)),
                           Vector3(0, 1, 0), 2, true)) return;
            PlaneCase(ctx, "the same floor, looking up", Ray(Vector3(1, 5, 1), Vector3(0, 1, 0)), Vector3(0, 1, 0), 2, true,
                      "the formula gives t < 0 for a plane behind the ray, and the tutorial's code returns that "
                      "point anyway. Fix: return false when t < 0.");
        }});
        s.checks.push_back({"triangle-behind", "a triangle behind the ray is not hit", [](CheckContext& ctx) {
            const Vector3 a(0, 0, -5), b(4, 0, -5), c(0, 4, -5);
            if (!TriangleCase(ctx, "ahead", Ray(Vector3(1, 1, 0), Forward), a, b, c)) return;
            TriangleCase(ctx, "the same triangle behind the origin", Ray(Vector3(1, 1, 0), Vector3(0, 0, 1)), a, b, c,
                         "a triangle test built on the tutorial's ray/plane inherits its acceptance of planes "
                         "behind the ray (and a distance measured as |point - origin| is never negative). Fix: "
                         "reject t < 0 in the plane step.");
        }});
        return s;
    }

    std::vector<SectionDef> AllSections() {
        std::vector<SectionDef> all;
        for (SectionDef& s : ShapeSections()) all.push_back(std::move(s));
        std::vector<SectionDef> world = WorldSections(), camera = CameraSections();
        all.push_back(std::move(world[0]));   // world (required)
        all.push_back(std::move(camera[0]));  // mouse (required, provided)
        for (SectionDef& s : TheorySections()) all.push_back(std::move(s));
        all.push_back(std::move(world[1]));   // layers
        all.push_back(std::move(camera[1]));  // sight
        all.push_back(std::move(camera[2]));  // debug lines
        all.push_back(BeyondSection());
        return all;
    }
}
