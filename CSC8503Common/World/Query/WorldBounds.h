#pragma once
// The boxes the world's BVH prunes with, and the margin of its rays: the one place that makes
// pruning conservative. A box is the volume's own world bounds (CollisionVolume::WorldBounds, the
// box the renderer fits its light to as well), grown so that no hit the shape test would report
// lies outside it.
#include "BVH.h"
#include "Ray.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace NCL::CSC8503 {
    class GameObject;

    enum class BoundsKind {
        Empty,      // no volume: nothing to hit
        Finite,     // `box` holds every hit
        Unbounded   // no finite box (bad sizes or transform, or a type without bounds): test always
    };

    // The object's world box, grown by 16 ulps of its coordinates' magnitude (the shape tests
    // round a few ulps per operation on the way into the body frame and back) plus an absolute
    // floor for boxes at 0.
    BoundsKind ObjectWorldBox(const GameObject& o, BVHBox& box);

    // Growth of every box, relative to the magnitude of its coordinates, and of every ray's margin,
    // relative to its origin's. The shape tests round at most a few ulps of those magnitudes per
    // operation (the ray moved into the body frame, products and square roots on the way); 16 ulps
    // on each side covers them with room to spare, and an absolute floor covers boxes at 0.
    inline constexpr float WorldBoundsGrowth = 16.0f * std::numeric_limits<float>::epsilon();
    inline constexpr float WorldBoundsFloor = 1e-30f;

    // The ray prepared for traversal: BVHRay::Make with the margin WorldBoundsGrowth *
    // max(|origin.x|, |origin.y|, |origin.z|) + WorldBoundsFloor.
    // Inline, so that each query path compiles it with the walk it feeds.
    inline BVHRay PrepareWorldRay(const Ray& r) {
        const Maths::Vector3& p = r.GetPosition();
        const Maths::Vector3& d = r.GetDirection();
        const float origin[3] = {p.x, p.y, p.z};
        const float dir[3] = {d.x, d.y, d.z};
        const float margin = WorldBoundsGrowth * std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}) + WorldBoundsFloor;
        return BVHRay::Make(origin, dir, margin);
    }
}
