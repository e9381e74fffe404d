#include "lighting.hpp"

#include "shared.h"

#include <limits>

namespace lit {

void write_scene(gpu::Scene& scene, const PointLight& light, const Material& material,
                 const Terms& terms) {
    scene.light_position = glm::vec4(light.position, light.directional ? 0.0f : 1.0f);
    scene.light_ambient = glm::vec4(light.ambient, 1);
    scene.light_diffuse = glm::vec4(light.diffuse, 1);
    scene.light_specular = glm::vec4(light.specular, 1);
    scene.attenuation =
        terms.attenuation ? glm::vec4(light.kc, light.kl, light.kq, 0) : glm::vec4(1, 0, 0, 0);
    scene.material_ambient = glm::vec4(material.ambient, 1);
    scene.material_diffuse = glm::vec4(material.diffuse, 1);
    scene.material_specular = glm::vec4(material.specular, material.shininess);
    scene.terms = glm::vec4(terms.ambient, terms.diffuse, terms.specular, 0);
}

void bind_light_keys(Params& params, glm::vec3& position, float step) {
    struct Move {
        int key;
        glm::vec3 delta;
        const char* help;
    };
    const Move moves[] = {{keys::Left, {-1, 0, 0}, "move the light along -x"},
                          {keys::Right, {1, 0, 0}, "move the light along +x"},
                          {keys::Up, {0, 0, -1}, "move the light along -z"},
                          {keys::Down, {0, 0, 1}, "move the light along +z"},
                          {keys::PageUp, {0, 1, 0}, "move the light up (+y)"},
                          {keys::PageDown, {0, -1, 0}, "move the light down (-y)"}};
    // Within the range of the parameter that holds the position, when there is one, so the
    // position printed (and the overlay's --set line) can be given back on the command line.
    float lo = -std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::max();
    for (const Param& p : params.all())
        if (const auto* held = std::get_if<glm::vec3*>(&p.value); held && *held == &position)
            lo = p.min, hi = p.max;
    for (const Move& m : moves)
        params.key(
            m.key, m.help,
            [&position, delta = m.delta * step, lo, hi] {
                position = glm::clamp(position + delta, glm::vec3(lo), glm::vec3(hi));
            },
            true); // held, the light keeps moving
}

void add_switch(Params& params, int key, const std::string& name, bool& on,
                const std::string& help) {
    params.add(name, on, help);
    params.key(key, "toggle " + name, [&on] { on = !on; });
}

void declare_light_and_material(Params& params, PointLight& light, Material& material,
                                const Terms& which) {
    params.add("light_position", light.position, -20.0f, 20.0f,
               "where the point light is, in world space");
    if (which.ambient)
        params.add_color("light_ambient", light.ambient,
                         "ambient_light: the light's ambient colour");
    if (which.diffuse)
        params.add_color("light_diffuse", light.diffuse,
                         "diffuse_light: the light's diffuse colour");
    if (which.specular)
        params.add_color("light_specular", light.specular,
                         "specular_light: the light's specular colour");
    if (which.ambient)
        params.add_color("material_ambient", material.ambient,
                         "ambient_material: the surface's ambient colour");
    if (which.diffuse)
        params.add_color("material_diffuse", material.diffuse,
                         "diffuse_material: the surface's diffuse colour");
    if (which.specular) {
        params.add_color("material_specular", material.specular,
                         "specular_material: the surface's specular colour");
        params.add("shininess", material.shininess, 1.0f, 512.0f,
                   "specular exponent: the larger, the smaller and sharper the highlight");
    }
    if (which.attenuation) {
        params.add("kc", light.kc, 0.05f, 10.0f, "constant attenuation (> 0: a finite factor)");
        params.add("kl", light.kl, 0.0f, 10.0f, "linear attenuation");
        params.add("kq", light.kq, 0.0f, 10.0f, "quadratic attenuation");
    }
    bind_light_keys(params, light.position);
}

void add_term_switches(Params& params, Terms& terms) {
    add_switch(params, '1', "ambient_term", terms.ambient, "the ambient term on or off");
    add_switch(params, '2', "diffuse_term", terms.diffuse, "the diffuse term on or off");
    add_switch(params, '3', "specular_term", terms.specular, "the specular term on or off");
}

} // namespace lit
