#include "Camera.h"

using namespace NCL;
using namespace NCL::CSC8503;
using namespace NCL::Maths;

Matrix4 Camera::BuildViewMatrix() const {
    return Matrix4::Rotation(-pitch, Vector3(1, 0, 0)) *
           Matrix4::Rotation(-yaw, Vector3(0, 1, 0)) *
           Matrix4::Translation(-position);
}

Matrix4 Camera::BuildProjectionMatrix(float aspect) const {
    return Matrix4::Perspective(nearPlane, farPlane, aspect, fov);
}
