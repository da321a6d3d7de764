#pragma once
// The grader's expected answers: ray tests and camera rays in double precision from the plain
// formulas, on its own small types. Shares no code with the engine's or the student's functions
// (no NCL maths, no NCL collision): a check built on it cannot pass because both sides share a
// mistake. Inputs are the float values handed to the student's code, widened to double.
//
// Rules (the reference's, RayPrimitives.h): directions are unit length; nothing behind the origin
// is hit; grazing (tangent) rays hit; a ray starting strictly inside a sphere or a box does not
// hit it; a plane is two-sided and a ray parallel to it misses; a triangle is two-sided.
#include <cmath>

namespace NCL::CSC8503::Grader::Oracle {
    struct Vec3 {
        double x = 0, y = 0, z = 0;
        double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
        double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    };
    inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    inline Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
    inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
    inline double Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
    inline Vec3 Cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
    inline double Length(Vec3 a) { return std::sqrt(Dot(a, a)); }
    inline Vec3 Normalised(Vec3 a) { return a * (1.0 / Length(a)); }

    // A rotation as a unit quaternion (x, y, z vector part, w scalar part).
    struct Quat {
        double x = 0, y = 0, z = 0, w = 1;
    };
    // The rotation of `degrees` about `axis` (any length > 0), right-handed.
    Quat AxisAngle(Vec3 axis, double degrees);
    // q v q* written out: v + 2w (u x v) + 2 u x (u x v), u the vector part.
    Vec3 Rotate(const Quat& q, Vec3 v);
    Quat Conjugate(const Quat& q);

    struct Ray {
        Vec3 origin;
        Vec3 dir;  // unit length
    };

    // A hit: distance t >= 0 along the ray, world point and unit outward normal.
    struct Hit {
        bool hit = false;
        double t = 0;
        Vec3 point;
        Vec3 normal;
    };

    // |origin + t dir - centre| = r, the smaller root t >= 0; inside (|origin - centre| < r): miss.
    Hit Sphere(const Ray& r, Vec3 centre, double radius);
    // Slabs (Kay and Kajiya): t_near = max over axes of the entry, t_far = min of the exit, hit
    // when t_near <= t_far and t_far >= 0; an axis with direction 0 keeps the slab only if the
    // origin lies within it (boundary included); inside (strictly, every axis): miss.
    Hit Box(const Ray& r, Vec3 centre, Vec3 half);
    // The box rotated by q about its centre: the ray taken into the box's frame by q*, Box at the
    // origin, point and normal rotated back by q.
    Hit OrientedBox(const Ray& r, Vec3 centre, const Quat& q, Vec3 half);
    // Dot(n, p) + d = 0 (n unit), two-sided: t = -(Dot(origin, n) + d) / Dot(dir, n) when
    // Dot(dir, n) != 0 and t >= 0; the normal faces the origin.
    Hit Plane(const Ray& r, Vec3 n, double d);
    // Moller-Trumbore, two-sided, edges included; degenerate triangles miss; normal faces the ray.
    Hit Triangle(const Ray& r, Vec3 a, Vec3 b, Vec3 c);

    // A perspective camera by its values (the tutorial's Camera): position, pitch about X and yaw
    // about Y in degrees (orientation RotY(yaw) RotX(pitch)), vertical field of view in degrees,
    // near and far plane distances.
    struct Camera {
        Vec3 position;
        double pitch = 0, yaw = 0, fov = 45, nearPlane = 1, farPlane = 100;
    };
    // The ray through window pixel (px, py) (top-left origin) of a w x h window: in view space the
    // point on the near plane is near * (ndcX aspect tan(fov/2), ndcY tan(fov/2), -1); the ray
    // starts there and points away from the camera through it.
    Ray MouseRay(const Camera& cam, double w, double h, double px, double py);
    // Camera to world rotation applied to a view-space vector.
    Vec3 CameraToWorld(const Camera& cam, Vec3 v);
    // A view-space point (the camera at the origin looking down -Z) in world space.
    Vec3 ViewToWorld(const Camera& cam, Vec3 v);
    // The view-space point of an NDC point (each axis in [-1, 1], z -1 on the near plane, +1 on the
    // far plane) for the OpenGL perspective of cam's fov, near and far: z_ndc = (A z + B) / -z with
    // A = (f + n) / (n - f), B = 2 f n / (n - f), so z = -B / (z_ndc + A).
    Vec3 NdcToView(const Camera& cam, double aspect, Vec3 ndc);
    // The world point of window pixel (px, py) at depth in [0, 1] (0 the near plane, 1 the far).
    Vec3 Unproject(const Camera& cam, double w, double h, double px, double py, double depth);
    // Where a world point is seen in the window (pixels, top-left origin); false when it is not in
    // front of the camera.
    bool Project(const Camera& cam, double w, double h, Vec3 p, double& px, double& py);
}
