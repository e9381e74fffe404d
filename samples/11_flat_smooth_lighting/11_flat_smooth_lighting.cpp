// 11 Smooth/Flat Lighting: the equation per polygon or per vertex
//
// Lecture slide: "Smooth/Flat Lighting".
// What to look at: the same coarse sphere and the same equation as 10, evaluated in the vertex
//   shader, as OpenGL's fixed pipeline did. Left, per polygon (flat): each triangle carries its
//   own face normal and takes the colour lit at its first vertex, 02's flat qualifier applied
//   to lighting: the facets show and the highlight jumps from facet to facet. Right, per vertex
//   (smooth, Gouraud): the vertices carry the sphere's normals and the lit colours are blended
//   across each triangle, 03's interpolation applied to lighting: the facets are gone, but the
//   highlight is only as good as the vertices that sample it, a blurred star rather than a
//   disc (13 shows more polygons fixing it; 10 lights every pixel instead). Keys 1, 2, 3 and A
//   switch the terms and the attenuation factor; the arrow keys and PageUp/PageDown move the light.
// See also: shaders/11_flat_smooth_lighting.vert, shaders/11_flat_lighting.frag,
//   shaders/11_smooth_lighting.frag, 02_flat_shading, 03_smooth_shading,
//   docs/11_flat_smooth_lighting.md.
#include "app.hpp"
#include "scene.hpp"

class FlatSmoothLighting : public lit::Sample {
public:
    FlatSmoothLighting() {
        camera = flat_smooth::camera();
        size = flat_smooth::kSize;
        fold_panel = true; // columns side by side
    }

    void declare(lit::Params& params) override {
        lit::declare_light_and_material(params, light_, material_, {});
        lit::add_term_switches(params, terms_);
        lit::add_switch(params, 'A', "attenuation", terms_.attenuation,
                        "the attenuation factor on, or off (factor 1); 04's light has kl = kq = "
                        "0, a factor of 1 until one is raised");
    }

    // docs:begin setup
    void setup(lit::Renderer& renderer) override {
        faceted_ = renderer.mesh(flat_smooth::faceted_sphere());
        smooth_ = renderer.mesh(flat_smooth::smooth_sphere());
        // One vertex shader lights the vertices; the fragment shaders differ only in whether
        // they blend its result.
        flat_ = renderer.pipeline(
            {.vertex = "11_flat_smooth_lighting.vert", .fragment = "11_flat_lighting.frag"});
        gouraud_ = renderer.pipeline(
            {.vertex = "11_flat_smooth_lighting.vert", .fragment = "11_smooth_lighting.frag"});
    }

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, light_, material_, terms_);
        const lit::Pipeline* pipelines[flat_smooth::kPanels] = {&flat_, &gouraud_};
        const lit::Mesh* meshes[flat_smooth::kPanels] = {&faceted_, &smooth_};
        for (uint32_t i = 0; i < flat_smooth::kPanels; ++i) {
            const VkRect2D panel = frame.column(i, flat_smooth::kPanels);
            frame.viewport(panel);
            frame.bind(*pipelines[i]);
            frame.push(*pipelines[i], glm::mat4(1.0f),
                       float(panel.extent.width) / float(panel.extent.height));
            meshes[i]->draw(frame.cmd);
        }
    }
    // docs:end setup

private:
    lit::PointLight light_ = lighting::light();
    lit::Material material_ = lighting::material();
    lit::Terms terms_;
    lit::Mesh faceted_, smooth_;
    lit::Pipeline flat_, gouraud_;
};

int main(int argc, char** argv) {
    return lit::run<FlatSmoothLighting>(argc, argv);
}
