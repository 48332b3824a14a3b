// Fly and orbit camera control for the interactive app: math on a Camera, no window, so the
// tests drive it directly. Angles: yaw turns about world +Y (0 looks down -Z, positive turns
// towards +X), pitch lifts the view towards +Y; the camera never rolls once it has moved.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace lpv {

// One frame of input. Fly: `move` is (right, up, forward) in [-1, 1] per axis (WASD, E/Q) at
// the fly speed; the wheel scales the speed. Orbit: `look` turns about the target, `move.z`
// dollies towards it and the wheel scales the distance.
struct CameraInput {
    glm::vec3 move{0.0f};
    glm::vec2 look{0.0f};  // mouse motion in pixels (right, down) while looking
    float scroll = 0.0f;   // wheel clicks
    float seconds = 0.0f;  // frame time the movement covers
};

class CameraController {
public:
    enum class Mode { Fly, Orbit };
    static constexpr float kRadiansPerPixel = 0.004f;
    static constexpr float kWheelFactor = 1.25f;  // per click

    // Starts from `camera` (the glTF's or the fitted one). The fly speed is a fifth of the
    // scene's bounding radius per second; the orbit target is the point in front of the camera
    // nearest the scene's centre.
    void reset(const Camera& camera, const Aabb& bounds);
    void setMode(Mode mode);
    void update(const CameraInput& input);

    // The camera as it stands: the start camera untouched until the first movement (so a view
    // the user has not moved shows exactly what `lpv render` shows, roll included).
    Camera camera() const;
    bool moved() const { return moved_; }
    Mode mode() const { return mode_; }
    float speed() const { return speed_; }
    glm::vec3 eye() const { return eye_; }
    glm::vec3 forward() const;

private:
    Camera start_;
    Mode mode_ = Mode::Fly;
    glm::vec3 eye_{0.0f};
    float yaw_ = 0.0f, pitch_ = 0.0f;
    float speed_ = 1.0f;
    float orbitDistance_ = 1.0f;
    float sceneRadius_ = 1.0f;
    bool moved_ = false;
};

}  // namespace lpv
