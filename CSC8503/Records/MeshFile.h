#pragma once
// OBJ mesh files read from disk: through ReadInputFile (Plugins/FileIO/InputFile.h, MeshInput),
// then parsed by LoadOBJFromText (CSC8503Common/Collision/OBJLoader.h).
#include "TriangleMesh.h"

#include <memory>
#include <string>

namespace NCL::CSC8503 {
    // The file's shapes as one mesh. False with `error` naming the path and reason: the reader's
    // ("<path>: cannot read mesh: ..."), a parse error with its line, or the mesh check.
    bool LoadMeshFile(const std::string& path, std::shared_ptr<const TriangleMesh>& out, std::string& error);
}
