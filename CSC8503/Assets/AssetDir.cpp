#include "AssetDir.h"

// NCL_ASSET_DIR is defined by the build (ncl_assets in CSC8503/CMakeLists.txt).
std::filesystem::path NCL::CSC8503::DefaultAssetDir() { return NCL_ASSET_DIR; }
