#pragma once
// The tutorial's CollisionDetection, whole. Ray tests come in three tiers (docs/ray-api.md), the
// first two in the Collision library, the third here in the World library:
//  1. primitives on plain numbers (RayPrimitives.h: RayBoxIntersection, RayPlaneIntersection,
//     RayTriangleIntersection, RaySphereIntersection and RayOBBIntersection on values);
//  2. a volume at a Pose (RayShapes.h: RaySphereIntersection, RayAABBIntersection, ...), and the
//     dispatcher RayIntersection, which calls the volume's own Raycast;
//  3. the world query (GameWorld::Raycast*), which loops, filters and keeps the closest.
// The contract every test keeps is at the top of RayPrimitives.h. This header adds the object
// form of RayIntersection and the rays the tutorial builds from the camera and from matrices.
// Every volume header is included, as the tutorial's header does, so that its casts
// `(const SphereVolume&)*volume` compile.
#include "AABBVolume.h"
#include "Camera.h"
#include "CapsuleVolume.h"
#include "Matrix4.h"
#include "MeshVolume.h"
#include "OBBVolume.h"
#include "RayPrimitives.h"
#include "RayShapes.h"
#include "SphereVolume.h"
#include "Vector2.h"

namespace NCL::CSC8503 {
    class GameObject;
}

namespace NCL::CSC8503::CollisionDetection {
    // The tutorial's entry point: tests the object's volume at its transform (an object without a
    // volume never hits) and, on a hit, also sets collision.node = &object.
    bool RayIntersection(const Ray& r, GameObject& object, RayCollision& collision, bool hitFromInside = false);

    // ---- Rays from matrices and the mouse ------------------------------------------------------

    // The camera's model matrix from its values, without a general inverse, as the tutorial
    // derives it: Translation(position) * Rotation(yaw, Y) * Rotation(pitch, X).
    Maths::Matrix4 GenerateInverseView(const Camera& c);
    // The inverse of Matrix4::Perspective(nearPlane, farPlane, aspect, fov) from the same values,
    // the tutorial's closed form (1/a, 1/b, 1/e, 1/d and -c/(d e)).
    Maths::Matrix4 GenerateInverseProjection(float aspect, float fov, float nearPlane, float farPlane);

    // Screen to world. screenPos.x, .y are window coordinates in pixels with the origin at the
    // TOP-LEFT (as a window reports the mouse; the centre of pixel (i, j) is (i + 0.5, j + 0.5));
    // screenPos.z is a depth-buffer value in [0, 1], 0 on the near plane and 1 on the far plane
    // (as gluUnProject and glm::unProject take it). screenSize is the window in pixels.
    Maths::Vector3 Unproject(const Maths::Vector3& screenPos, const Camera& cam, const Maths::Vector2& screenSize);

    // The ray through a mouse position (window pixels, top-left origin, as Unproject). It starts ON
    // THE NEAR PLANE (depth 0) and points towards the far plane (depth 1), unit length. The
    // tutorial unprojected at NDC z = +-0.99999 and started at the camera position instead.
    Ray BuildRayFromMouse(const Camera& cam, const Maths::Vector2& mousePos, const Maths::Vector2& screenSize);

    // BuildRayFromMouse for many positions of one camera and window (GameWorld::RaycastPixels):
    // the two inverse matrices are made once, and Build(mousePos) gives exactly (bit for bit)
    // BuildRayFromMouse(cam, mousePos, screenSize), which is written with it.
    class MouseRayBuilder {
    public:
        MouseRayBuilder(const Camera& cam, const Maths::Vector2& screenSize);
        Ray Build(const Maths::Vector2& mousePos) const;

    private:
        Maths::Matrix4 invProj;
        Maths::Matrix4 invView;
        Maths::Vector2 screenSize;
    };

    // The ray an object "looks along": from the model matrix's translation along its -Z column,
    // normalised (so a scaled matrix still gives a unit direction).
    Ray BuildRayFromModelMatrix(const Maths::Matrix4& modelMatrix);
}
