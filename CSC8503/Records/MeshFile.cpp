#include "MeshFile.h"

#include "InputFile.h"
#include "OBJLoader.h"

bool NCL::CSC8503::LoadMeshFile(const std::string& path, std::shared_ptr<const TriangleMesh>& out, std::string& error) {
    std::string text;
    if (const Rendering::Status read = Rendering::ReadInputFile(path, Rendering::MeshInput, text); !read) {
        error = read.Message();
        return false;
    }
    return LoadOBJFromText(text, path, out, error);
}
