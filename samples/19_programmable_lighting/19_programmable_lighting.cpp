// 19 Evolution of OpenGL: programmable lighting, per vertex, per pixel, and your own
//
// Lecture slide: "Evolution of OpenGL".
// What to look at: one coarse sphere, lit three ways. Left, the equation per vertex, as
//   OpenGL's fixed pipeline computed it (Gouraud): the highlight falls between the vertices and
//   smears into a star, or vanishes. Middle, the same equation per pixel in a fragment shader
//   (Blinn-Phong): a round highlight on the same few triangles, since the interpolated normal,
//   not the geometry, carries the curvature. Right, an equation the fixed pipeline could not
//   express at all: `equation=0` cel (toon) bands, `equation=1` half-Lambert wrap lighting,
//   which lets light reach past the terminator. Key E switches it, T changes the bands.
// See also: shaders/19_programmable_lighting.frag, 11_flat_smooth_lighting (per vertex and per
//   polygon), 10_full_lighting (per pixel), docs/19_programmable_lighting.md.
#include "app.hpp"
#include "programmable.h"
#include "scene.hpp"

class ProgrammableLighting : public lit::Sample {
public:
    ProgrammableLighting() {
        camera = programmable::camera();
        size = programmable::kSize;
        fold_panel = true; // columns side by side
    }

    void declare(lit::Params& params) override {
        lit::declare_light_and_material(params, light_, material_, {});
        params.add("equation", equation_, 0, 1,
                   "the right panel's own equation: 0 cel (toon) bands, 1 half-Lambert wrap");
        params.add("bands", bands_, 1, programmable::kMaxBands,
                   "brightness levels of the toon equation");
        params.key('E', "next equation of the right panel", [this] { equation_ = 1 - equation_; });
        params.key('T', "more toon bands (wraps around)",
                   [this] { bands_ = bands_ % programmable::kMaxBands + 1; });
    }

    void setup(lit::Renderer& renderer) override {
        sphere_ = renderer.mesh(programmable::sphere());
        sets_ =
            renderer.descriptors({{LIT_BINDING_PROGRAMMABLE, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                   VK_SHADER_STAGE_FRAGMENT_BIT, sizeof(lit::gpu::Programmable)}});
        // docs:begin pipelines
        // Where the equation runs is which shader holds it: 11's vertex shader lights the
        // vertices and the rasterizer blends colours; 10's fragment shader lights every pixel
        // from the blended position and normal; 19's fragment shader runs any equation at all.
        panels_[programmable::PerVertex] = renderer.pipeline(
            {.vertex = "11_flat_smooth_lighting.vert", .fragment = "11_smooth_lighting.frag"});
        panels_[programmable::PerPixel] = renderer.pipeline(
            {.vertex = "04_lighting_components.vert", .fragment = "10_full_lighting.frag"});
        panels_[programmable::Custom] =
            renderer.pipeline({.vertex = "04_lighting_components.vert",
                               .fragment = "19_programmable_lighting.frag",
                               .sample_sets = {sets_.layout()}});
        // docs:end pipelines
    }

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, light_, material_, terms_);
        sets_.update(LIT_BINDING_PROGRAMMABLE, frame.slot,
                     lit::gpu::Programmable{{float(equation_), float(bands_), 0.0f, 0.0f}});
        for (uint32_t i = 0; i < programmable::kPanels; ++i) {
            const VkRect2D panel = frame.column(i, programmable::kPanels);
            frame.viewport(panel);
            frame.bind(panels_[i]);
            if (i == programmable::Custom)
                frame.bind_sample_set(panels_[i], sets_);
            frame.push(panels_[i], glm::mat4(1.0f),
                       float(panel.extent.width) / float(panel.extent.height));
            sphere_.draw(frame.cmd);
        }
    }

private:
    lit::PointLight light_ = lighting::light();
    lit::Material material_ = lighting::material();
    lit::Terms terms_;
    int equation_ = programmable::kToon, bands_ = programmable::kBands;
    lit::Mesh sphere_;
    lit::DescriptorSets sets_;
    lit::Pipeline panels_[programmable::kPanels];
};

int main(int argc, char** argv) {
    return lit::run<ProgrammableLighting>(argc, argv);
}
