// 07 Attenuation: light falls off with distance
//
// Lecture slide: "Attenuation".
// What to look at: a floor under a point light, showing only the light that reaches it:
//   attenuation x diffuse_light x diffuse_material, with the factor 1 / (kc + kl d + kq d^2)
//   and d the distance from the floor point to the light. It is brightest right under the
//   light and fades outwards: kc sets the brightness near the light, kl a gentle falloff, kq
//   the steep one that wins far away. Key A switches the factor off, and the floor becomes one
//   flat colour: light that does not weaken with distance. Move the light with the arrow keys
//   and PageUp/PageDown (closer to the floor: a smaller, brighter spot). The angle the light
//   arrives at (06's L.N) is left out here; 08 puts the two together.
// See also: shaders/07_attenuation.vert/.frag, attenuation in shaders/common/lighting.glsl,
//   08_ambient_diffuse, docs/07_attenuation.md.
#include "app.hpp"
#include "scene.hpp"

class Attenuation : public lit::Sample {
public:
    Attenuation() { camera = floor_light::camera(); }

    void declare(lit::Params& params) override {
        params.add("light_position", light_.position, -20.0f, 20.0f,
                   "where the point light is, in world space: d is measured to it");
        params.add_color("light_diffuse", light_.diffuse,
                         "diffuse_light: the light's diffuse colour");
        params.add_color("material_diffuse", material_.diffuse,
                         "diffuse_material: the surface's diffuse colour");
        // kc > 0 keeps the factor finite at every distance.
        params.add("kc", light_.kc, 0.05f, 10.0f, "constant attenuation");
        params.add("kl", light_.kl, 0.0f, 10.0f, "linear attenuation, per unit of distance");
        params.add("kq", light_.kq, 0.0f, 10.0f, "quadratic attenuation, per distance squared");
        lit::add_switch(params, 'A', "attenuation", terms_.attenuation,
                        "the attenuation factor on, or off (factor 1)");
        lit::bind_light_keys(params, light_.position);
    }

    // docs:begin setup
    void setup(lit::Renderer& renderer) override {
        floor_ = renderer.mesh(floor_light::floor());
        pipeline_ =
            renderer.pipeline({.vertex = "07_attenuation.vert", .fragment = "07_attenuation.frag"});
    }

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, light_, material_, terms_);
        frame.bind(pipeline_);
        frame.push(pipeline_, glm::mat4(1.0f), frame.aspect());
        floor_.draw(frame.cmd);
    }
    // docs:end setup

private:
    lit::PointLight light_ = floor_light::light();
    lit::Material material_ = floor_light::material();
    lit::Terms terms_;
    lit::Mesh floor_;
    lit::Pipeline pipeline_;
};

int main(int argc, char** argv) {
    return lit::run<Attenuation>(argc, argv);
}
