#pragma once
#include "Maths/Matrix4.h"
#include "Maths/Quaternion.h"
#include "Maths/Vector3.h"

namespace NCL::CSC8503 {
    using namespace NCL::Maths;

    // Where an object is: position, orientation and scale, and the model matrix built from them,
    // Translation(position) * Rotation(orientation) * Scale(scale). There is no parent hierarchy,
    // so "world" and "local" values are the same; the World* names are kept for the tutorial.
    class Transform {
    public:
        Transform() = default;

        Transform& SetPosition(const Vector3& worldPos);
        // The orientation is normalised here, so callers may pass any non-zero quaternion.
        Transform& SetOrientation(const Quaternion& worldOrientation);
        // Scale affects drawing only; collision volumes have their own sizes (CollisionVolume.h).
        Transform& SetScale(const Vector3& worldScale);

        const Vector3& GetPosition() const { return position; }
        const Vector3& GetWorldPosition() const { return position; }
        const Quaternion& GetOrientation() const { return orientation; }
        const Quaternion& GetWorldOrientation() const { return orientation; }
        const Vector3& GetScale() const { return scale; }
        const Matrix4& GetMatrix() const { return matrix; }

        // The object's axes in world space, read from the model matrix as the tutorial describes:
        // right = +X column, up = +Y column, forward = -Z column, each normalised (so a scaled
        // model matrix still gives unit directions). The tutorial's text reads forward from the
        // third ROW, which is the inverse rotation; the column is correct for M * v matrices.
        Vector3 GetRight() const;
        Vector3 GetUp() const;
        Vector3 GetForward() const;

    protected:
        void UpdateMatrix();

        Vector3 position;
        Quaternion orientation;
        Vector3 scale{1.0f, 1.0f, 1.0f};
        Matrix4 matrix;
    };
}
