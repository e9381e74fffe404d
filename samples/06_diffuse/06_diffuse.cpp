// 06 Diffuse Term: light from the source, by the angle it arrives at
//
// Lecture slide: "Diffuse Term" (and "Diffuse Phong Lighting").
// What to look at: diffuse = max(L.N, 0) x diffuse_light x diffuse_material. Where the surface
//   faces the light (L = N) it gets the full diffuse colour; it darkens with the cosine of the
//   angle between them, towards the terminator, the line where L.N = 0. Past it the max() keeps
//   the light at zero: that side is black, as dark as space, because nothing else lights it
//   yet (05's ambient term will). The arrow keys and PageUp/PageDown move the light.
// See also: shaders/06_diffuse.frag, diffuse_term in shaders/common/lighting.glsl,
//   shaders/04_lighting_components.vert (world space), docs/06_diffuse.md.
#include "app.hpp"
#include "scene.hpp"

class Diffuse : public lit::Sample {
public:
    Diffuse() { camera = lighting::camera(); }

    void declare(lit::Params& params) override {
        params.add("light_position", light_.position, -20.0f, 20.0f,
                   "where the point light is, in world space: L points there");
        params.add_color("light_diffuse", light_.diffuse,
                         "diffuse_light: the light's diffuse colour");
        params.add_color("material_diffuse", material_.diffuse,
                         "diffuse_material: the surface's diffuse colour");
        lit::add_switch(params, '2', "diffuse_term", terms_.diffuse, "the diffuse term on or off");
        lit::bind_light_keys(params, light_.position);
    }

    // docs:begin setup
    void setup(lit::Renderer& renderer) override {
        sphere_ = renderer.mesh(lighting::sphere());
        pipeline_ = renderer.pipeline(
            {.vertex = "04_lighting_components.vert", .fragment = "06_diffuse.frag"});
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
    return lit::run<Diffuse>(argc, argv);
}
