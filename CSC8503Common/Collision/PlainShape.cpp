#include "PlainShape.h"

#include "RayPrimitives.h"

using namespace NCL::CSC8503;

bool CollisionDetection::RayPlainShapeIntersection(const Ray& r, const PlainShape& s, RayCollision& c,
                                                   bool hitFromInside) {
    switch (s.kind) {
        case PlainShape::Sphere:
            return RaySphereIntersection(r, s.position, s.radius, c, hitFromInside);
        case PlainShape::Box:
            return RayBoxIntersection(r, s.position, s.halfSizes, c, hitFromInside);
        case PlainShape::OrientedBox:
            return RayOBBIntersection(r, s.position, s.orientation, s.halfSizes, c, hitFromInside);
        default:
            return false;
    }
}
