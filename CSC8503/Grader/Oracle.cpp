#include "Oracle.h"

#include <algorithm>
#include <limits>

namespace NCL::CSC8503::Grader::Oracle {
    namespace {
        constexpr double Pi = 3.14159265358979323846;
        double Radians(double degrees) { return degrees * Pi / 180.0; }

        Vec3 RotX(Vec3 v, double degrees) {
            const double c = std::cos(Radians(degrees)), s = std::sin(Radians(degrees));
            return {v.x, v.y * c - v.z * s, v.y * s + v.z * c};
        }
        Vec3 RotY(Vec3 v, double degrees) {
            const double c = std::cos(Radians(degrees)), s = std::sin(Radians(degrees));
            return {v.x * c + v.z * s, v.y, -v.x * s + v.z * c};
        }
    }

    Quat AxisAngle(Vec3 axis, double degrees) {
        const Vec3 u = Normalised(axis);
        const double half = Radians(degrees) / 2.0;
        const double s = std::sin(half);
        return {u.x * s, u.y * s, u.z * s, std::cos(half)};
    }

    Vec3 Rotate(const Quat& q, Vec3 v) {
        const Vec3 u{q.x, q.y, q.z};
        const Vec3 uv = Cross(u, v);
        return v + uv * (2.0 * q.w) + Cross(u, uv) * 2.0;
    }

    Quat Conjugate(const Quat& q) { return {-q.x, -q.y, -q.z, q.w}; }

    Hit Sphere(const Ray& r, Vec3 centre, double radius) {
        // |m + t d|^2 = r^2 with m = origin - centre: t^2 + 2 b t + c = 0, b = m.d, c = m.m - r^2.
        const Vec3 m = r.origin - centre;
        const double b = Dot(m, r.dir);
        const double c = Dot(m, m) - radius * radius;
        const double disc = b * b - c;
        Hit h;
        if (c < 0.0 || disc < 0.0) {
            return h;  // starts inside, or the line passes the sphere by
        }
        const double t = -b - std::sqrt(disc);
        if (t < 0.0) {
            return h;  // behind the origin
        }
        h.hit = true;
        h.t = t;
        h.point = r.origin + r.dir * t;
        h.normal = Normalised(h.point - centre);
        return h;
    }

    Hit Box(const Ray& r, Vec3 centre, Vec3 half) {
        double tNear = -std::numeric_limits<double>::infinity();
        double tFar = std::numeric_limits<double>::infinity();
        int nearAxis = -1;
        double nearSign = 0;
        for (int i = 0; i < 3; ++i) {
            const double lo = centre[i] - half[i], hi = centre[i] + half[i];
            if (r.dir[i] == 0.0) {
                if (r.origin[i] < lo || r.origin[i] > hi) {
                    return {};  // parallel to this slab and outside it
                }
                continue;
            }
            double t0 = (lo - r.origin[i]) / r.dir[i];
            double t1 = (hi - r.origin[i]) / r.dir[i];
            double sign = -1.0;  // entering through the low face: outward normal -axis
            if (t0 > t1) {
                std::swap(t0, t1);
                sign = 1.0;
            }
            if (t0 > tNear) {
                tNear = t0;
                nearAxis = i;
                nearSign = sign;
            }
            tFar = std::min(tFar, t1);
        }
        Hit h;
        if (nearAxis < 0 || tNear > tFar || tNear < 0.0) {
            return h;  // no entry, the slabs do not overlap, or the entry is behind (inside too)
        }
        h.hit = true;
        h.t = tNear;
        h.point = r.origin + r.dir * tNear;
        h.normal[nearAxis] = nearSign;
        return h;
    }

    Hit OrientedBox(const Ray& r, Vec3 centre, const Quat& q, Vec3 half) {
        const Quat inv = Conjugate(q);
        const Ray local{Rotate(inv, r.origin - centre), Rotate(inv, r.dir)};
        Hit h = Box(local, Vec3{}, half);
        if (h.hit) {
            h.point = Rotate(q, h.point) + centre;
            h.normal = Rotate(q, h.normal);
        }
        return h;
    }

    Hit Plane(const Ray& r, Vec3 n, double d) {
        const double dn = Dot(r.dir, n);
        Hit h;
        if (dn == 0.0) {
            return h;
        }
        const double t = -(Dot(r.origin, n) + d) / dn;
        if (t < 0.0) {
            return h;
        }
        h.hit = true;
        h.t = t;
        h.point = r.origin + r.dir * t;
        h.normal = dn > 0.0 ? -n : n;
        return h;
    }

    Hit Triangle(const Ray& r, Vec3 a, Vec3 b, Vec3 c) {
        // Moller and Trumbore 1997: origin + t dir = a + u (b - a) + v (c - a).
        const Vec3 e1 = b - a, e2 = c - a;
        const Vec3 n = Cross(e1, e2);
        Hit h;
        if (Length(n) == 0.0) {
            return h;
        }
        const Vec3 p = Cross(r.dir, e2);
        const double det = Dot(e1, p);
        if (det == 0.0) {
            return h;  // parallel to the triangle's plane
        }
        const Vec3 s = r.origin - a;
        const double u = Dot(s, p) / det;
        const Vec3 qv = Cross(s, e1);
        const double v = Dot(r.dir, qv) / det;
        const double t = Dot(e2, qv) / det;
        if (u < 0.0 || v < 0.0 || u + v > 1.0 || t < 0.0) {
            return h;
        }
        h.hit = true;
        h.t = t;
        h.point = r.origin + r.dir * t;
        const Vec3 unit = Normalised(n);
        h.normal = Dot(unit, r.dir) > 0.0 ? -unit : unit;
        return h;
    }

    Vec3 CameraToWorld(const Camera& cam, Vec3 v) { return RotY(RotX(v, cam.pitch), cam.yaw); }

    Vec3 ViewToWorld(const Camera& cam, Vec3 v) { return cam.position + CameraToWorld(cam, v); }

    Vec3 NdcToView(const Camera& cam, double aspect, Vec3 ndc) {
        const double n = cam.nearPlane, f = cam.farPlane;
        const double A = (f + n) / (n - f), B = 2.0 * f * n / (n - f);
        const double z = -B / (ndc.z + A);
        const double tanHalf = std::tan(Radians(cam.fov) / 2.0);
        return {ndc.x * aspect * tanHalf * -z, ndc.y * tanHalf * -z, z};
    }

    Vec3 Unproject(const Camera& cam, double w, double h, double px, double py, double depth) {
        const Vec3 ndc{2.0 * px / w - 1.0, 1.0 - 2.0 * py / h, 2.0 * depth - 1.0};
        return ViewToWorld(cam, NdcToView(cam, w / h, ndc));
    }

    Ray MouseRay(const Camera& cam, double w, double h, double px, double py) {
        const double tanHalf = std::tan(Radians(cam.fov) / 2.0);
        const double ndcX = 2.0 * px / w - 1.0;
        const double ndcY = 1.0 - 2.0 * py / h;
        const Vec3 view{ndcX * (w / h) * tanHalf, ndcY * tanHalf, -1.0};  // on the plane z = -1
        const Vec3 world = CameraToWorld(cam, view);
        return {cam.position + world * cam.nearPlane, Normalised(world)};
    }

    bool Project(const Camera& cam, double w, double h, Vec3 p, double& px, double& py) {
        // World to view: the inverse rotation, RotX(-pitch) RotY(-yaw).
        const Vec3 v = RotX(RotY(p - cam.position, -cam.yaw), -cam.pitch);
        if (v.z >= 0.0) {
            return false;
        }
        const double tanHalf = std::tan(Radians(cam.fov) / 2.0);
        const double ndcX = v.x / (-v.z * (w / h) * tanHalf);
        const double ndcY = v.y / (-v.z * tanHalf);
        px = (ndcX + 1.0) / 2.0 * w;
        py = (1.0 - ndcY) / 2.0 * h;
        return true;
    }
}
