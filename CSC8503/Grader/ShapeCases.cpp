#include "ShapeCases.h"

namespace NCL::CSC8503::Grader {
    namespace CD = NCL::CSC8503::Exercise::CollisionDetection;
    using Maths::Quaternion;
    using Maths::Vector3;

    Transform Pose(const Vector3& position, const Quaternion& orientation) {
        Transform t;
        t.SetPosition(position);
        t.SetOrientation(orientation);
        return t;
    }

    bool SphereCase(CheckContext& ctx, const std::string& name, const Ray& r, const Vector3& centre, float radius,
                    const std::string& note, InsideRule rule) {
        const Transform t = Pose(centre);
        const SphereVolume v(radius);
        const Oracle::Hit want = Oracle::Sphere(ToOracle(r), ToOracle(centre), radius);
        RayCollision c = Sentinel();
        const RayCollision before = c;
        ctx.Calling("RaySphereIntersection");
        const bool got = CD::RaySphereIntersection(r, t, v, c);
        return CompareHit(ctx, name, r, SphereText(centre, radius), want, got, c, before, note, rule);
    }

    bool BoxCase(CheckContext& ctx, const std::string& name, const Ray& r, const Vector3& centre, const Vector3& half,
                 const std::string& note, InsideRule rule) {
        const Oracle::Hit want = Oracle::Box(ToOracle(r), ToOracle(centre), ToOracle(half));
        RayCollision c = Sentinel();
        const RayCollision before = c;
        ctx.Calling("RayBoxIntersection");
        const bool got = CD::RayBoxIntersection(r, centre, half, c);
        return CompareHit(ctx, name, r, "RayBoxIntersection(r, boxPos " + Vec(centre) + ", boxSize " + Vec(half) + ")",
                          want, got, c, before, note, rule);
    }

    bool AABBCase(CheckContext& ctx, const std::string& name, const Ray& r, const Vector3& centre, const Vector3& half,
                  const std::string& note, InsideRule rule) {
        const Transform t = Pose(centre);
        const AABBVolume v(half);
        const Oracle::Hit want = Oracle::Box(ToOracle(r), ToOracle(centre), ToOracle(half));
        RayCollision c = Sentinel();
        const RayCollision before = c;
        ctx.Calling("RayAABBIntersection");
        const bool got = CD::RayAABBIntersection(r, t, v, c);
        return CompareHit(ctx, name, r, BoxText("AABB", centre, half), want, got, c, before, note, rule);
    }

    bool OBBCase(CheckContext& ctx, const std::string& name, const Ray& r, const Vector3& centre, const Vector3& half,
                 const Oracle::Vec3& axis, double degrees, const std::string& note, InsideRule rule) {
        const Transform t = Pose(centre, MakeRotation(axis, degrees));
        const OBBVolume v(half);
        const Oracle::Hit want =
            Oracle::OrientedBox(ToOracle(r), ToOracle(centre), ToOracle(t.GetWorldOrientation()), ToOracle(half));
        RayCollision c = Sentinel();
        const RayCollision before = c;
        ctx.Calling("RayOBBIntersection");
        const bool got = CD::RayOBBIntersection(r, t, v, c);
        return CompareHit(ctx, name, r, OBBText(centre, half, axis, degrees, t.GetWorldOrientation()), want, got, c,
                          before, note, rule);
    }

    bool PlaneCase(CheckContext& ctx, const std::string& name, const Ray& r, const Vector3& normal, float distance,
                   bool gradeDistance, const std::string& note) {
        const Maths::Plane p(normal, distance);
        const Oracle::Hit want = Oracle::Plane(ToOracle(r), ToOracle(p.GetNormal()), p.GetDistance());
        RayCollision c = Sentinel();
        const RayCollision before = c;
        ctx.Calling("RayPlaneIntersection");
        const bool got = CD::RayPlaneIntersection(r, p, c);
        const std::string object = "plane with normal " + Vec(p.GetNormal()) + " and distance " +
                                   Num(p.GetDistance()) + " (Dot(normal, x) + distance = 0)";
        if (gradeDistance || !want.hit) {
            return CompareHit(ctx, name, r, object, want, got, c, before, note);
        }
        // The point only: the tutorial's formula gives collidedAt and nothing else.
        const double tol = DistanceTolerance(want.t);
        if (got && Near(c.collidedAt, want.point, tol)) return true;
        return ctx.Fail({name, RayText(r), object,
                         "a hit: returns true, collidedAt " + Vec(want.point) + " (rayDistance " + Num(want.t) +
                             ", graded in 'beyond the tutorial')",
                         GotText(got, c, before), note});
    }

    bool TriangleCase(CheckContext& ctx, const std::string& name, const Ray& r, const Vector3& a, const Vector3& b,
                      const Vector3& cc, const std::string& note) {
        const Oracle::Hit want = Oracle::Triangle(ToOracle(r), ToOracle(a), ToOracle(b), ToOracle(cc));
        RayCollision c = Sentinel();
        const RayCollision before = c;
        ctx.Calling("RayTriangleIntersection");
        const bool got = CD::RayTriangleIntersection(r, a, b, cc, c);
        return CompareHit(ctx, name, r, "triangle " + Vec(a) + ", " + Vec(b) + ", " + Vec(cc), want, got, c, before,
                          note);
    }
}
