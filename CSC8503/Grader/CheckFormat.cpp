#include "CheckFormat.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace NCL::CSC8503::Grader {
    std::string Num(double v) {
        if (v == 0.0) v = 0.0;  // no "-0"
        if (std::isfinite(v) && std::fabs(v) >= 1e30) return v > 0 ? "FLT_MAX" : "-FLT_MAX";
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", v);
        return text;
    }
    std::string Vec(const Oracle::Vec3& v) { return "(" + Num(v.x) + ", " + Num(v.y) + ", " + Num(v.z) + ")"; }
    std::string Vec(const Maths::Vector3& v) { return Vec(ToOracle(v)); }
    Oracle::Vec3 ToOracle(const Maths::Vector3& v) { return {v.x, v.y, v.z}; }
    Oracle::Ray ToOracle(const Ray& r) {
        // The float direction the student's code sees, made unit again in double.
        return {ToOracle(r.GetPosition()), Oracle::Normalised(ToOracle(r.GetDirection()))};
    }
    Oracle::Quat ToOracle(const Maths::Quaternion& q) {
        const double n = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z + double(q.w) * q.w);
        return {q.x / n, q.y / n, q.z / n, q.w / n};
    }
    Maths::Quaternion MakeRotation(const Oracle::Vec3& axis, double degrees) {
        const Oracle::Quat q = Oracle::AxisAngle(axis, degrees);
        return {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z), static_cast<float>(q.w)};
    }

    std::string RayText(const Ray& r) {
        return "ray from " + Vec(r.GetPosition()) + " along " + Vec(r.GetDirection());
    }
    std::string SphereText(const Maths::Vector3& centre, float radius) {
        return "sphere at " + Vec(centre) + ", radius " + Num(radius);
    }
    std::string BoxText(const char* kind, const Maths::Vector3& centre, const Maths::Vector3& half) {
        return std::string(kind) + " at " + Vec(centre) + ", half size " + Vec(half);
    }
    std::string OBBText(const Maths::Vector3& centre, const Maths::Vector3& half, const Oracle::Vec3& axis,
                        double degrees, const Maths::Quaternion& q) {
        return "OBB at " + Vec(centre) + ", half size " + Vec(half) + ", rotated " + Num(degrees) + " degrees about " +
               Vec(axis) + " (orientation quaternion x, y, z, w = " + Num(q.x) + ", " + Num(q.y) + ", " + Num(q.z) +
               ", " + Num(q.w) + ")";
    }

    std::string ExpectedText(const Oracle::Hit& h) {
        if (!h.hit) return "no hit: returns false and leaves the RayCollision as it was";
        return "a hit: returns true, rayDistance " + Num(h.t) + ", collidedAt " + Vec(h.point) +
               " (surface normal " + Vec(h.normal) + ", not graded)";
    }

    std::string GotText(bool returned, const RayCollision& after, const RayCollision& before) {
        std::string s = returned ? "true" : "false";
        if (returned) {
            s += ", rayDistance " + Num(after.rayDistance) + ", collidedAt " + Vec(after.collidedAt);
            if (SameBits(after, before)) s += " (the RayCollision was not written)";
        } else if (!SameBits(after, before)) {
            s += ", but the RayCollision was changed: rayDistance " + Num(after.rayDistance) + " (was " +
                 Num(before.rayDistance) + "), collidedAt " + Vec(after.collidedAt) + " (was " + Vec(before.collidedAt) +
                 ")";
        }
        return s;
    }

    double DistanceTolerance(double t) { return 1e-3 * std::max(1.0, std::fabs(t) / 10.0); }
    bool Near(double got, double want, double tol) { return std::isfinite(got) && std::fabs(got - want) <= tol; }
    bool Near(const Maths::Vector3& got, const Oracle::Vec3& want, double tol) {
        return Near(got.x, want.x, tol) && Near(got.y, want.y, tol) && Near(got.z, want.z, tol);
    }
    bool SameBits(const RayCollision& a, const RayCollision& b) {
        return a.node == b.node && std::memcmp(&a.collidedAt, &b.collidedAt, sizeof a.collidedAt) == 0 &&
               std::memcmp(&a.normal, &b.normal, sizeof a.normal) == 0 &&
               std::memcmp(&a.rayDistance, &b.rayDistance, sizeof a.rayDistance) == 0;
    }

    RayCollision Sentinel() {
        RayCollision c;
        static int marker;
        c.node = &marker;
        c.collidedAt = Maths::Vector3(7.25f, -7.25f, 7.25f);
        c.normal = Maths::Vector3(0.5f, 0.5f, 0.5f);
        c.rayDistance = std::numeric_limits<float>::max();
        return c;
    }

    bool CompareHit(CheckContext& ctx, const std::string& caseName, const Ray& r, const std::string& object,
                    const Oracle::Hit& expected, bool returned, const RayCollision& after, const RayCollision& before,
                    const std::string& note, InsideRule rule) {
        bool ok;
        std::string want = ExpectedText(expected);
        if (expected.hit) {
            const double tol = DistanceTolerance(expected.t);
            ok = returned && Near(after.rayDistance, expected.t, tol) && Near(after.collidedAt, expected.point, tol);
        } else {
            ok = !returned && SameBits(after, before);
            if (rule == InsideRule::NoHitOrZero) {
                const double tol = DistanceTolerance(0);
                ok = ok || (returned && Near(after.rayDistance, 0.0, tol) &&
                            Near(after.collidedAt, ToOracle(r.GetPosition()), tol));
                want = "no hit (returns false, the RayCollision as it was), or a hit at rayDistance 0 at the ray's "
                       "origin " + Vec(r.GetPosition());
            }
        }
        if (ok) return true;
        return ctx.Fail({caseName, RayText(r), object, want, GotText(returned, after, before), note});
    }
}
