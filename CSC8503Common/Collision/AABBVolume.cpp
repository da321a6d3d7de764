#include "AABBVolume.h"

#include "RayPrimitives.h"
#include "RayShapes.h"

using namespace NCL::CSC8503;
using namespace NCL::Maths;

bool CollisionDetection::RayAABBIntersection(const Ray& r, const Pose& worldPose, const AABBVolume& volume,
                                             RayCollision& collision, bool hitFromInside) {
    return RayBoxIntersection(r, worldPose.position, volume.GetHalfDimensions(), collision, hitFromInside);
}

bool AABBVolume::Raycast(const Ray& r, const Pose& pose, RayCollision& collision, bool hitFromInside) const {
    return CollisionDetection::RayAABBIntersection(r, pose, *this, collision, hitFromInside);
}

bool AABBVolume::LocalBounds(VolumeBounds& out) const {
    out = {Vector3(), halfSizes};
    return IsValidSize(halfSizes);
}

bool AABBVolume::WorldBounds(const Pose& pose, VolumeBounds& out) const {
    out = {pose.position, halfSizes};
    return IsValidSize(halfSizes);
}

PlainShape AABBVolume::MakePlainShape(const Pose& pose) const {
    PlainShape s;
    s.kind = PlainShape::Box;
    s.position = pose.position;
    s.halfSizes = halfSizes;
    return s;
}

void AABBVolume::Describe(VolumeWriter& out) const { out.Vector("halfDimensions", halfSizes); }

VolumeDrawing AABBVolume::Drawing() const {
    VolumeDrawing d;
    d.shape = VolumeDrawing::Shape::Cube;
    d.scale = halfSizes;
    d.rotates = false;
    return d;
}
