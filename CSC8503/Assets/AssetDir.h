#pragma once
#include <filesystem>

namespace NCL::CSC8503 {
    // The build's asset folder, the repository's Assets/ (Shaders/, Textures/, Meshes/, Scripts/,
    // Scenes/), ending in '/': the default wherever a caller names no asset folder.
    std::filesystem::path DefaultAssetDir();
}
