#include "scene/camera.h"

#include <cmath>

namespace lpv {

glm::mat4 clipFromViewPerspective(float yfov, float aspect, float znear, float zfar) {
    const float f = 1.0f / std::tan(0.5f * yfov);
    glm::mat4 m(0.0f);  // m[column][row]
    m[0][0] = f / aspect;
    m[1][1] = -f;    // Vulkan: clip y points down
    m[2][3] = -1.0f;  // w = -z_view, the distance in front of the camera
    if (zfar > 0.0f && std::isfinite(zfar)) {
        // z_clip = A z + B with depth (A z + B) / -z = 0 at z = -znear and 1 at z = -zfar.
        m[2][2] = zfar / (znear - zfar);
        m[3][2] = zfar * znear / (znear - zfar);
    } else {
        // The limit zfar -> infinity of the above.
        m[2][2] = -1.0f;
        m[3][2] = -znear;
    }
    return m;
}

glm::mat4 clipFromViewOrthographic(float left, float right, float bottom, float top, float znear, float zfar) {
    glm::mat4 m(1.0f);
    m[0][0] = 2.0f / (right - left);
    m[3][0] = -(right + left) / (right - left);
    m[1][1] = -2.0f / (top - bottom);  // Vulkan: clip y points down
    m[3][1] = (top + bottom) / (top - bottom);
    m[2][2] = -1.0f / (zfar - znear);  // depth = (-z - znear) / (zfar - znear)
    m[3][2] = -znear / (zfar - znear);
    return m;
}

Frustum extractFrustumPlanes(const glm::mat4& clipFromWorld) {
    auto row = [&](int r) {
        return glm::vec4(clipFromWorld[0][r], clipFromWorld[1][r], clipFromWorld[2][r], clipFromWorld[3][r]);
    };
    const glm::vec4 x = row(0), y = row(1), z = row(2), w = row(3);
    Frustum frustum;
    frustum.planes = {w + x, w - x, w + y, w - y, z, w - z};
    for (glm::vec4& plane : frustum.planes) {
        const float length = glm::length(glm::vec3(plane));
        plane = length > 1e-6f * std::max(1.0f, std::fabs(plane.w)) ? plane / length : glm::vec4(0, 0, 0, 1);
    }
    return frustum;
}

bool sphereInFrustum(const Frustum& frustum, const glm::vec3& center, float radius) {
    for (const glm::vec4& plane : frustum.planes)
        if (glm::dot(glm::vec3(plane), center) + plane.w < -radius) return false;
    return true;
}

}  // namespace lpv
