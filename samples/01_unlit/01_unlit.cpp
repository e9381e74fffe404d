// 01 Unlit: geometry alone
//
// Lecture slide: "Without Lighting or Color" / "So Ugly".
// What to look at: every pixel of the cube has the same colour, so the eye gets its outline and
//   nothing else: no faces, no depth, no hint of where the light is. Geometry data is not
//   enough; it needs colour (02, 03) and lighting (04 onwards).
// See also: shaders/01_unlit.vert, shaders/01_unlit.frag, docs/01_unlit.md.
#include "app.hpp"
#include "scene.hpp"

class Unlit : public lit::Sample {
public:
    Unlit() { camera = unlit::camera(); }

    void declare(lit::Params& params) override {
        params.add_color("color", color_, "the one colour every pixel of the object gets");
        params.add_color("background", background, "the colour around it");
        params.add("spin", spin_, -5.0f, 5.0f, "radians per second about +Y");
    }

    // docs:begin setup
    void setup(lit::Renderer& renderer) override {
        cube_ = renderer.mesh(unlit::mesh());
        pipeline_ = renderer.pipeline({.vertex = "01_unlit.vert", .fragment = "01_unlit.frag"});
    }

    void draw(lit::Frame& frame) override {
        // The fragment shader reads the object's colour from the Scene block.
        frame.scene.material_diffuse = glm::vec4(color_, 1.0f);
        frame.bind(pipeline_);
        frame.push(pipeline_, unlit::model(frame.time, spin_), frame.aspect());
        cube_.draw(frame.cmd);
    }
    // docs:end setup

    bool animated() const override { return spin_ != 0; }

private:
    glm::vec3 color_ = unlit::default_color;
    float spin_ = unlit::default_spin;
    lit::Mesh cube_;
    lit::Pipeline pipeline_;
};

int main(int argc, char** argv) {
    return lit::run<Unlit>(argc, argv);
}
