// 16 Normal Mapping: lighting with the normals of a normal map, in tangent space
//
// Lecture slides: "Key: Normal", "Bump Mapping Example".
// What to look at: left, a flat square of tiles lit with the normals of a normal map; right,
//   the same square lit with its geometric normal. The geometry is one quad either way, yet on
//   the left the bevels catch the light on the side facing it and fall dark on the other, and
//   the highlight breaks up over the tile edges: the lighting equation is unchanged, only its N
//   comes from the map. The map's normals are in tangent space (z out of the surface, x along
//   u, y up the image); the tangent frame T, B, N of the mesh turns them into world space.
//   The square's right half mirrors the left half's texels, so its tangent points the other
//   way and its handedness (tangent.w) is -1: its bevels still light up on the light's side.
//   N switches the left panel to the geometric normal; G reads the map's green channel as
//   pointing down the image (another convention), which turns every bevel's light upside down
//   along v. Move the light with the arrow keys to see the bevels follow it.
// See also: shaders/16_normal_mapping.frag, shaders/common/normal_mapping.glsl,
//   15_bump_to_normal (where the map comes from), docs/16_normal_mapping.md.
#include "app.hpp"
#include "gltf.hpp"
#include "image_io.hpp"
#include "maps.h"
#include "normal_map.hpp"
#include "scene.hpp"

class NormalMapping : public lit::Sample {
public:
    NormalMapping() {
        camera = maps::camera();
        size = {1000, 500};
        fold_panel = true; // columns side by side
    }

    void declare(lit::Params& params) override {
        params.add("light_position", light_.position, -20.0f, 20.0f,
                   "where the point light is, in world space: L points there");
        params.add("shininess", material_.shininess, 1.0f, 512.0f,
                   "specular exponent: the larger, the smaller and sharper the highlight");
        lit::add_switch(params, 'N', "normal_map", normal_map_,
                        "light the left panel with the normal map (off: the geometric normal)");
        lit::add_switch(params, 'G', "flip_green", flip_green_,
                        "read the map's green as pointing down the image, not up");
        lit::add_term_switches(params, terms_);
        lit::bind_light_keys(params, light_.position);
        normal_map_options_.declare(params);
        params.option("--model", "PATH", model_path_,
                      "glTF model to light instead of the square: its first primitive, with its "
                      "normals, UVs and tangents, as it is (not fitted to the view: the square "
                      "spans -1..1 in x and z), in this sample's material and maps");
    }

    void setup(lit::Renderer& renderer) override {
        const lit::Context& ctx = renderer.context();
        // docs:begin maps
        // The normal map is computed once from the height map (the bundled one, or --height-map)
        // by 15's compute shader; the colour map is used as stored, as in 12.
        normal_ = normal_map_options_.make(ctx, maps::kStrength);
        color_ = lit::make_texture(ctx, lit::read_image(lit::asset_dir() / maps::kColorMap));
        // docs:end maps
        sampler_ = lit::make_sampler(ctx);
        normal_sampler_ = lit::make_sampler(ctx, maps::kNormalSampler);

        maps_ = renderer.descriptors(
            {{LIT_BINDING_COLOR_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
              VK_SHADER_STAGE_FRAGMENT_BIT},
             {LIT_BINDING_NORMAL_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
              VK_SHADER_STAGE_FRAGMENT_BIT}});
        maps_.write_image(LIT_BINDING_COLOR_MAP, color_.view, sampler_,
                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        maps_.write_image(LIT_BINDING_NORMAL_MAP, normal_.view, normal_sampler_,
                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);

        if (model_path_.empty()) {
            surface_ = renderer.mesh(maps::plane());
        } else {
            const lit::ModelData model = lit::load_gltf(model_path_, false); // geometry alone
            lit::report_warnings(model.warnings);
            surface_ = renderer.mesh(model.parts.front().mesh);
        }
        // One shader, one pipeline per choice of normal (a specialization constant).
        for (int32_t n : {maps::Geometric, maps::GreenUp, maps::GreenDown})
            pipelines_[n] = renderer.pipeline({.vertex = "16_normal_mapping.vert",
                                               .fragment = "16_normal_mapping.frag",
                                               .sample_sets = {maps_.layout()},
                                               .constants = {n}});
    }

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, light_, material_, terms_);
        const int32_t left = !normal_map_  ? maps::Geometric
                             : flip_green_ ? maps::GreenDown
                                           : maps::GreenUp;
        const int32_t panels[2] = {left, maps::Geometric};
        for (uint32_t i = 0; i < 2; ++i) {
            const lit::Pipeline& pipeline = pipelines_[panels[i]];
            const VkRect2D area = frame.column(i, 2);
            frame.viewport(area);
            frame.bind(pipeline, maps_);
            frame.push(pipeline, glm::mat4(1.0f),
                       float(area.extent.width) / float(area.extent.height));
            surface_.draw(frame.cmd);
        }
    }

    void finish(const lit::Context& ctx) override { normal_map_options_.write(ctx, normal_); }

private:
    lit::PointLight light_ = maps::light();
    lit::Material material_ = maps::material();
    lit::Terms terms_;
    bool normal_map_ = true, flip_green_ = false;
    lit::NormalMapOptions normal_map_options_{maps::kHeightMap};
    std::string model_path_;
    lit::Image normal_, color_;
    lit::UniqueSampler sampler_, normal_sampler_;
    lit::DescriptorSets maps_;
    lit::Mesh surface_;
    lit::Pipeline pipelines_[3];
};

int main(int argc, char** argv) {
    return lit::run<NormalMapping>(argc, argv);
}
