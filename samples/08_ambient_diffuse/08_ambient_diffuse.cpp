// 08 Putting It All Together: ambient + attenuated diffuse
//
// Lecture slide: "Putting It All Together".
// What to look at: color = ambient_light x ambient_material
//                        + 1 / (kc + kl d + kq d^2) x max(L.N, 0) x diffuse_light x
//                        diffuse_material.
//   06's diffuse term, weakened with distance by 07's factor, on top of 05's ambient term. The
//   side of the sphere facing away from the light is no longer black but the dim ambient
//   colour, and the floor fades away from the light twice over: its angle to the light grows
//   and so does its distance. There are no shadows: the equation knows only this point, the
//   light and the eye, so the floor under the sphere is lit as if the sphere were not there
//   (20 adds them). Keys 1 and 2 switch the terms, A the attenuation factor; the arrow keys and
//   PageUp/PageDown move the light.
// See also: shaders/08_ambient_diffuse.frag, shaders/common/lighting.glsl, 10_full_lighting
//   (adding the specular term), docs/08_ambient_diffuse.md.
#include "app.hpp"
#include "scene.hpp"

class AmbientDiffuse : public lit::Sample {
public:
    AmbientDiffuse() { camera = together::camera(); }

    void declare(lit::Params& params) override {
        lit::declare_light_and_material(params, light_, material_, {.specular = false});
        lit::add_switch(params, '1', "ambient_term", terms_.ambient, "the ambient term on or off");
        lit::add_switch(params, '2', "diffuse_term", terms_.diffuse, "the diffuse term on or off");
        lit::add_switch(params, 'A', "attenuation", terms_.attenuation,
                        "the attenuation factor on, or off (factor 1)");
    }

    // docs:begin setup
    void setup(lit::Renderer& renderer) override {
        sphere_ = renderer.mesh(together::sphere());
        floor_ = renderer.mesh(together::floor());
        pipeline_ = renderer.pipeline(
            {.vertex = "04_lighting_components.vert", .fragment = "08_ambient_diffuse.frag"});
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
    return lit::run<AmbientDiffuse>(argc, argv);
}
