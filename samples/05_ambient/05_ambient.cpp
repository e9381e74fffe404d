// 05 Ambient Term: light with no direction
//
// Lecture slide: "Ambient Term".
// What to look at: ambient = ambient_light x ambient_material stands in for light that has
//   bounced around the room, so it comes from everywhere at once. It has no direction: the
//   sphere is one flat colour, 01's silhouette again, and moving the light (arrow keys,
//   PageUp/PageDown) changes nothing. It should be dim; it only keeps the unlit side of an
//   object from being black once the other terms are added (08, 10).
// See also: shaders/05_ambient.frag, ambient_term in shaders/common/lighting.glsl, 04 (all
//   three terms), docs/05_ambient.md.
#include "app.hpp"
#include "scene.hpp"

class Ambient : public lit::Sample {
public:
    Ambient() { camera = lighting::camera(); }

    void declare(lit::Params& params) override {
        params.add_color("light_ambient", light_.ambient,
                         "ambient_light: the light's ambient colour");
        params.add_color("material_ambient", material_.ambient,
                         "ambient_material: the surface's ambient colour");
        params.add("light_position", light_.position, -20.0f, 20.0f,
                   "where the point light is: the ambient term does not depend on it");
        lit::add_switch(params, '1', "ambient_term", terms_.ambient, "the ambient term on or off");
        lit::bind_light_keys(params, light_.position);
    }

    // docs:begin setup
    void setup(lit::Renderer& renderer) override {
        sphere_ = renderer.mesh(lighting::sphere());
        // No normal and no surface position needed: 01's vertex shader is enough.
        pipeline_ = renderer.pipeline({.vertex = "01_unlit.vert", .fragment = "05_ambient.frag"});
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
    return lit::run<Ambient>(argc, argv);
}
