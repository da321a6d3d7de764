#pragma once
#include <cstdint>

namespace NCL::CSC8503 {
    // Collision layers (the tutorial's Further Work 1, after Unity's layer-based collision): each
    // GameObject is on exactly one layer, an index in [0, 31]; a query carries a 32-bit mask and
    // tests an object only when the bit of the object's layer is set. The check is one-sided: the
    // query's mask decides, the object has no mask of its own.
    using LayerMask = std::uint32_t;

    constexpr int MaxLayers = 32;

    // Layer indices with a meaning across the project; games add their own (TutorialGame does).
    namespace Layer {
        constexpr int Default = 0;
        constexpr int IgnoreRaycast = 2;  // as Unity: left out of DefaultRaycastLayers
    }

    // The mask holding only `layer`; layers outside [0, 31] give an empty mask.
    constexpr LayerMask LayerBit(int layer) {
        return (layer >= 0 && layer < MaxLayers) ? (LayerMask(1) << layer) : LayerMask(0);
    }
    constexpr LayerMask AllLayers = 0xFFFFFFFFu;
    // Every layer except IgnoreRaycast: the mask a query uses unless told otherwise.
    constexpr LayerMask DefaultRaycastLayers = AllLayers & ~LayerBit(Layer::IgnoreRaycast);
}
