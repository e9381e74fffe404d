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
//   --model PATH shows any glTF 2.0 model in place of sphere and floor, and
//   light_directional=on puts the light at infinity, in the direction light_position.
// See also: shaders/10_full_lighting.frag, lighting() in shaders/common/lighting.glsl,
//   11_flat_smooth_lighting (the same equation per polygon and per vertex),
//   docs/10_full_lighting.md.
#include "app.hpp"
#include "gltf.hpp"
#include "scene.hpp"

class FullLighting : public lit::Sample {
public:
    FullLighting() {
        camera = together::camera();
        fold_panel = true; // unfolded, its seventeen rows cover the sphere's left half
    }

    void declare(lit::Params& params) override {
        lit::declare_light_and_material(params, light_, material_, {});
        lit::add_term_switches(params, terms_);
        lit::add_switch(params, 'A', "attenuation", terms_.attenuation,
                        "the attenuation factor on, or off (factor 1)");
        params.add("light_directional", light_.directional,
                   "the light at infinity in the direction light_position (w = 0): the same L "
                   "everywhere, no attenuation");
        params.add("spin", spin_, -5.0f, 5.0f,
                   "radians per second a --model model turns about its vertical axis (0: still)");
        params.ignored_when(
            "spin", [this] { return model_path_.empty() ? "only a --model model turns" : ""; });
        params.option("--model", "PATH", model_path_,
                      "a glTF 2.0 model (.gltf or .glb) to light instead of sphere and floor, "
                      "fitted into the unit sphere, which fills the frame's shorter side: its "
                      "geometry alone, in this sample's material");
    }

    // docs:begin setup
    void setup(lit::Renderer& renderer) override {
        if (model_path_.empty()) {
            sphere_ = renderer.mesh(together::sphere());
            floor_ = renderer.mesh(together::floor());
        } else {
            sphere_ = renderer.mesh(lit::load_fitted_mesh(model_path_));
            camera = lit::unit_sphere_view(camera);
        }
        pipeline_ = renderer.pipeline(
            {.vertex = "04_lighting_components.vert", .fragment = "10_full_lighting.frag"});
    }

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, light_, material_, terms_);
        frame.bind(pipeline_);
        // A --model model turns about its centre, the origin once fitted; the sphere stays.
        frame.push(pipeline_,
                   model_path_.empty() ? glm::mat4(1.0f) : lit::turned(frame.time * spin_),
                   frame.aspect());
        sphere_.draw(frame.cmd);
        if (model_path_.empty()) {
            frame.push(pipeline_, together::floor_model(), frame.aspect());
            floor_.draw(frame.cmd);
        }
    }
    // docs:end setup

    bool animated() const override { return spin_ != 0 && !model_path_.empty(); }

private:
    lit::PointLight light_ = together::light();
    lit::Material material_ = together::material();
    lit::Terms terms_;
    std::string model_path_;
    float spin_ = 0.0f;
    lit::Mesh sphere_, floor_; // with --model, sphere_ holds the model and there is no floor
    lit::Pipeline pipeline_;
};

int main(int argc, char** argv) {
    return lit::run<FullLighting>(argc, argv);
}
