// 13 Shaping Up, More Polygons: per-vertex lighting gets better with more vertices
//
// Lecture slides: "Shaping Up", "More Polygons".
// What to look at: the same sphere, light and equation in every panel, lit per vertex
//   (Gouraud, as 11's smooth panel): the equation runs at the vertices and the colours are
//   blended across each triangle. Left to right the sphere has 8 x 4, 16 x 8, 32 x 16, 64 x 32
//   and 256 x 128 segments x rings. With few polygons the outline is a polygon, the highlight
//   is a smeared star that jumps from vertex to vertex as the light moves (arrow keys), and the
//   shading is wrong between vertices. More vertices sample the equation more densely: the
//   shape, the shading and the highlight settle onto the true sphere's. `--set segments=N`
//   shows one tessellation alone, and `--model PATH` any glTF 2.0 model lit per vertex, alone,
//   segments aside (light_directional=on: the light at infinity, in the direction
//   light_position).
// See also: shaders/13_more_polygons.vert, 11_flat_smooth_lighting, 10_full_lighting (the
//   equation per pixel, which needs no extra polygons for this), docs/13_more_polygons.md.
#include "app.hpp"
#include "gltf.hpp"
#include "scene.hpp"

class MorePolygons : public lit::Sample {
public:
    MorePolygons() {
        camera = lighting::camera();
        size = more_polygons::kSize;
        fold_panel = true; // columns side by side
    }

    void declare(lit::Params& params) override {
        params.add("segments", segments_, 0, 256,
                   "0: the panels side by side; N: one sphere with the largest of 4, 8, 16, 32, "
                   "64, 128, 256 segments (and half as many rings) not above N (4 below 4); "
                   "ignored with --model");
        // Said, not silently dropped: a --set of it is warned about, the overlay greys it out.
        params.ignored_when("segments", [this] {
            return model_path_.empty() ? "" : "--model draws the model in place of the spheres";
        });
        params.add("spin", spin_, -5.0f, 5.0f,
                   "radians per second a --model model turns about its vertical axis (0: still)");
        params.ignored_when(
            "spin", [this] { return model_path_.empty() ? "only a --model model turns" : ""; });
        params.add("light_position", light_.position, -20.0f, 20.0f,
                   "where the point light is, in world space");
        params.add("shininess", material_.shininess, 1.0f, 512.0f,
                   "specular exponent: sharper highlights need more vertices");
        lit::add_switch(params, '3', "specular_term", terms_.specular,
                        "the specular term on or off");
        params.add("light_directional", light_.directional,
                   "the light at infinity in the direction light_position (w = 0): the same L "
                   "everywhere, no attenuation");
        params.option("--model", "PATH", model_path_,
                      "a glTF 2.0 model (.gltf or .glb) lit per vertex in place of the spheres, "
                      "fitted into the unit sphere, which fills the frame's shorter side: its "
                      "geometry alone, in this sample's material");
        lit::bind_light_keys(params, light_.position);
    }

    void setup(lit::Renderer& renderer) override {
        // Every tessellation is built up front, so `segments` can change while the window runs.
        // docs:begin spheres
        for (size_t i = 0; i < more_polygons::kSegments.size(); ++i)
            spheres_[i] = renderer.mesh(more_polygons::sphere(more_polygons::kSegments[i]));
        pipeline_ = renderer.pipeline(
            {.vertex = "13_more_polygons.vert", .fragment = "11_smooth_lighting.frag"});
        // docs:end spheres
        if (!model_path_.empty()) {
            model_ = renderer.mesh(lit::load_fitted_mesh(model_path_));
            camera = lit::unit_sphere_view(camera);
        }
    }

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, light_, material_, terms_);
        frame.bind(pipeline_);
        if (!model_path_.empty()) {
            frame.push(pipeline_, lit::turned(frame.time * spin_), frame.aspect());
            model_.draw(frame.cmd);
            return;
        }
        if (segments_ != 0) {
            frame.push(pipeline_, glm::mat4(1.0f), frame.aspect());
            mesh(more_polygons::tessellation(segments_)).draw(frame.cmd);
            return;
        }
        const uint32_t n = uint32_t(more_polygons::kPanels.size());
        for (uint32_t i = 0; i < n; ++i) {
            const VkRect2D panel = frame.column(i, n);
            frame.viewport(panel);
            frame.push(pipeline_, glm::mat4(1.0f),
                       float(panel.extent.width) / float(panel.extent.height));
            mesh(more_polygons::kPanels[i]).draw(frame.cmd);
        }
    }

    bool animated() const override { return spin_ != 0 && !model_path_.empty(); }

private:
    const lit::Mesh& mesh(int segments) const {
        for (size_t i = 0; i < more_polygons::kSegments.size(); ++i)
            if (more_polygons::kSegments[i] == segments)
                return spheres_[i];
        return spheres_[0];
    }

    int segments_ = 0;
    float spin_ = 0.0f;
    lit::PointLight light_ = lighting::light();
    lit::Material material_ = lighting::material();
    lit::Terms terms_;
    std::string model_path_;
    lit::Mesh spheres_[more_polygons::kSegments.size()];
    lit::Mesh model_;
    lit::Pipeline pipeline_;
};

int main(int argc, char** argv) {
    return lit::run<MorePolygons>(argc, argv);
}
