#pragma once
// Wavefront OBJ text as TriangleMeshes, parsed with tinyobjloader (Debian's libtinyobjloader-dev).
#include "TriangleMesh.h"

#include <memory>
#include <string>

namespace NCL::CSC8503 {
    // Every shape of the OBJ text as one mesh (triangulated; normals, UVs ignored); `name` stands
    // for the file in messages. False with `error` "<name>:<line>: ..." for a vertex coordinate
    // that is not a finite number (tinyobjloader reads "nan" or "abc" as 0), "<name>: ..." for a
    // parse error or the mesh check. Files are read by LoadMeshFile (CSC8503/Records/MeshFile.h).
    bool LoadOBJFromText(const std::string& text, const std::string& name, std::shared_ptr<const TriangleMesh>& out,
                         std::string& error);
}
