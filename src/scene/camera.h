// Projection matrices and frustum culling, in the conventions the renderer uses everywhere:
// - View space is glTF's: the camera looks down its local -Z, +Y is up, +X is right.
// - Clip space is Vulkan's: depth z/w in [0, 1] (0 at the near plane, 1 at the far plane) and
//   y/w = -1 at the TOP of the image. The projections below flip Y (clip y = -view y scaled),
//   so the renderer uses an ordinary positive-height viewport and world +Y still appears up.
//   Because the image is not mirrored (world +Y up appears up), a triangle that is
//   counter-clockwise as seen by the viewer stays counter-clockwise on screen: glTF front faces
//   are VK_FRONT_FACE_COUNTER_CLOCKWISE (the pipelines' setting; the image tests would lose the
//   single-sided Cornell box walls if this were wrong).
#pragma once

#include <array>

#include <glm/glm.hpp>

namespace lpv {

// Perspective projection: yfov is the full vertical field of view in radians, aspect =
// width / height. zfar <= 0 or infinite gives an infinite far plane (depth -> 1 at infinity).
glm::mat4 clipFromViewPerspective(float yfov, float aspect, float znear, float zfar);

// Orthographic projection of the view-space box [left, right] x [bottom, top] x
// [-zfar, -znear] (for directional-light shadow maps), same Y and depth conventions.
glm::mat4 clipFromViewOrthographic(float left, float right, float bottom, float top, float znear, float zfar);

// Six planes (a, b, c, d) with unit normals pointing into the frustum: a point p is inside
// plane i when dot(plane.xyz, p) + plane.w >= 0. Order, as clip-space inequalities:
// x >= -w (image left), x <= w (right), y >= -w (image top, Y is flipped), y <= w (bottom),
// z >= 0 (near), z <= w (far).
// A degenerate plane (the far plane of an infinite projection) becomes (0, 0, 0, 1), which
// accepts everything.
struct Frustum {
    std::array<glm::vec4, 6> planes;
};

// Extracts the planes of the region 0 <= z <= w, -w <= x, y <= w from a clipFromWorld matrix
// (Gribb and Hartmann). The planes are in world space.
Frustum extractFrustumPlanes(const glm::mat4& clipFromWorld);

// Conservative test: false only when the sphere lies entirely outside one plane.
bool sphereInFrustum(const Frustum& frustum, const glm::vec3& center, float radius);

}  // namespace lpv
