#include "OBBVolume.h"

#include "RayPrimitives.h"
#include "RayShapes.h"

using namespace NCL::CSC8503;
using namespace NCL::Maths;

bool CollisionDetection::RayOBBIntersection(const Ray& r, const Pose& worldPose, const OBBVolume& volume,
                                            RayCollision& collision, bool hitFromInside) {
    return RayOBBIntersection(r, worldPose.position, worldPose.orientation, volume.GetHalfDimensions(), collision,
                              hitFromInside);
}

bool OBBVolume::Raycast(const Ray& r, const Pose& pose, RayCollision& collision, bool hitFromInside) const {
    return CollisionDetection::RayOBBIntersection(r, pose, *this, collision, hitFromInside);
}

bool OBBVolume::LocalBounds(VolumeBounds& out) const {
    out = {Vector3(), halfSizes};
    return IsValidSize(halfSizes);
}

PlainShape OBBVolume::MakePlainShape(const Pose& pose) const {
    PlainShape s;
    s.kind = PlainShape::OrientedBox;
    s.position = pose.position;
    s.halfSizes = halfSizes;
    s.orientation = pose.orientation;
    return s;
}

void OBBVolume::Describe(VolumeWriter& out) const { out.Vector("halfDimensions", halfSizes); }

VolumeDrawing OBBVolume::Drawing() const {
    VolumeDrawing d;
    d.shape = VolumeDrawing::Shape::Cube;
    d.scale = halfSizes;
    return d;
}
