#include "view/camera_controller.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>


namespace lpv {

namespace {

constexpr float kMaxPitch = 1.55f;  // just under 90 degrees: lookAt needs forward != up

glm::vec3 forwardFrom(float yaw, float pitch) {
    return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

}  // namespace

void CameraController::reset(const Camera& camera, const Aabb& bounds) {
    start_ = camera;
    moved_ = false;
    eye_ = camera.eye();
    const glm::vec3 f = camera.viewDirection();
    pitch_ = std::asin(std::clamp(f.y, -1.0f, 1.0f));
    pitch_ = std::clamp(pitch_, -kMaxPitch, kMaxPitch);
    yaw_ = std::atan2(f.x, -f.z);
    sceneRadius_ = bounds.valid() ? std::max(0.5f * glm::length(bounds.max - bounds.min), 1e-3f) : 1.0f;
    speed_ = 0.2f * sceneRadius_;
    const glm::vec3 centre = bounds.valid() ? bounds.center() : eye_ + f;
    orbitDistance_ = std::max(glm::dot(centre - eye_, f), 0.05f * sceneRadius_);
}

void CameraController::setMode(Mode mode) { mode_ = mode; }

glm::vec3 CameraController::forward() const { return forwardFrom(yaw_, pitch_); }

void CameraController::update(const CameraInput& input) {
    const bool any = input.move != glm::vec3(0.0f) || input.look != glm::vec2(0.0f) || input.scroll != 0.0f;
    if (!any) return;
    moved_ = true;
    if (mode_ == Mode::Fly) {
        speed_ = std::clamp(speed_ * std::pow(kWheelFactor, input.scroll), 1e-4f * sceneRadius_, 1e3f * sceneRadius_);
        yaw_ += input.look.x * kRadiansPerPixel;
        pitch_ = std::clamp(pitch_ - input.look.y * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
        const glm::vec3 f = forward();
        const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
        const glm::vec3 step = right * input.move.x + glm::vec3(0, 1, 0) * input.move.y + f * input.move.z;
        eye_ += step * speed_ * input.seconds;
        return;
    }
    // Orbit: the target stays put while the eye turns about it.
    const glm::vec3 target = eye_ + forward() * orbitDistance_;
    yaw_ += input.look.x * kRadiansPerPixel;
    pitch_ = std::clamp(pitch_ - input.look.y * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
    orbitDistance_ *= std::pow(1.0f / kWheelFactor, input.scroll);
    orbitDistance_ = std::max(orbitDistance_ - input.move.z * speed_ * input.seconds, 1e-3f * sceneRadius_);
    orbitDistance_ = std::min(orbitDistance_, 1e3f * sceneRadius_);
    eye_ = target - forward() * orbitDistance_;
}

Camera CameraController::camera() const {
    Camera camera = start_;
    if (!moved_) return camera;
    camera.worldFromView = glm::inverse(glm::lookAt(eye_, eye_ + forward(), glm::vec3(0, 1, 0)));
    camera.zfar = 0.0f;  // the renderer fits the far plane to the bounds from wherever the eye is
    return camera;
}

}  // namespace lpv
