#include "camera.hpp"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

namespace lit {

glm::vec3 OrbitCamera::eye() const {
    return target + distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                         std::cos(pitch) * std::cos(yaw));
}

glm::mat4 OrbitCamera::view() const {
    return glm::lookAt(eye(), target, {0, 1, 0});
}

glm::mat4 OrbitCamera::projection(float aspect) const {
    return glm::perspective(fov_y, aspect, near_plane, far_plane);
}

void OrbitCamera::orbit(float d_yaw, float d_pitch) {
    yaw += d_yaw;
    // Stop short of the poles, where lookAt's up vector would be parallel to the view.
    pitch = std::clamp(pitch + d_pitch, -1.55f, 1.55f);
}

void OrbitCamera::zoom(float factor) {
    distance = std::clamp(distance * factor, min_distance, max_distance);
}

void OrbitCamera::pan(float dx, float dy) {
    glm::vec3 forward = glm::normalize(target - eye());
    glm::vec3 right = glm::normalize(glm::cross(forward, {0, 1, 0}));
    glm::vec3 up = glm::cross(right, forward);
    target += distance * (dx * right + dy * up);
}

} // namespace lit
