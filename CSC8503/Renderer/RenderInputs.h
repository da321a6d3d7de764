#pragma once
// The inputs of one render pass as bytes, so that a pass can be skipped when they equal the last
// drawn pass's: the driver is deterministic (the same inputs give the same pixels), so equal bytes
// mean an equal result. Values are compared bit for bit (0.0f and -0.0f differ, a NaN equals
// itself): a false "changed" costs a redraw, never a wrong picture.
//
//   RenderInputs now;  now.Add(viewProj);  for (...) now.Add(item.mesh), now.Add(item.model);
//   if (now != drawn) { Draw(); drawn = std::move(now); }
#include <cstddef>
#include <type_traits>
#include <vector>

namespace NCL::CSC8503 {
    class RenderInputs {
    public:
        // Appends the object representation of `value`: plain floats, integers and pointers only
        // (types without padding, so that every byte is a value byte).
        template <typename T>
        void Add(const T& value) {
            static_assert(std::has_unique_object_representations_v<T> || IsFloatAggregate<T>(),
                          "RenderInputs::Add: a type whose bytes are all value bytes");
            const auto* p = reinterpret_cast<const unsigned char*>(&value);
            bytes.insert(bytes.end(), p, p + sizeof(T));
        }
        // The count, then every element (their bytes in one append).
        template <typename T>
        void AddAll(const std::vector<T>& values) {
            static_assert(std::has_unique_object_representations_v<T> || IsFloatAggregate<T>(),
                          "RenderInputs::AddAll: a type whose bytes are all value bytes");
            Add(values.size());
            const auto* p = reinterpret_cast<const unsigned char*>(values.data());
            bytes.insert(bytes.end(), p, p + values.size() * sizeof(T));
        }
        void Clear() { bytes.clear(); }
        bool Empty() const { return bytes.empty(); }
        bool operator==(const RenderInputs& other) const { return bytes == other.bytes; }
        bool operator!=(const RenderInputs& other) const { return !(*this == other); }

    private:
        // Floats, and vectors and matrices of floats (the maths types hold float members only, so
        // a whole number of floats at float alignment has no padding).
        template <typename T>
        static constexpr bool IsFloatAggregate() {
            return std::is_trivially_copyable_v<T> && sizeof(T) % sizeof(float) == 0 && alignof(T) == alignof(float);
        }
        std::vector<unsigned char> bytes;
    };
}
