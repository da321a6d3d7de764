#pragma once
// Wavefront OBJ files as TriangleMeshes, read with tinyobjloader (Debian's libtinyobjloader-dev).
#include "TriangleMesh.h"

#include <memory>
#include <string>

namespace NCL::CSC8503 {
    // Reads every shape of the file as one mesh (polygons triangulated, normals and texture
    // coordinates ignored). On failure returns false with `error` naming the path and the reason:
    // "Assets/Meshes/x.obj: cannot read: No such file or directory", a parse error with its
    // line as tinyobjloader reports it, or the mesh check of TriangleMesh::Create.
    bool LoadOBJ(const std::string& path, std::shared_ptr<const TriangleMesh>& out, std::string& error);
    // The same from OBJ text already in memory; `name` stands for the path in messages.
    bool LoadOBJFromText(const std::string& text, const std::string& name, std::shared_ptr<const TriangleMesh>& out,
                         std::string& error);
}
