#pragma once
// The collision volume base: what every volume type knows (bounds, ray test, plain-number copy,
// scene dump, drawing), as virtuals. A new type adds its VolumeType value and name here and its
// own file pair; nothing else switches on type.
#include "PlainShape.h"
#include "Pose.h"
#include "Ray.h"
#include "Vector3.h"

#include <memory>
#include <string>

namespace NCL::CSC8503 {
    class TriangleMesh;

    // What kind of shape a CollisionVolume is; bit flags, as in the tutorial, so pairs combine.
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

    // Receives a volume's size values for a scene dump, key by key (SceneJson implements it).
    class VolumeWriter {
    public:
        virtual void Number(const char* key, float value) = 0;
        virtual void Vector(const char* key, const Maths::Vector3& value) = 0;
        // A file the volume was made from (a mesh's OBJ), as loaded; the writer decides the form.
        virtual void File(const char* key, const std::string& path) = 0;
        virtual void Flag(const char* key, bool value) = 0;

    protected:
        VolumeWriter() = default;
        VolumeWriter(const VolumeWriter&) = default;
        VolumeWriter& operator=(const VolumeWriter&) = default;
        ~VolumeWriter() = default;
    };

    // How a renderer draws a volume: a unit shape scaled, or a mesh made for these values; model
    // matrix Translation(position) * Rotation(orientation, unless !rotates) * Scale(scale).
    struct VolumeDrawing {
        enum class Shape { None, Cube, Sphere, Capsule, TriangleMesh };
        Shape shape = Shape::None;   // None: not drawn
        Maths::Vector3 scale{1.0f, 1.0f, 1.0f};
        bool rotates = true;         // false: drawn axis-aligned whatever the orientation (AABB)
        float capsuleHalfHeight = 0.0f;  // Capsule: the unit is made for these values
        float capsuleRadius = 0.0f;
        std::shared_ptr<const TriangleMesh> mesh;  // TriangleMesh: drawn as is
    };

    // Base of every collision shape: shape and size only, placed by a Pose (the owner's
    // Transform). Sizes are WORLD units; the transform's scale is for drawing only. Owned and
    // deleted through this base (virtual destructor).
    class CollisionVolume {
    public:
        virtual ~CollisionVolume() = default;
        VolumeType type = VolumeType::Invalid;

        // The ray test at `pose`, by RayPrimitives.h's contract; RayIntersection dispatches here.
        // The default (no ray test, e.g. Compound) never hits.
        virtual bool Raycast(const Ray& r, const Pose& pose, RayCollision& collision,
                             bool hitFromInside = false) const;

        // The box around the volume in its own frame; false for invalid sizes or no bound (the
        // default): then an acceleration structure tests it with every ray.
        virtual bool LocalBounds(VolumeBounds& out) const;
        // The world axis-aligned box at `pose` (false as LocalBounds). Default: the local box
        // rotated, half extents |R| h (Real-Time Collision Detection 4.2.6).
        virtual bool WorldBounds(const Pose& pose, VolumeBounds& out) const;

        // The volume at `pose` as a plain-number shape an acceleration structure keeps and tests
        // on its own; the default, Live, means "call Raycast".
        virtual PlainShape MakePlainShape(const Pose& pose) const;

        // Writes the size values a scene dump records ("radius", ...); the default none.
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
