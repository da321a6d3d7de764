#pragma once
#include "CollisionVolume.h"
#include "TriangleMesh.h"

#include <memory>
#include <string>

namespace NCL::CSC8503 {
    // A triangle mesh at the pose (vertices in world units, no scale). A surface: a ray hits its
    // nearest triangle, there is no inside (hitFromInside has no effect); back faces per the flag.
    class MeshVolume : public CollisionVolume {
    public:
        // `source`: the OBJ file the mesh came from, for the scene dump (empty: none named).
        explicit MeshVolume(std::shared_ptr<const TriangleMesh> mesh, bool cullBackFaces = false,
                            std::string source = {})
            : CollisionVolume(VolumeType::Mesh), mesh(std::move(mesh)), cullBackFaces(cullBackFaces),
              source(std::move(source)) {}

        const TriangleMesh& GetMesh() const { return *mesh; }
        const std::shared_ptr<const TriangleMesh>& GetSharedMesh() const { return mesh; }
        bool CullsBackFaces() const { return cullBackFaces; }
        const std::string& GetSource() const { return source; }

        bool Raycast(const Ray& r, const Pose& pose, RayCollision& collision, bool hitFromInside = false) const override;
        bool LocalBounds(VolumeBounds& out) const override;  // the vertex box
        void Describe(VolumeWriter& out) const override;     // obj (the source), cullBackFaces
        VolumeDrawing Drawing() const override;              // the mesh itself

    protected:
        std::shared_ptr<const TriangleMesh> mesh;  // never null
        bool cullBackFaces;
        std::string source;
    };
}
