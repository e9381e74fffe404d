// 10 Putting It All Together Again: the whole lighting equation
//
// Lecture slide: "Putting It All Together Again".
// What to look at: color = ambient_light x ambient_material
//                        + 1 / (kc + kl d + kq d^2) x [ max(L.N, 0) x diffuse_light x
//                        diffuse_material
//                              + max(H.N, 0)^shininess x specular_light x specular_material ].
//   08's scene with 09's highlight added: everything simple lighting has, and the "plastic"
//   look the lecture's summary names. The highlight shows on the floor too, and like the
//   diffuse light it fades with distance, while the ambient colour does not. Keys 1, 2, 3 switch
//   the terms and A the attenuation factor, so the sum can be taken apart again; the arrow keys
//   and PageUp/PageDown move the light, and orbiting the camera moves only the highlight.
// See also: shaders/10_full_lighting.frag, lighting() in shaders/common/lighting.glsl,
//   11_flat_smooth_lighting (the same equation per polygon and per vertex),
//   docs/10_full_lighting.md.
#include "app.hpp"
#include "scene.hpp"

class FullLighting : public lit::Sample {
public:
    FullLighting() { camera = together::camera(); }

    void declare(lit::Params& params) override {
        lit::declare_light_and_material(params, light_, material_, {});
        lit::add_term_switches(params, terms_);
        lit::add_switch(params, 'A', "attenuation", terms_.attenuation,
                        "the attenuation factor on, or off (factor 1)");
    }

    // docs:begin setup
    void setup(lit::Renderer& renderer) override {
        sphere_ = renderer.mesh(together::sphere());
        floor_ = renderer.mesh(together::floor());
        pipeline_ = renderer.pipeline(
            {.vertex = "04_lighting_components.vert", .fragment = "10_full_lighting.frag"});
    }

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, light_, material_, terms_);
        frame.bind(pipeline_);
        frame.push(pipeline_, glm::mat4(1.0f), frame.aspect());
        sphere_.draw(frame.cmd);
        frame.push(pipeline_, together::floor_model(), frame.aspect());
        floor_.draw(frame.cmd);
    }
    // docs:end setup

private:
    lit::PointLight light_ = together::light();
    lit::Material material_ = together::material();
    lit::Terms terms_;
    lit::Mesh sphere_, floor_;
    lit::Pipeline pipeline_;
};

int main(int argc, char** argv) {
    return lit::run<FullLighting>(argc, argv);
}
