// The mouse ray (provided by the tutorial, graded so that a student who breaks it is told), the
// sight ray (Further Work 2) and the debug lines (Further Work 3).
#include "Sections.h"
#include "ShapeCases.h"

#include "Debug.h"

#include <cmath>

namespace NCL::CSC8503::Grader {
    namespace {
        namespace CD = NCL::CSC8503::Exercise::CollisionDetection;
        using Maths::Matrix4;
        using Maths::Vector2;
        using Maths::Vector3;
        using Maths::Vector4;

        constexpr double DirectionTolerance = 5e-4;  // per component of a unit vector (0.03 degrees)

        // Camera values as the student's Camera gets them, and the same values for the oracle.
        struct View {
            Camera cam;
            Oracle::Camera oracle;
            double w, h;
            std::string text;
        };
        View MakeView(float pitch, float yaw, const Vector3& pos, float fov, float nearPlane, float farPlane, float w, float h) {
            View v{Camera(pitch, yaw, pos), {}, w, h, ""};
            v.cam.SetFieldOfVision(fov).SetNearPlane(nearPlane).SetFarPlane(farPlane);
            v.oracle = {ToOracle(pos), pitch, yaw, fov, nearPlane, farPlane};
            v.text = "camera at " + Vec(pos) + ", pitch " + Num(pitch) + ", yaw " + Num(yaw) + ", fov " + Num(fov) +
                     ", near " + Num(nearPlane) + ", far " + Num(farPlane) + "; window " + Num(w) + " x " + Num(h);
            return v;
        }
        View Tutorial() { return MakeView(-15, 315, Vector3(-60, 40, 60), 45, 0.1f, 500, 1280, 720); }
        View Far() { return MakeView(20, 100, Vector3(1000, 500, -2000), 60, 1, 5000, 800, 600); }

        double PositionTolerance(const Oracle::Vec3& p) { return 1e-3 * std::max(1.0, Oracle::Length(p) / 1000.0); }

        Oracle::Vec3 Times(const Matrix4& m, const Oracle::Vec3& v, double w, double& outW) {
            double r[4];
            for (int row = 0; row < 4; ++row) {
                r[row] = m(row, 0) * v.x + m(row, 1) * v.y + m(row, 2) * v.z + m(row, 3) * w;
            }
            outW = r[3];
            return {r[0], r[1], r[2]};
        }

        bool NearV(const Oracle::Vec3& a, const Oracle::Vec3& b, double tol) {
            return Near(a.x, b.x, tol) && Near(a.y, b.y, tol) && Near(a.z, b.z, tol);
        }

        bool MouseCase(CheckContext& ctx, const std::string& name, const View& v, float px, float py,
                       const std::string& note = "") {
            ctx.Calling("BuildRayFromMouse");
            const Ray got = CD::BuildRayFromMouse(v.cam, Vector2(px, py), Vector2(float(v.w), float(v.h)));
            const Oracle::Ray want = Oracle::MouseRay(v.oracle, v.w, v.h, px, py);
            const bool ok = got.IsValid() && NearV(ToOracle(got.GetPosition()), want.origin, PositionTolerance(want.origin)) &&
                            NearV(ToOracle(got.GetDirection()), want.dir, DirectionTolerance);
            if (ok) return true;
            return ctx.Fail({name, "BuildRayFromMouse at pixel (" + Num(px) + ", " + Num(py) + ")", v.text,
                             "a ray from " + Vec(want.origin) + " (on the near plane, " + Num(v.oracle.nearPlane) +
                                 " in front of the camera) along " + Vec(want.dir),
                             got.IsValid() ? RayText(got) : "an invalid ray (zero or non-finite direction)", note});
        }

        bool UnprojectCase(CheckContext& ctx, const std::string& name, const View& v, float px, float py, float depth) {
            ctx.Calling("Unproject");
            const Vector3 got = CD::Unproject(Vector3(px, py, depth), v.cam, Vector2(float(v.w), float(v.h)));
            const Oracle::Vec3 want = Oracle::Unproject(v.oracle, v.w, v.h, px, py, depth);
            // Depth near the far plane is ill-conditioned in float: 0.02% of the distance from the camera.
            if (NearV(ToOracle(got), want, 1e-3 + 2e-4 * Oracle::Length(want - v.oracle.position)))
                return true;
            return ctx.Fail({name, "Unproject((" + Num(px) + ", " + Num(py) + ", " + Num(depth) + "))", v.text,
                             Vec(want) + " (depth 0 is the near plane, 1 the far plane)", Vec(got), ""});
        }

        SectionDef Mouse() {
            SectionDef s{"mouse", "Rays from the mouse pointer (provided)", SectionKind::Required,
                         "GenerateInverseView, GenerateInverseProjection, Unproject, BuildRayFromMouse",
                         "Provided by the tutorial and already filled in: graded so that a change that breaks it "
                         "is noticed. The ray starts on the near plane and points through the pixel.", {}};
            s.checks.push_back({"inverse-view", "GenerateInverseView maps view space to world space", [](CheckContext& ctx) {
                const View v = Tutorial();
                ctx.Calling("GenerateInverseView");
                const Matrix4 m = CD::GenerateInverseView(v.cam);
                const Oracle::Vec3 points[] = {{0, 0, 0}, {0, 0, -1}, {1, 2, -3}};
                for (const Oracle::Vec3& p : points) {
                    double w;
                    const Oracle::Vec3 got = Times(m, p, 1, w);
                    const Oracle::Vec3 want = Oracle::ViewToWorld(v.oracle, p);
                    if (!NearV(got, want, 1e-3)) {
                        ctx.Fail({"view-space point " + Vec(p), "GenerateInverseView(camera) * " + Vec(p), v.text,
                                  Vec(want) + " (the camera's model matrix: Translation(position) * Rotation(yaw, Y) * "
                                  "Rotation(pitch, X))",
                                  Vec(got), ""});
                        return;
                    }
                }
            }});
            s.checks.push_back({"inverse-projection", "GenerateInverseProjection maps NDC to view space", [](CheckContext& ctx) {
                const View v = Tutorial();
                ctx.Calling("GenerateInverseProjection");
                const float aspect = float(v.w / v.h);
                const Matrix4 m = CD::GenerateInverseProjection(aspect, 45, 0.1f, 500);
                const Oracle::Vec3 ndcs[] = {{0, 0, -1}, {0.5, -0.25, 0.5}, {-1, 1, 1}};
                for (const Oracle::Vec3& n : ndcs) {
                    double w;
                    const Oracle::Vec3 h = Times(m, n, 1, w);
                    const Oracle::Vec3 got = h * (1.0 / w);
                    const Oracle::Vec3 want = Oracle::NdcToView(v.oracle, aspect, n);
                    if (!(std::isfinite(w) && w != 0) || !NearV(got, want, 1e-3 * std::max(1.0, Oracle::Length(want) / 10.0))) {
                        ctx.Fail({"NDC point " + Vec(n), "GenerateInverseProjection(aspect " + Num(aspect) +
                                  ", fov 45, near 0.1, far 500) * " + Vec(n) + ", divided by w", v.text,
                                  Vec(want) + " in view space", Vec(got) + " (w = " + Num(w) + ")", ""});
                        return;
                    }
                }
            }});
            s.checks.push_back({"unproject", "Unproject gives the near and far plane points of a pixel", [](CheckContext& ctx) {
                const View v = Tutorial();
                if (!UnprojectCase(ctx, "depth 0 (near plane)", v, 900, 200, 0)) return;
                if (!UnprojectCase(ctx, "depth 1 (far plane)", v, 900, 200, 1)) return;
                UnprojectCase(ctx, "depth 0.5", v, 100, 650, 0.5f);
            }});
            s.checks.push_back({"centre", "the ray through the window's centre is the camera's forward", [](CheckContext& ctx) {
                MouseCase(ctx, "centre pixel", Tutorial(), 640, 360);
            }});
            s.checks.push_back({"pixels", "rays through other pixels (corners, the top-left origin)", [](CheckContext& ctx) {
                const View v = Tutorial();
                if (!MouseCase(ctx, "top-left corner", v, 0, 0, "pixel y grows downwards: the top row looks up")) return;
                if (!MouseCase(ctx, "bottom-right corner", v, 1280, 720)) return;
                MouseCase(ctx, "the demo's cube click", v, 747, 463);
            }});
            s.checks.push_back({"near-plane", "the ray starts on the near plane, not at the camera", [](CheckContext& ctx) {
                MouseCase(ctx, "a camera far from the origin, near plane 1", Far(), 123, 456,
                          "the ray's origin is the pixel's point on the near plane (Unproject at depth 0)");
            }});
            return s;
        }

        bool SightCase(CheckContext& ctx, const std::string& name, const Vector3& pos, const Oracle::Vec3& axis,
                       double degrees, const Vector3& scale) {
            Transform t;
            t.SetPosition(pos).SetOrientation(MakeRotation(axis, degrees)).SetScale(scale);
            ctx.Calling("BuildRayFromModelMatrix");
            const Ray got = CD::BuildRayFromModelMatrix(t.GetMatrix());
            const Oracle::Vec3 dir = Oracle::Rotate(ToOracle(t.GetWorldOrientation()), {0, 0, -1});
            const bool ok = got.IsValid() && NearV(ToOracle(got.GetPosition()), ToOracle(pos), 1e-3) &&
                            NearV(ToOracle(got.GetDirection()), dir, DirectionTolerance);
            if (ok) return true;
            return ctx.Fail({name, "BuildRayFromModelMatrix(transform.GetMatrix())",
                             "an object at " + Vec(pos) + ", rotated " + Num(degrees) + " degrees about " + Vec(axis) +
                                 ", scale " + Vec(scale),
                             "a ray from " + Vec(ToOracle(pos)) + " along " + Vec(dir) +
                                 " (the matrix's -Z column, normalised)",
                             got.IsValid() ? RayText(got) : "an invalid ray (Ray(): hits nothing)",
                             "the forward axis is the negated third COLUMN of the model matrix (M * v); the third "
                             "row is the inverse rotation's"});
        }

        SectionDef Sight() {
            SectionDef s{"sight", "Further Work 2: what an object can see", SectionKind::FurtherWork,
                         "BuildRayFromModelMatrix",
                         "The sight ray starts at the object's position and runs along its forward (-Z) axis.", {}};
            s.checks.push_back({"unrotated", "an unrotated object looks along -Z from its position", [](CheckContext& ctx) {
                SightCase(ctx, "no rotation", Vector3(1, 2, 3), {0, 1, 0}, 0, Vector3(1, 1, 1));
            }});
            s.checks.push_back({"rotated", "a rotated (and scaled) object looks along its own -Z", [](CheckContext& ctx) {
                if (!SightCase(ctx, "turned 90 degrees about Y", Vector3(0, 0, 0), {0, 1, 0}, 90, Vector3(1, 1, 1))) return;
                if (!SightCase(ctx, "turned 70 degrees about (1, 2, 3)", Vector3(-5, 4, 2), {1, 2, 3}, 70, Vector3(1, 1, 1))) return;
                SightCase(ctx, "turned and scaled (2, 3, 4)", Vector3(3, 0, -7), {1, 0, 0}, 40, Vector3(2, 3, 4));
            }});
            return s;
        }

        bool LineCase(CheckContext& ctx, const std::string& name, bool hit) {
            const Ray r(Vector3(1, 2, 3), Vector3(0, 0, -1));
            RayCollision c;
            c.collidedAt = Vector3(1, 2, -7);
            c.rayDistance = 10;
            const Vector4 colour(0.25f, 0.5f, 0.75f, 1);
            NCL::Debug::Clear();
            ctx.Calling("DrawRay");
            CD::DrawRay(r, hit, c, 50, colour, 3);
            const auto& lines = NCL::Debug::GetDebugLines();
            const Vector3 end = hit ? c.collidedAt : Vector3(1, 2, -47);
            std::string got = std::to_string(lines.size()) + " line(s)";
            for (const auto& l : lines) {
                got += "; from " + Vec(l.start) + " to " + Vec(l.end) + ", colour (" + Num(l.colour.x) + ", " +
                       Num(l.colour.y) + ", " + Num(l.colour.z) + ", " + Num(l.colour.w) + "), " + Num(l.time) + " s";
            }
            const bool ok = lines.size() == 1 && Near(lines[0].start, ToOracle(r.GetPosition()), 1e-4) &&
                            Near(lines[0].end, ToOracle(end), 1e-4) && lines[0].colour.x == colour.x &&
                            lines[0].colour.y == colour.y && lines[0].colour.z == colour.z && lines[0].time == 3.0f;
            NCL::Debug::Clear();
            if (ok) return true;
            return ctx.Fail({name,
                             "DrawRay(" + RayText(r) + ", hit " + (hit ? "true" : "false") + ", collidedAt " +
                                 Vec(c.collidedAt) + ", missLength 50, colour (0.25, 0.5, 0.75, 1), 3 s)",
                             "", "one Debug::DrawLine from " + Vec(r.GetPosition()) + " to " + Vec(end) +
                             " in that colour for 3 s", got, ""});
        }

        SectionDef Lines() {
            SectionDef s{"debug", "Further Work 3: debug lines for the rays", SectionKind::FurtherWork, "DrawRay",
                         "One Debug::DrawLine per ray: to the hit point on a hit, missLength along the ray on a miss.", {}};
            s.checks.push_back({"hit", "a hit draws one line to the hit point", [](CheckContext& ctx) { LineCase(ctx, "a hit", true); }});
            s.checks.push_back({"miss", "a miss draws one line missLength along the ray", [](CheckContext& ctx) {
                LineCase(ctx, "a miss", false);
            }});
            return s;
        }
    }

    std::vector<SectionDef> CameraSections() { return {Mouse(), Sight(), Lines()}; }
}
