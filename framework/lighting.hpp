// The lecture's one point light and one material as a lighting sample holds them, and how they
// reach the GPU: the Scene block's light, material and term switches.
//
// Each sample declares, as parameters, exactly the quantities its equation uses; these structs
// only give them a home and one way into the Scene block.
#pragma once

#include "params.hpp"

#include <glm/glm.hpp>

namespace lit {

namespace gpu {
struct Scene;
}

// A point light: a position (for L and the distance d) and a colour per term.
struct PointLight {
    glm::vec3 position{0.0f, 4.0f, 0.0f};
    glm::vec3 ambient{0.2f}, diffuse{1.0f}, specular{1.0f};
    float kc = 1.0f, kl = 0.0f, kq = 0.0f; // attenuation = 1 / (kc + kl d + kq d^2)
    // At infinity in the direction of `position` (w = 0 in the Scene block), unattenuated:
    // lighting() in common/lighting.glsl honours it; the samples' own equations assume w = 1.
    bool directional = false;
};

struct Material {
    glm::vec3 ambient{0.8f}, diffuse{0.8f}, specular{0.0f};
    float shininess = 32.0f;
};

// Which parts of the equation are switched on (the window's term keys).
struct Terms {
    bool ambient = true, diffuse = true, specular = true;
    bool attenuation = true; // off: the factor is 1 (kc = 1, kl = kq = 0)
};

// Writes the light, the material and the switches into the frame's Scene block.
void write_scene(gpu::Scene& scene, const PointLight& light, const Material& material,
                 const Terms& terms);

// Window keys that move the light along the world axes by `step` (Left/Right: x, Up/Down: z,
// PageUp/PageDown: y), printing the new position as a --set assignment.
void bind_light_keys(Params& params, glm::vec3& position, float step = 0.25f);

// Declares the switch `on` as the parameter `name` and binds `key` to toggle it.
void add_switch(Params& params, int key, const std::string& name, bool& on,
                const std::string& help);

// The parameters of the light and the material for the terms `which` has on: light_position
// (and the window's keys that move it), the light's and the material's colour of each such
// term, shininess with the specular term, and kc, kl and kq with attenuation. For the samples
// that show several terms at once; a sample about one term declares its quantities itself.
void declare_light_and_material(Params& params, PointLight& light, Material& material,
                                const Terms& which);

// The three term switches of the full equation: ambient_term, diffuse_term and specular_term on
// keys 1, 2 and 3.
void add_term_switches(Params& params, Terms& terms);

} // namespace lit
