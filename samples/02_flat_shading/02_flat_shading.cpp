// 02 Flat Shading: one colour per polygon
//
// Lecture slide: "Flat Shading".
// What to look at: each face of the cube is one solid colour, so the faces can be told apart,
//   but nothing inside a face varies: there is still no sense of depth. The cube's eight
//   corners each carry a colour; a `flat` input takes the colour of the triangle's provoking
//   (first) vertex instead of interpolating, which is OpenGL's glShadeModel(GL_FLAT).
// See also: shaders/02_flat_shading.vert/.frag, 03_smooth_shading (the same cube, interpolated),
//   docs/02_flat_shading.md.
#include "app.hpp"
#include "scene.hpp"

class FlatShading : public lit::Sample {
public:
    FlatShading() { camera = corner_cube::camera(); }

    void declare(lit::Params& params) override {
        params.add("spin", spin_, -5.0f, 5.0f, "radians per second about +Y");
    }

    // docs:begin setup
    void setup(lit::Renderer& renderer) override {
        cube_ = renderer.mesh(corner_cube::mesh());
        pipeline_ = renderer.pipeline(
            {.vertex = "02_flat_shading.vert", .fragment = "02_flat_shading.frag"});
    }

    void draw(lit::Frame& frame) override {
        frame.bind(pipeline_);
        frame.push(pipeline_, corner_cube::model(frame.time, spin_), frame.aspect());
        cube_.draw(frame.cmd);
    }
    // docs:end setup

    bool animated() const override { return spin_ != 0; }

private:
    float spin_ = corner_cube::default_spin;
    lit::Mesh cube_;
    lit::Pipeline pipeline_;
};

int main(int argc, char** argv) {
    return lit::run<FlatShading>(argc, argv);
}
