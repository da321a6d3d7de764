#include "CollisionVolume.h"

#include "Matrix3.h"

#include <cmath>

using namespace NCL::CSC8503;
using namespace NCL::Maths;

const char* NCL::CSC8503::VolumeTypeName(VolumeType type) {
    switch (type) {
        case VolumeType::AABB: return "AABB";
        case VolumeType::OBB: return "OBB";
        case VolumeType::Sphere: return "Sphere";
        case VolumeType::Mesh: return "Mesh";
        case VolumeType::Capsule: return "Capsule";
        case VolumeType::Compound: return "Compound";
        case VolumeType::Invalid: return "Invalid";
    }
    return "Invalid";
}

bool NCL::CSC8503::IsValidSize(float x) { return std::isfinite(x) && x >= 0.0f; }
bool NCL::CSC8503::IsValidSize(const Vector3& v) { return IsValidSize(v.x) && IsValidSize(v.y) && IsValidSize(v.z); }

bool CollisionVolume::WorldBounds(const Pose& pose, VolumeBounds& out) const {
    VolumeBounds local;
    if (!LocalBounds(local)) {
        return false;
    }
    const Matrix3 m(pose.orientation);
    const Vector3& h = local.halfExtents;
    out.centre = pose.position + m * local.centre;
    for (int row = 0; row < 3; ++row) {
        out.halfExtents[row] = std::fabs(m(row, 0)) * h.x + std::fabs(m(row, 1)) * h.y + std::fabs(m(row, 2)) * h.z;
    }
    return true;
}

PlainShape CollisionVolume::MakePlainShape(const Pose& pose) const {
    PlainShape s;
    s.kind = PlainShape::Live;
    s.position = pose.position;
    return s;
}

bool CollisionVolume::Raycast(const Ray&, const Pose&, RayCollision&, bool) const { return false; }

bool CollisionVolume::LocalBounds(VolumeBounds&) const { return false; }

void CollisionVolume::Describe(VolumeWriter&) const {}
