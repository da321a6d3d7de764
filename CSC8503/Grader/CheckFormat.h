#pragma once
// Shared by the sections' checks: numbers and poses in words, the tolerances, and one comparison
// of what a student's ray test did against the oracle's answer.
//
// Tolerances: a distance or a point coordinate matches within 0.001 world units, or 0.01% of the
// distance beyond 10 units (the student's code is single precision). A miss must leave the
// RayCollision it was given exactly as it was (every field, bit for bit).
#include "CheckContext.h"
#include "Oracle.h"

#include "Quaternion.h"
#include "Ray.h"
#include "Vector3.h"

#include <string>

namespace NCL::CSC8503::Grader {
    std::string Num(double v);
    std::string Vec(const Oracle::Vec3& v);
    std::string Vec(const Maths::Vector3& v);
    Oracle::Vec3 ToOracle(const Maths::Vector3& v);
    Oracle::Ray ToOracle(const Ray& r);
    Oracle::Quat ToOracle(const Maths::Quaternion& q);
    // The float quaternion handed to the student for `degrees` about `axis`.
    Maths::Quaternion MakeRotation(const Oracle::Vec3& axis, double degrees);

    std::string RayText(const Ray& r);  // "ray from (0, 0, 0) along (0, 0, -1)"
    std::string SphereText(const Maths::Vector3& centre, float radius);
    std::string BoxText(const char* kind, const Maths::Vector3& centre, const Maths::Vector3& half);
    std::string OBBText(const Maths::Vector3& centre, const Maths::Vector3& half, const Oracle::Vec3& axis,
                        double degrees, const Maths::Quaternion& q);

    std::string ExpectedText(const Oracle::Hit& h);
    // What came back: the return value and the collision as it was afterwards.
    std::string GotText(bool returned, const RayCollision& after, const RayCollision& before);

    double DistanceTolerance(double t);
    bool Near(double got, double want, double tol);
    bool Near(const Maths::Vector3& got, const Oracle::Vec3& want, double tol);
    bool SameBits(const RayCollision& a, const RayCollision& b);

    // A collision "that must not change": every field set to values no test would write.
    RayCollision Sentinel();

    // How a hit from inside a solid may be answered (RayPrimitives.h's two documented rules).
    enum class InsideRule { Strict, NoHitOrZero };

    // Compares a ray test's answer with the oracle's; on a difference records the case on `ctx`
    // and returns false. `expected.hit` false: the test must return false and leave `before`
    // as it was. With InsideRule::NoHitOrZero a hit at distance 0 at the ray's origin is also
    // accepted where a miss is expected.
    bool CompareHit(CheckContext& ctx, const std::string& caseName, const Ray& r, const std::string& object,
                    const Oracle::Hit& expected, bool returned, const RayCollision& after, const RayCollision& before,
                    const std::string& note = "", InsideRule rule = InsideRule::Strict);
}
