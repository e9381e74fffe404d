// 04 Lighting 101: ambient, diffuse and specular, and their sum
//
// Lecture slide: "Lighting 101".
// What to look at: the same sphere four times, under the same point light. First the ambient
//   term alone: light with no direction, one flat colour, as dim as 01's silhouette. Then the
//   diffuse term: light from the source, bright where the surface faces it, black past the
//   terminator. Then the specular term: the highlight, where the surface mirrors the light
//   towards the eye. The last panel adds the three, pixel by pixel: that is the whole of simple
//   lighting. Keys 1, 2, 3 switch the terms off in every panel; the arrow keys move the light.
// See also: shaders/04_lighting_components.vert/.frag, shaders/common/lighting.glsl (the
//   terms), 05_ambient, 06_diffuse and 09_specular (one term each), docs/04_lighting_components.md.
#include "app.hpp"
#include "scene.hpp"

class LightingComponents : public lit::Sample {
public:
    LightingComponents() {
        camera = lighting::camera();
        size = components::kSize;
        fold_panel = true; // columns side by side
    }

    void declare(lit::Params& params) override {
        lit::declare_light_and_material(params, light_, material_, {.attenuation = false});
        lit::add_term_switches(params, terms_);
    }

    // docs:begin setup
    void setup(lit::Renderer& renderer) override {
        sphere_ = renderer.mesh(lighting::sphere());
        // One shader, four pipelines: a specialization constant tells each which panel it is.
        for (int32_t panel = 0; panel < int32_t(components::kPanels); ++panel)
            pipelines_[panel] = renderer.pipeline({.vertex = "04_lighting_components.vert",
                                                   .fragment = "04_lighting_components.frag",
                                                   .constants = {panel}});
    }

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, light_, material_, terms_);
        for (uint32_t i = 0; i < components::kPanels; ++i) {
            const VkRect2D panel = frame.column(i, components::kPanels);
            frame.viewport(panel);
            frame.bind(pipelines_[i]);
            frame.push(pipelines_[i], glm::mat4(1.0f),
                       float(panel.extent.width) / float(panel.extent.height));
            sphere_.draw(frame.cmd);
        }
    }
    // docs:end setup

private:
    lit::PointLight light_ = lighting::light();
    lit::Material material_ = lighting::material();
    lit::Terms terms_;
    lit::Mesh sphere_;
    lit::Pipeline pipelines_[components::kPanels];
};

int main(int argc, char** argv) {
    return lit::run<LightingComponents>(argc, argv);
}
