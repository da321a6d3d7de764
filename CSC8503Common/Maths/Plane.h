#pragma once
#include "Vector3.h"
#include "Vector4.h"

namespace NCL::Maths {
    // The plane Ax + By + Cz + D = 0 stored as a unit normal (A, B, C) and distance D: a point p is
    // on the plane when Dot(normal, p) + distance == 0, in front of it (the side the normal points
    // to) when positive, behind when negative.
    class Plane {
    public:
        Plane() = default;  // the plane y = 0, normal +Y
        // `normal` is normalised here and `distance` scaled with it, so (n, d) and (2n, 2d) give the
        // same plane. A zero normal leaves an invalid plane (IsValid() false).
        Plane(const Vector3& normal, float distance);

        // The plane through three points, normal by the right-hand rule (counter-clockwise a, b, c
        // seen from the front). Degenerate (collinear) points give an invalid plane.
        static Plane PlaneFromTri(const Vector3& a, const Vector3& b, const Vector3& c);
        // The plane through `point` with normal `normal`.
        static Plane PlaneFromPointNormal(const Vector3& point, const Vector3& normal);

        const Vector3& GetNormal() const { return normal; }
        float GetDistance() const { return distance; }
        Vector4 AsVector4() const { return {normal, distance}; }
        bool IsValid() const;

        // Signed distance of p from the plane (positive in front).
        float DistanceFromPlane(const Vector3& p) const { return Vector3::Dot(normal, p) + distance; }
        // True when p is in front of the plane or within `tolerance` behind it.
        bool PointInPlane(const Vector3& p, float tolerance = 0.0f) const { return DistanceFromPlane(p) >= -tolerance; }

    private:
        Vector3 normal{0.0f, 1.0f, 0.0f};
        float distance = 0.0f;
    };
}
