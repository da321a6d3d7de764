#pragma once
// One case of a ray test against one shape: the student's function called on a Sentinel()
// collision, the oracle asked the same question, CompareHit deciding. Used by every section that
// casts at a single shape.
#include "CheckFormat.h"

#include "ExerciseCollisionDetection.h"

namespace NCL::CSC8503::Grader {
    Transform Pose(const Maths::Vector3& position, const Maths::Quaternion& orientation = {});

    bool SphereCase(CheckContext& ctx, const std::string& name, const Ray& r, const Maths::Vector3& centre,
                    float radius, const std::string& note = "", InsideRule rule = InsideRule::Strict);
    bool BoxCase(CheckContext& ctx, const std::string& name, const Ray& r, const Maths::Vector3& centre,
                 const Maths::Vector3& half, const std::string& note = "", InsideRule rule = InsideRule::Strict);
    // RayAABBIntersection through a Transform at `centre`.
    bool AABBCase(CheckContext& ctx, const std::string& name, const Ray& r, const Maths::Vector3& centre,
                  const Maths::Vector3& half, const std::string& note = "", InsideRule rule = InsideRule::Strict);
    bool OBBCase(CheckContext& ctx, const std::string& name, const Ray& r, const Maths::Vector3& centre,
                 const Maths::Vector3& half, const Oracle::Vec3& axis, double degrees, const std::string& note = "",
                 InsideRule rule = InsideRule::Strict);
    bool PlaneCase(CheckContext& ctx, const std::string& name, const Ray& r, const Maths::Vector3& normal,
                   float distance, bool gradeDistance, const std::string& note = "");
    bool TriangleCase(CheckContext& ctx, const std::string& name, const Ray& r, const Maths::Vector3& a,
                      const Maths::Vector3& b, const Maths::Vector3& c, const std::string& note = "");
}
