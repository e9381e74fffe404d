#include "camera.hpp"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

namespace lit {

glm::vec3 OrbitCamera::eye() const {
    return looked_at() + distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                              std::cos(pitch) * std::cos(yaw));
}

glm::mat4 OrbitCamera::view() const {
    return glm::lookAt(eye(), looked_at(), {0, 1, 0});
}

glm::mat4 OrbitCamera::projection(float aspect) const {
    return glm::perspective(fov_y, aspect, near_plane, far_plane);
}

void OrbitCamera::orbit(float d_yaw, float d_pitch) {
    yaw += d_yaw;
    // Stop short of the poles, where lookAt's up vector would be parallel to the view.
    pitch = std::clamp(pitch + d_pitch, -1.55f, 1.55f);
    keep_out();
}

void OrbitCamera::zoom(float factor) {
    distance = std::clamp(distance * factor, min_distance, max_distance);
    keep_out();
}

void OrbitCamera::pan(float dx, float dy) {
    glm::vec3 forward = glm::normalize(looked_at() - eye());
    glm::vec3 right = glm::normalize(glm::cross(forward, {0, 1, 0}));
    glm::vec3 up = glm::cross(right, forward);
    panned += distance * (dx * right + dy * up);
    keep_out();
}

// Panned, the camera looks past the target, and an orbit or a zoom can take the eye into what
// the sample shows. The eye is looked_at() + d * back; where that is within min_distance of the
// target, d grows to where the ray leaves that sphere.
void OrbitCamera::keep_out() {
    const glm::vec3 back = (eye() - looked_at()) / distance;
    // |panned + d back|^2 = min_distance^2: d^2 + 2 b d + c = 0.
    const float b = glm::dot(panned, back),
                c = glm::dot(panned, panned) - min_distance * min_distance;
    const float disc = b * b - c;
    if (disc <= 0)
        return; // the ray misses the sphere
    const float leaves = -b + std::sqrt(disc), enters = -b - std::sqrt(disc);
    if (distance > enters && distance < leaves)
        distance = leaves;
}

} // namespace lit
