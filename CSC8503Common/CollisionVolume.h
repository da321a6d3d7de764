#pragma once

namespace NCL {
    // What kind of shape a CollisionVolume is; the dispatcher (CollisionDetection::RayIntersection)
    // switches on it. Values are bit flags as in the tutorial so that pairs can be combined later.
    enum class VolumeType {
        AABB = 1, OBB = 2, Sphere = 4, Mesh = 8, Capsule = 16, Compound = 32, Invalid = 256
    };

    // Base of every collision shape. A volume stores only its shape and size; where it is comes
    // from the owning GameObject's Transform (position and orientation). Sizes are WORLD units:
    // the transform's scale is for drawing and does not resize the volume (as in the tutorial,
    // where a sphere's radius and its drawn scale are set separately).
    //
    // Unlike the tutorial's, the destructor is virtual: volumes are owned and deleted through a
    // CollisionVolume pointer.
    class CollisionVolume {
    public:
        virtual ~CollisionVolume() = default;
        VolumeType type = VolumeType::Invalid;

    protected:
        explicit CollisionVolume(VolumeType t) : type(t) {}
        CollisionVolume(const CollisionVolume&) = default;
        CollisionVolume& operator=(const CollisionVolume&) = default;
    };

    // Name of a volume type for logs and JSON ("AABB", "OBB", "Sphere", ...).
    const char* VolumeTypeName(VolumeType type);
}
