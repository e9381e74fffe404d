// The orbit camera every sample uses: it circles the point it looks at, `target` moved by the
// window's panning, at `distance`.
#pragma once

#include <glm/glm.hpp>

namespace lit {

// The min_pitch of a scene on a floor no higher than its target: a few degrees above the
// horizontal, from where the floor is still seen.
inline constexpr float kAboveTheFloor = 0.1f;

struct OrbitCamera {
    glm::vec3 target{0.0f}; // the centre of what the sample shows
    glm::vec3 panned{0.0f}; // how far pan() has moved the point looked at from the target
    float yaw = 0.0f;       // radians around +Y; 0 looks down -Z from +Z
    float pitch = 0.0f;     // radians above the target's horizontal plane
    float distance = 4.0f;
    float fov_y = 0.7854f; // 45 degrees, across the frame's height or, if narrower, its width
    float near_plane = 0.1f;
    float far_plane = 100.0f;
    // How close the eye comes to the target, and how far zoom() goes from the point looked at.
    // The samples' objects lie within about a unit of the target: any closer and the eye would
    // be inside them, where they vanish.
    float min_distance = 1.5f, max_distance = 50.0f;
    // The lowest pitch orbit() goes to. A scene on a floor raises it above the horizontal, so
    // orbiting stops before the eye goes under the floor (whose underside is not drawn).
    float min_pitch = -1.55f;

    glm::vec3 looked_at() const { return target + panned; }
    glm::vec3 eye() const;
    glm::mat4 view() const;
    // The vertical field of view of a frame of `aspect` (width / height): fov_y, or wider for a
    // frame taller than wide, whose width fov_y then spans (a narrow panel still shows all of
    // what the sample frames).
    float vertical_fov(float aspect) const;
    // Vulkan depth range [0, 1]; the framework's flipped viewport keeps OpenGL's y-up NDC.
    glm::mat4 projection(float aspect) const;

    void orbit(float d_yaw, float d_pitch);
    void zoom(float factor);
    void pan(float dx, float dy); // in units of the eye's distance to the point looked at

private:
    glm::vec3 direction() const;
    float eye_distance() const;
};

} // namespace lit
