#include "MeshVolume.h"

#include "RayShapes.h"
#include "RayTestSupport.h"

using namespace NCL::CSC8503;
using namespace NCL::Maths;
using RayTestSupport::LocalRay;

bool CollisionDetection::RayMeshIntersection(const Ray& r, const Pose& worldPose, const MeshVolume& volume,
                                             RayCollision& collision) {
    if (!r.IsValid()) {
        return false;
    }
    const LocalRay local(r, worldPose);
    RayCollision localHit;
    localHit.rayDistance = collision.rayDistance;
    if (!volume.GetMesh().RaycastLocal(Ray(local.origin, local.direction), localHit, volume.CullsBackFaces())) {
        return false;
    }
    return RayHitRecord::Record(collision, localHit.rayDistance, r.PointAt(localHit.rayDistance),
                                local.ToWorld() * localHit.normal);
}

bool MeshVolume::Raycast(const Ray& r, const Pose& pose, RayCollision& collision, bool /*hitFromInside*/) const {
    return CollisionDetection::RayMeshIntersection(r, pose, *this, collision);
}

bool MeshVolume::LocalBounds(VolumeBounds& out) const {
    out = {(mesh->BoundsMin() + mesh->BoundsMax()) * 0.5f, (mesh->BoundsMax() - mesh->BoundsMin()) * 0.5f};
    return true;  // TriangleMesh::Create accepts finite vertices only
}

void MeshVolume::Describe(VolumeWriter& out) const {
    // The mesh by its file, so that a scene dump reloads; a mesh made in memory names none.
    if (!source.empty()) {
        out.File("obj", source);
    }
    if (cullBackFaces) {
        out.Flag("cullBackFaces", true);
    }
}

VolumeDrawing MeshVolume::Drawing() const {
    VolumeDrawing d;
    d.shape = VolumeDrawing::Shape::TriangleMesh;
    d.mesh = mesh;
    return d;
}
