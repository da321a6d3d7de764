#pragma once
// A collision volume and everything a type of volume knows, side by side in its own file pair
// (Box2D's shape.c keeps b2ComputeShapeAABB, b2RayCastShape and the rest together; Jolt puts them
// as virtuals on the shape): its bounds, its ray test, its plain-number copy for acceleration
// structures, what a scene dump writes of it and how a renderer draws it. A new volume type adds
// its VolumeType value and name here and its own header and .cpp; nothing else switches on type.
#include "PlainShape.h"
#include "Pose.h"
#include "Ray.h"
#include "Vector3.h"

#include <memory>
#include <string>

namespace NCL::CSC8503 {
    class TriangleMesh;

    // What kind of shape a CollisionVolume is. Values are bit flags as in the tutorial so that
    // pairs can be combined later.
    enum class VolumeType {
        AABB = 1, OBB = 2, Sphere = 4, Mesh = 8, Capsule = 16, Compound = 32, Invalid = 256
    };

    // Name of a volume type for logs and JSON ("AABB", "OBB", "Sphere", ...).
    const char* VolumeTypeName(VolumeType type);

    // A box given as centre and half extents (>= 0 on each axis).
    struct VolumeBounds {
        Maths::Vector3 centre;
        Maths::Vector3 halfExtents;
    };

    // Receives a volume's size values for a scene dump, key by key, so that this library needs
    // no JSON library (the demo's SceneJson implements it).
    class VolumeWriter {
    public:
        virtual void Number(const char* key, float value) = 0;
        virtual void Vector(const char* key, const Maths::Vector3& value) = 0;
        // A file the volume was made from (a mesh's OBJ), as the path it was loaded with; the
        // writer decides how to write it (SceneJson: relative to the scene file).
        virtual void File(const char* key, const std::string& path) = 0;
        virtual void Flag(const char* key, bool value) = 0;

    protected:
        VolumeWriter() = default;
        VolumeWriter(const VolumeWriter&) = default;
        VolumeWriter& operator=(const VolumeWriter&) = default;
        ~VolumeWriter() = default;
    };

    // How a renderer draws a volume, in its own terms: one of the renderer's unit shapes scaled,
    // or a mesh made for these values. The model matrix is Translation(position) *
    // Rotation(orientation, unless !rotates) * Scale(scale).
    struct VolumeDrawing {
        enum class Shape { None, Cube, Sphere, Capsule, TriangleMesh };
        Shape shape = Shape::None;   // None: not drawn
        Maths::Vector3 scale{1.0f, 1.0f, 1.0f};
        bool rotates = true;         // false: drawn axis-aligned whatever the orientation (AABB)
        float capsuleHalfHeight = 0.0f;  // Capsule: the unit is made for these values
        float capsuleRadius = 0.0f;
        std::shared_ptr<const TriangleMesh> mesh;  // TriangleMesh: drawn as is
    };

    // Base of every collision shape. A volume stores only its shape and size; where it is comes
    // from a Pose (the owning GameObject's Transform). Sizes are WORLD units: the transform's
    // scale is for drawing and does not resize the volume (as in the tutorial, where a sphere's
    // radius and its drawn scale are set separately).
    //
    // Unlike the tutorial's, the destructor is virtual: volumes are owned and deleted through a
    // CollisionVolume pointer.
    class CollisionVolume {
    public:
        virtual ~CollisionVolume() = default;
        VolumeType type = VolumeType::Invalid;

        // The ray test at `pose`, by the contract of RayPrimitives.h (closest hit in/out, the
        // inside rule for solids). The tutorial's dispatcher RayIntersection calls this. The
        // default (types without a ray test, such as Compound) never hits.
        virtual bool Raycast(const Ray& r, const Pose& pose, RayCollision& collision,
                             bool hitFromInside = false) const;

        // The box around the volume in its own frame. False when the sizes are not finite and
        // non-negative, or the type has no bound (the default): no box can hold it, and an
        // acceleration structure must test it with every ray.
        virtual bool LocalBounds(VolumeBounds& out) const;
        // The world-space axis-aligned box around the volume at `pose` (false as LocalBounds).
        // The default rotates the local box: centre moved, half extents |R| h (Real-Time
        // Collision Detection 4.2.6); types with a tighter or cheaper box override it. The
        // world's BVH and the renderer's light fit both use this box.
        virtual bool WorldBounds(const Pose& pose, VolumeBounds& out) const;

        // The volume's values at `pose` as a plain-number shape (PlainShape.h) that a world
        // acceleration structure can keep and test without touching the volume; the default,
        // Live, means "call Raycast on the volume".
        virtual PlainShape MakePlainShape(const Pose& pose) const;

        // Writes the size values a scene dump records ("radius", "halfDimensions", ...); the
        // default writes none.
        virtual void Describe(VolumeWriter& out) const;
        // How to draw it (VolumeDrawing); the default draws nothing.
        virtual VolumeDrawing Drawing() const { return {}; }

    protected:
        explicit CollisionVolume(VolumeType t) : type(t) {}
        CollisionVolume(const CollisionVolume&) = default;
        CollisionVolume& operator=(const CollisionVolume&) = default;
    };

    // True when every component is finite and >= 0 (a valid size).
    bool IsValidSize(const Maths::Vector3& v);
    bool IsValidSize(float x);
}
