#include "SphereVolume.h"

#include "RayPrimitives.h"
#include "RayShapes.h"

using namespace NCL::CSC8503;
using namespace NCL::Maths;

bool CollisionDetection::RaySphereIntersection(const Ray& r, const Pose& worldPose, const SphereVolume& volume,
                                               RayCollision& collision, bool hitFromInside) {
    return RaySphereIntersection(r, worldPose.position, volume.GetRadius(), collision, hitFromInside);
}

bool SphereVolume::Raycast(const Ray& r, const Pose& pose, RayCollision& collision, bool hitFromInside) const {
    return CollisionDetection::RaySphereIntersection(r, pose, *this, collision, hitFromInside);
}

bool SphereVolume::LocalBounds(VolumeBounds& out) const {
    out = {Vector3(), Vector3(radius, radius, radius)};
    return IsValidSize(radius);
}

bool SphereVolume::WorldBounds(const Pose& pose, VolumeBounds& out) const {
    out = {pose.position, Vector3(radius, radius, radius)};
    return IsValidSize(radius);
}

PlainShape SphereVolume::MakePlainShape(const Pose& pose) const {
    PlainShape s;
    s.kind = PlainShape::Sphere;
    s.position = pose.position;
    s.radius = radius;
    return s;
}

void SphereVolume::Describe(VolumeWriter& out) const { out.Number("radius", radius); }

VolumeDrawing SphereVolume::Drawing() const {
    VolumeDrawing d;
    d.shape = VolumeDrawing::Shape::Sphere;
    d.scale = Vector3(radius, radius, radius);
    return d;
}
