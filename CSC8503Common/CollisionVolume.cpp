#include "CollisionVolume.h"

const char* NCL::VolumeTypeName(VolumeType type) {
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
