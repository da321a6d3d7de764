#pragma once
// raycast-bench's triangle-mesh scenes: one mesh at the identity pose, our
// TriangleMesh BVH (what MeshVolume::Raycast calls) against Embree's own RTC_GEOMETRY_TYPE_TRIANGLE
// path at medium and high build quality, per ray (rtcIntersect1) and in 8- and 16-ray packets,
// with the exhaustive triangle loop as the reference on a sample of the rays.
#include "BenchOptions.h"

namespace RaycastBench {
    // The torus of Assets/Meshes/torus.obj and a generated bumpy torus of o.meshTriangles
    // triangles; prints one table per mesh. Returns whether the answers agree: ours bit-identical
    // to the exhaustive loop, and every difference from Embree at a triangle edge or a near tie.
    bool RunMeshBench(const Options& o, bool avx512);
}
