// The required shape sections: RayIntersection's dispatch, ray/sphere, ray/AABB (with
// RayBoxIntersection) and ray/OBB. Every check holds at least one case that must hit, so that a
// function still returning false fails every check.
#include "Sections.h"
#include "ShapeCases.h"

#include <cmath>
#include <memory>

namespace NCL::CSC8503::Grader {
    namespace {
        namespace CD = NCL::CSC8503::Exercise::CollisionDetection;
        using Maths::Vector3;
        const Vector3 Forward(0, 0, -1);

        // RayIntersection on `o`, against the oracle's answer for its volume `want`.
        bool ObjectCase(CheckContext& ctx, const std::string& name, const Ray& r, GameObject& o,
                        const std::string& object, const Oracle::Hit& want) {
            RayCollision c = Sentinel();
            const RayCollision before = c;
            ctx.Calling("RayIntersection");
            const bool got = CD::RayIntersection(r, o, c);
            return CompareHit(ctx, name, r, object, want, got, c, before);
        }

        SectionDef Dispatch() {
            SectionDef s{"dispatch", "CollisionDetection::RayIntersection", SectionKind::Required, "RayIntersection",
                         "The object's volume type picks the test; the object's Transform gives the pose.", {}};
            s.checks.push_back({"sphere", "a GameObject with a SphereVolume is tested as a sphere", [](CheckContext& ctx) {
                GameObject o("ball");
                o.GetTransform().SetPosition(Vector3(0, 0, -10));
                o.SetBoundingVolume(std::make_unique<SphereVolume>(2.0f));
                const Ray r(Vector3(0, 0, 0), Forward);
                ObjectCase(ctx, "sphere object straight ahead", r, o, "GameObject 'ball': " + SphereText(Vector3(0, 0, -10), 2),
                           Oracle::Sphere(ToOracle(r), {0, 0, -10}, 2));
            }});
            s.checks.push_back({"aabb", "a GameObject with an AABBVolume is tested as an AABB", [](CheckContext& ctx) {
                GameObject o("crate");
                o.GetTransform().SetPosition(Vector3(3, 0, -10));
                o.SetBoundingVolume(std::make_unique<AABBVolume>(Vector3(1, 1, 1)));
                const Ray r(Vector3(3, 0.5f, 0), Forward);
                ObjectCase(ctx, "AABB object ahead", r, o, "GameObject 'crate': " + BoxText("AABB", Vector3(3, 0, -10), Vector3(1, 1, 1)),
                           Oracle::Box(ToOracle(r), {3, 0, -10}, {1, 1, 1}));
            }});
            s.checks.push_back({"obb", "a GameObject with an OBBVolume is tested as a rotated box", [](CheckContext& ctx) {
                // Half size (3, 1, 1) turned 90 degrees about Y: in the world it is 1 wide in x and
                // 3 deep in z, whichever way it turned; as an unrotated box it would be the reverse.
                GameObject o("plank");
                o.GetTransform().SetPosition(Vector3(0, 0, -10)).SetOrientation(MakeRotation({0, 1, 0}, 90));
                o.SetBoundingVolume(std::make_unique<OBBVolume>(Vector3(3, 1, 1)));
                const Oracle::Quat q = ToOracle(o.GetTransform().GetWorldOrientation());
                const std::string what = "GameObject 'plank': " + OBBText(Vector3(0, 0, -10), Vector3(3, 1, 1), {0, 1, 0}, 90,
                                                                           o.GetTransform().GetWorldOrientation());
                const Ray front(Vector3(0, 0, 0), Forward);
                if (!ObjectCase(ctx, "straight at the plank's end (3 deep after the turn)", front, o, what,
                                Oracle::OrientedBox(ToOracle(front), {0, 0, -10}, q, {3, 1, 1}))) return;
                const Ray beside(Vector3(2, 0, 0), Forward);
                ObjectCase(ctx, "2 to the side (the turned plank is 1 wide)", beside, o, what,
                           Oracle::OrientedBox(ToOracle(beside), {0, 0, -10}, q, {3, 1, 1}));
            }});
            s.checks.push_back({"no-volume", "an object without a volume is never hit", [](CheckContext& ctx) {
                GameObject o("ghost");
                o.GetTransform().SetPosition(Vector3(0, 0, -10));
                const Ray r(Vector3(0, 0, 0), Forward);
                if (!ObjectCase(ctx, "object without a volume, straight ahead", r, o,
                                "GameObject 'ghost' at (0, 0, -10) without a bounding volume", Oracle::Hit{})) return;
                o.SetBoundingVolume(std::make_unique<SphereVolume>(1.0f));
                ObjectCase(ctx, "the same object given a SphereVolume", r, o,
                           "GameObject 'ghost': " + SphereText(Vector3(0, 0, -10), 1), Oracle::Sphere(ToOracle(r), {0, 0, -10}, 1));
            }});
            return s;
        }

        SectionDef Sphere() {
            SectionDef s{"sphere", "Ray / Sphere Intersection Code", SectionKind::Required, "RaySphereIntersection",
                         "The centre comes from the Transform, the radius from the SphereVolume; the hit is the "
                         "nearer crossing, in world space.", {}};
            s.checks.push_back({"hit", "a sphere ahead is hit at its near surface", [](CheckContext& ctx) {
                if (!SphereCase(ctx, "through the centre", Ray(Vector3(0, 0, 0), Forward), Vector3(0, 0, -10), 2)) return;
                if (!SphereCase(ctx, "1 off the centre", Ray(Vector3(1, 0, 0), Forward), Vector3(0, 0, -10), 2)) return;
                SphereCase(ctx, "a slanted ray towards a sphere far from the origin",
                           Ray(Vector3(5, 5, 5), Vector3(15, -8, 2)), Vector3(20, -3, 7), 1.5f);
            }});
            s.checks.push_back({"beside", "a ray passing just outside the radius misses", [](CheckContext& ctx) {
                if (!SphereCase(ctx, "0.01 inside the radius", Ray(Vector3(1.99f, 0, 0), Forward), Vector3(0, 0, -10), 2)) return;
                SphereCase(ctx, "0.01 outside the radius", Ray(Vector3(2.01f, 0, 0), Forward), Vector3(0, 0, -10), 2);
            }});
            s.checks.push_back({"behind", "a sphere behind the ray's origin is not hit", [](CheckContext& ctx) {
                if (!SphereCase(ctx, "sphere ahead", Ray(Vector3(0, 0, 0), Vector3(0, 0, 1)), Vector3(0, 0, 10), 2)) return;
                SphereCase(ctx, "the same sphere behind the origin", Ray(Vector3(0, 0, 0), Forward), Vector3(0, 0, 10), 2,
                           "the projection of the centre on the ray is negative: the sphere is behind");
            }});
            s.checks.push_back({"grazing", "a ray touching the sphere (tangent) hits it", [](CheckContext& ctx) {
                SphereCase(ctx, "tangent at exactly the radius", Ray(Vector3(2, 0, 0), Forward), Vector3(0, 0, -10), 2,
                           "closest approach = radius: the ray touches the sphere at one point");
            }});
            s.checks.push_back({"pose", "the centre is the Transform's position and the radius the volume's", [](CheckContext& ctx) {
                if (!SphereCase(ctx, "sphere far from the origin", Ray(Vector3(101, 50, 0), Forward), Vector3(100, 50, -30), 3)) return;
                SphereCase(ctx, "a small sphere", Ray(Vector3(-4, 2.25f, 8), Vector3(0, 0, -1)), Vector3(-4, 2, 1), 0.5f);
            }});
            return s;
        }

        SectionDef AABB() {
            SectionDef s{"aabb", "Ray / AABB Intersection Code", SectionKind::Required,
                         "RayBoxIntersection, RayAABBIntersection",
                         "The reduced test: for each axis the face the ray approaches, the furthest of the three "
                         "planes, then the point checked against the box.", {}};
            static const Vector3 c(5, 0, -10), h(1, 2, 3);
            s.checks.push_back({"faces", "each of the six faces is hit from outside", [](CheckContext& ctx) {
                const Ray rays[] = {Ray(Vector3(5, 0, 0), Vector3(0, 0, -1)), Ray(Vector3(5, 0, -20), Vector3(0, 0, 1)),
                                    Ray(Vector3(-5, 0, -10), Vector3(1, 0, 0)), Ray(Vector3(15, 0, -10), Vector3(-1, 0, 0)),
                                    Ray(Vector3(5, 10, -10), Vector3(0, -1, 0)), Ray(Vector3(5, -10, -10), Vector3(0, 1, 0))};
                const char* names[] = {"the +z face", "the -z face", "the -x face", "the +x face", "the +y face", "the -y face"};
                for (int i = 0; i < 6; ++i) {
                    if (!AABBCase(ctx, names[i], rays[i], c, h)) return;
                }
            }});
            s.checks.push_back({"oblique", "a slanted ray enters through the furthest of the three planes", [](CheckContext& ctx) {
                if (!AABBCase(ctx, "slanted, entering through the top", Ray(Vector3(2, 6, -4), Vector3(3, -6, -6)), c, h)) return;
                AABBCase(ctx, "slanted, entering through the side", Ray(Vector3(-1, 1, -12), Vector3(6, -1, 1)), c, h);
            }});
            s.checks.push_back({"parallel", "a ray parallel to a slab hits inside it and misses outside it", [](CheckContext& ctx) {
                if (!AABBCase(ctx, "parallel to the x and y slabs, inside both", Ray(Vector3(5.5f, 1.5f, 0), Forward), c, h)) return;
                AABBCase(ctx, "parallel to the x slab, 0.5 outside it", Ray(Vector3(6.5f, 0, 0), Forward), c, h,
                         "direction x is 0 and the origin's x is outside [4, 6]: the ray can never enter");
            }});
            s.checks.push_back({"behind", "a box behind the ray's origin is not hit", [](CheckContext& ctx) {
                if (!AABBCase(ctx, "box ahead", Ray(Vector3(5, 0, 0), Forward), c, h)) return;
                if (!AABBCase(ctx, "the same box behind the origin", Ray(Vector3(5, 0, 0), Vector3(0, 0, 1)), c, h,
                              "every plane is at a negative t")) return;
                AABBCase(ctx, "a thin box just behind the origin", Ray(Vector3(0, 0, 0), Forward), Vector3(0, 0, 0.6f),
                         Vector3(1, 1, 0.25f), "its faces are at t = -0.35 and -0.85: behind, however near");
            }});
            s.checks.push_back({"outside", "a plane crossing outside the box is no hit", [](CheckContext& ctx) {
                if (!AABBCase(ctx, "dipping onto the +z face", Ray(Vector3(5, 2.5f, 0), Vector3(0, -0.3f, -1)), c, h)) return;
                AABBCase(ctx, "crossing the z = -7 plane above the box", Ray(Vector3(5, 10, 0), Vector3(0, -0.3f, -1)), c, h,
                         "the furthest plane's point is at y = 7.9, outside the box's [-2, 2]");
            }});
            s.checks.push_back({"inside", "a ray starting inside the box does not hit it", [](CheckContext& ctx) {
                if (!AABBCase(ctx, "from outside", Ray(Vector3(5, 0, 0), Forward), c, h)) return;
                AABBCase(ctx, "from the box's centre", Ray(c, Forward), c, h,
                         "the rule: a ray starting inside a solid does not hit it (or hits at distance 0)",
                         InsideRule::NoHitOrZero);
            }});
            s.checks.push_back({"grazing", "a ray along a face or an edge hits", [](CheckContext& ctx) {
                if (!AABBCase(ctx, "in the plane of the +x face", Ray(Vector3(6, 0, 0), Forward), c, h)) return;
                AABBCase(ctx, "along the edge x = 6, y = 2", Ray(Vector3(6, 2, 0), Forward), c, h);
            }});
            s.checks.push_back({"box", "RayBoxIntersection takes the box's centre and half size", [](CheckContext& ctx) {
                if (!BoxCase(ctx, "a small box", Ray(Vector3(-3, 1, 10), Forward), Vector3(-3, 1, 4), Vector3(0.5f, 0.5f, 0.5f))) return;
                BoxCase(ctx, "a flat box, slanted ray", Ray(Vector3(0, 5, 0), Vector3(0.2f, -1, -0.1f)), Vector3(0.5f, 0, -0.25f),
                        Vector3(2, 0.25f, 2));
            }});
            return s;
        }

        SectionDef OBB() {
            SectionDef s{"obb", "OBB intersection (the RayOBBIntersection listing)", SectionKind::Required, "RayOBBIntersection",
                         "The ray goes into the box's frame (subtract the position, rotate by the conjugate, the "
                         "INVERSE orientation), the box test runs at the origin, and the point comes back (rotate "
                         "by the orientation, add the position).", {}};
            s.checks.push_back({"unrotated", "an unrotated OBB is hit as an AABB", [](CheckContext& ctx) {
                OBBCase(ctx, "identity orientation", Ray(Vector3(0.5f, 0.5f, 0), Forward), Vector3(0, 0, -10), Vector3(1, 2, 3),
                        {0, 0, 1}, 0);
            }});
            s.checks.push_back({"rotated", "a long box turned 45 degrees is hit where it lies now", [](CheckContext& ctx) {
                const char* note = "turned +45 degrees about Z the long axis runs along (1, 1); turned the other way "
                                   "it would run along (1, -1)";
                if (!OBBCase(ctx, "along the turned long axis", Ray(Vector3(1.5f, 1.5f, 0), Forward), Vector3(0, 0, -10),
                             Vector3(3, 0.5f, 0.5f), {0, 0, 1}, 45, note)) return;
                OBBCase(ctx, "where the box would be if turned the other way", Ray(Vector3(1.5f, -1.5f, 0), Forward),
                        Vector3(0, 0, -10), Vector3(3, 0.5f, 0.5f), {0, 0, 1}, 45, note);
            }});
            s.checks.push_back({"inverse", "the hit point follows the box's rotation, not its inverse", [](CheckContext& ctx) {
                const char* note = "turned 30 degrees about Y, the box's +x end moves towards -z: rotated the wrong "
                                   "way the distances of these two rays swap";
                if (!OBBCase(ctx, "towards the box's +x end", Ray(Vector3(1, 0, 0), Forward), Vector3(0, 0, -10),
                             Vector3(2, 0.5f, 0.5f), {0, 1, 0}, 30, note)) return;
                OBBCase(ctx, "towards the box's -x end", Ray(Vector3(-1, 0, 0), Forward), Vector3(0, 0, -10),
                        Vector3(2, 0.5f, 0.5f), {0, 1, 0}, 30, note);
            }});
            s.checks.push_back({"tilted", "a box rotated about a tilted axis, far from the origin", [](CheckContext& ctx) {
                if (!OBBCase(ctx, "at the centre", Ray(Vector3(0, 0, 0), Vector3(3, -2, -15)), Vector3(3, -2, -15),
                             Vector3(1, 2, 0.5f), {1, 1, 0}, 40)) return;
                if (!OBBCase(ctx, "off the centre", Ray(Vector3(0, 0, 0), Vector3(3.6f, -1.2f, -15)), Vector3(3, -2, -15),
                             Vector3(1, 2, 0.5f), {1, 1, 0}, 40)) return;
                OBBCase(ctx, "a box far away", Ray(Vector3(50.5f, 20, 0), Forward), Vector3(50, 20, -30), Vector3(2, 1, 1.5f),
                        {0, 1, 1}, 60, "the point must come back to WORLD space: rotated and moved by the box's pose");
            }});
            s.checks.push_back({"inside", "a ray starting inside a rotated box does not hit it", [](CheckContext& ctx) {
                if (!OBBCase(ctx, "from outside", Ray(Vector3(0, 0, 0), Forward), Vector3(0, 0, -10), Vector3(1, 2, 3),
                             {1, 0, 1}, 35)) return;
                OBBCase(ctx, "from the box's centre", Ray(Vector3(0, 0, -10), Vector3(1, 1, 0)), Vector3(0, 0, -10),
                        Vector3(1, 2, 3), {1, 0, 1}, 35, "the rule: a ray starting inside a solid does not hit it (or hits at distance 0)",
                        InsideRule::NoHitOrZero);
            }});
            return s;
        }
    }

    std::vector<SectionDef> ShapeSections() { return {Dispatch(), Sphere(), AABB(), OBB()}; }
}
