#include "camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace lit {

// From the point looked at towards the eye.
glm::vec3 OrbitCamera::direction() const {
    return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}

// Panned, the camera looks past the target, and the eye at `distance` could be inside what the
// sample shows. The eye is looked_at() + d * direction(); where that is within min_distance of
// the target, it stands where the ray meets that sphere instead, on the nearer side. `distance`
// itself is left as the user made it, so an orbit that swings past the object and back, or a
// zoom out and in, returns the eye to where it was.
float OrbitCamera::eye_distance() const {
    // |panned + d direction|^2 = min_distance^2: d^2 + 2 b d + c = 0.
    const float b = glm::dot(panned, direction()),
                c = glm::dot(panned, panned) - min_distance * min_distance;
    const float disc = b * b - c;
    if (disc <= 0)
        return distance; // the ray misses the sphere
    const float enters = -b - std::sqrt(disc), leaves = -b + std::sqrt(disc);
    if (distance <= enters || distance >= leaves)
        return distance;
    return enters > 0 && distance - enters < leaves - distance ? enters : leaves;
}

glm::vec3 OrbitCamera::eye() const {
    return looked_at() + eye_distance() * direction();
}

glm::mat4 OrbitCamera::view() const {
    return glm::lookAt(eye(), looked_at(), {0, 1, 0});
}

float OrbitCamera::vertical_fov(float aspect) const {
    return aspect >= 1.0f ? fov_y : 2.0f * std::atan(std::tan(fov_y / 2) / aspect);
}

glm::mat4 OrbitCamera::projection(float aspect) const {
    return glm::perspective(vertical_fov(aspect), aspect, near_plane, far_plane);
}

void OrbitCamera::orbit(float d_yaw, float d_pitch) {
    yaw += d_yaw;
    // Stop short of the poles, where lookAt's up vector would be parallel to the view.
    pitch = std::clamp(pitch + d_pitch, std::min(min_pitch, 1.55f), 1.55f);
}

void OrbitCamera::zoom(float factor) {
    distance = std::clamp(distance * factor, min_distance, max_distance);
}

void OrbitCamera::pan(float dx, float dy) {
    const glm::vec3 forward = -direction();
    const glm::vec3 right = glm::normalize(glm::cross(forward, {0, 1, 0}));
    const glm::vec3 up = glm::cross(right, forward);
    panned += eye_distance() * (dx * right + dy * up);
}

} // namespace lit
