// 03 Smooth Shading: colours interpolated between vertices
//
// Lecture slide: "Smooth Shading".
// What to look at: left, 02's cube with its corner colours blended across every face (Gouraud
//   shading of colour). Middle and right: the same four-coloured quad, split into triangles
//   along one diagonal or the other. Interpolation only ever mixes a triangle's own three
//   vertices, so the colour along the shared diagonal, and the whole pattern, depends on how
//   the quad was cut: the vertex-ordering artifact. Still no sense of depth.
// See also: shaders/03_smooth_shading.vert/.frag, 02_flat_shading, docs/03_smooth_shading.md.
#include "app.hpp"
#include "scene.hpp"

class SmoothShading : public lit::Sample {
public:
    SmoothShading() {
        camera = smooth::camera();
        size = smooth::kSize;
        fold_panel = true; // columns side by side
    }

    void declare(lit::Params& params) override {
        params.add("spin", spin_, -5.0f, 5.0f, "radians per second of the cube about +Y");
    }

    // docs:begin setup
    void setup(lit::Renderer& renderer) override {
        cube_ = renderer.mesh(corner_cube::mesh());
        quad_ac_ = renderer.mesh(smooth::quad(true));
        quad_bd_ = renderer.mesh(smooth::quad(false));
        pipeline_ = renderer.pipeline(
            {.vertex = "03_smooth_shading.vert", .fragment = "03_smooth_shading.frag"});
    }

    void draw(lit::Frame& frame) override {
        frame.bind(pipeline_);
        const lit::Mesh* meshes[smooth::kPanels] = {&cube_, &quad_ac_, &quad_bd_};
        for (uint32_t i = 0; i < smooth::kPanels; ++i) {
            const VkRect2D panel = frame.column(i, smooth::kPanels);
            frame.viewport(panel);
            const glm::mat4 model = i == 0 ? smooth::model(frame.time, spin_) : glm::mat4(1.0f);
            frame.push(pipeline_, model, float(panel.extent.width) / float(panel.extent.height));
            meshes[i]->draw(frame.cmd);
        }
    }
    // docs:end setup

    bool animated() const override { return spin_ != 0; }

private:
    float spin_ = corner_cube::default_spin;
    lit::Mesh cube_, quad_ac_, quad_bd_;
    lit::Pipeline pipeline_;
};

int main(int argc, char** argv) {
    return lit::run<SmoothShading>(argc, argv);
}
