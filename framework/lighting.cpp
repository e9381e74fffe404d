#include "lighting.hpp"

#include "shared.h"

#include <cstdio>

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
    for (const Move& m : moves)
        params.key(m.key, m.help, [&position, delta = m.delta * step] {
            position += delta;
            std::printf("light_position=%g,%g,%g\n", position.x, position.y, position.z);
            std::fflush(stdout);
        });
}

void add_switch(Params& params, int key, const std::string& name, bool& on,
                const std::string& help) {
    params.add(name, on, help);
    params.key(key, "toggle " + name, [&on, name] {
        on = !on;
        std::printf("%s=%s\n", name.c_str(), on ? "on" : "off");
        std::fflush(stdout);
    });
}

} // namespace lit
