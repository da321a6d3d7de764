#pragma once
// The engine names the world tests use unqualified. A test namespace imports them with
// `using namespace WorldTestNames;` inside itself (the area is unity-built: nothing at file scope).
#include "AABBVolume.h"
#include "Camera.h"
#include "CapsuleVolume.h"
#include "CollisionDetection.h"
#include "CollisionVolume.h"
#include "GameObject.h"
#include "GameWorld.h"
#include "Layers.h"
#include "Matrix4.h"
#include "OBBVolume.h"
#include "Quaternion.h"
#include "Ray.h"
#include "RaycastSettings.h"
#include "Sampler.h"
#include "SphereVolume.h"
#include "Transform.h"
#include "Vector2.h"
#include "Vector3.h"

namespace WorldTestNames {
    using NCL::CSC8503::AABBVolume;
    using NCL::CSC8503::AllLayers;
    using NCL::CSC8503::Camera;
    using NCL::CSC8503::CapsuleVolume;
    using NCL::CSC8503::CollisionVolume;
    using NCL::CSC8503::DefaultRaycastLayers;
    using NCL::CSC8503::GameObject;
    using NCL::CSC8503::GameWorld;
    using NCL::CSC8503::LayerBit;
    using NCL::CSC8503::LayerMask;
    using NCL::CSC8503::MaxLayers;
    using NCL::CSC8503::OBBVolume;
    using NCL::CSC8503::Ray;
    using NCL::CSC8503::RayCollision;
    using NCL::CSC8503::RaycastMode;
    using NCL::CSC8503::RaycastSettings;
    using NCL::CSC8503::SphereVolume;
    using NCL::CSC8503::Transform;
    using NCL::CSC8503::VolumeType;
    using NCL::Maths::Matrix4;
    using NCL::Maths::Quaternion;
    using NCL::Maths::Uniform;
    using NCL::Maths::UniformInt;
    using NCL::Maths::Vector2;
    using NCL::Maths::Vector3;
    namespace CD = NCL::CSC8503::CollisionDetection;
    namespace Layer = NCL::CSC8503::Layer;
}
