#pragma once
// The boxes the world's BVH prunes with, and the margin of its rays: the one place that makes
// pruning conservative. A box is the volume's own world bounds (CollisionVolume::WorldBounds, the
// box the renderer fits its light to as well), grown so that no hit the shape test would report
// lies outside it.
#include "BVH.h"
#include "Ray.h"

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

    // The ray prepared for traversal, its margin grown by the same relative amount at its origin.
    BVHRay PrepareWorldRay(const Ray& r);
}
