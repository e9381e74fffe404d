// 09 Specular Term: the highlight, with the half vector
//
// Lecture slide: "Specular Term" (and "Diffuse and Specular Lighting").
// What to look at: specular = max(H.N, 0)^shininess x specular_light x specular_material, where
//   H is the unit vector half way between L (to the light) and V (to the eye). The highlight
//   sits where the surface normal points along H: there the surface would mirror the light into
//   the eye. Unlike diffuse light it moves when the camera moves (drag to orbit). shininess
//   sets its size: large exponents make a small, sharp highlight. Where L.N <= 0 the light does
//   not reach the surface, so there is no highlight even where H.N > 0.
// See also: shaders/09_specular.frag, specular_term in shaders/common/lighting.glsl,
//   10_full_lighting (all terms together), docs/09_specular.md.
#include "app.hpp"
#include "scene.hpp"

class Specular : public lit::Sample {
public:
    Specular() { camera = lighting::camera(); }

    void declare(lit::Params& params) override {
        params.add("light_position", light_.position, -20.0f, 20.0f,
                   "where the point light is, in world space: L points there");
        params.add_color("light_specular", light_.specular,
                         "specular_light: the light's specular colour");
        params.add_color("material_specular", material_.specular,
                         "specular_material: the surface's specular colour");
        params.add("shininess", material_.shininess, 1.0f, 512.0f,
                   "specular exponent: the larger, the smaller and sharper the highlight");
        lit::add_switch(params, '3', "specular_term", terms_.specular,
                        "the specular term on or off");
        lit::bind_light_keys(params, light_.position);
    }

    // docs:begin setup
    void setup(lit::Renderer& renderer) override {
        sphere_ = renderer.mesh(lighting::sphere());
        pipeline_ = renderer.pipeline(
            {.vertex = "04_lighting_components.vert", .fragment = "09_specular.frag"});
    }

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, light_, material_, terms_);
        frame.bind(pipeline_);
        frame.push(pipeline_, glm::mat4(1.0f), frame.aspect());
        sphere_.draw(frame.cmd);
    }
    // docs:end setup

private:
    lit::PointLight light_ = lighting::light();
    lit::Material material_ = lighting::material();
    lit::Terms terms_;
    lit::Mesh sphere_;
    lit::Pipeline pipeline_;
};

int main(int argc, char** argv) {
    return lit::run<Specular>(argc, argv);
}
