// 17 Specular Map: the specular term modulated per texel
//
// Lecture slides: "More Texture Maps" ("Specular Map"), "Specular Map Example".
// What to look at: 16's normal-mapped tiles, with a third map: specular_material per texel.
//   The glazed tile tops have the map's full value, 1, so the highlight shows on them; the
//   grout and the bevels have 0, so the highlight stops at every tile edge, as it would on
//   glazed tiles set in matt mortar. M switches the map off (specular everywhere) to compare.
//   Move the light with the arrow keys to slide the highlight across the grout.
// See also: shaders/17_specular_map.frag, 16_normal_mapping (the normals), 18_ambient_map,
//   docs/17_specular_map.md.
#include "app.hpp"
#include "image_io.hpp"
#include "maps.h"
#include "normal_map.hpp"
#include "scene.hpp"

class SpecularMap : public lit::Sample {
public:
    SpecularMap() {
        camera = maps::camera();
        fold_panel = true; // unfolded, it covers the top-left tiles
    }

    void declare(lit::Params& params) override {
        params.add("light_position", light_.position, -20.0f, 20.0f,
                   "where the point light is, in world space: L points there");
        params.add("shininess", material_.shininess, 1.0f, 512.0f,
                   "specular exponent: the larger, the smaller and sharper the highlight");
        params.add_color("material_specular", material_.specular,
                         "specular_material: the specular colour where the map is 1");
        lit::add_switch(params, 'M', "specular_map", specular_map_,
                        "scale the specular term by the specular map (off: shiny everywhere)");
        lit::add_term_switches(params, terms_);
        lit::bind_light_keys(params, light_.position);
        normal_map_options_.declare(params);
    }

    void setup(lit::Renderer& renderer) override {
        const lit::Context& ctx = renderer.context();
        normal_ = normal_map_options_.make(ctx, maps::kStrength);
        color_ = lit::make_texture(ctx, lit::read_image(lit::asset_dir() / maps::kColorMap));
        // docs:begin maps
        specular_ = lit::make_texture(ctx, lit::read_image(lit::asset_dir() / maps::kSpecularMap));
        sampler_ = lit::make_sampler(ctx);
        normal_sampler_ = lit::make_sampler(ctx, maps::kNormalSampler);

        const VkDescriptorType texture = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        const VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
        maps_ = renderer.descriptors({{LIT_BINDING_COLOR_MAP, texture, fragment},
                                      {LIT_BINDING_NORMAL_MAP, texture, fragment},
                                      {LIT_BINDING_SPECULAR_MAP, texture, fragment}});
        const VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        maps_.write_image(LIT_BINDING_COLOR_MAP, color_.view, sampler_, layout);
        maps_.write_image(LIT_BINDING_NORMAL_MAP, normal_.view, normal_sampler_, layout);
        maps_.write_image(LIT_BINDING_SPECULAR_MAP, specular_.view, sampler_, layout);

        plane_ = renderer.mesh(maps::plane());
        for (int32_t on : {0, 1})
            pipelines_[on] = renderer.pipeline({.vertex = "16_normal_mapping.vert",
                                                .fragment = "17_specular_map.frag",
                                                .sample_sets = {maps_.layout()},
                                                .constants = {on}});
        // docs:end maps
    }

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, light_, material_, terms_);
        const lit::Pipeline& pipeline = pipelines_[specular_map_ ? 1 : 0];
        frame.bind(pipeline, maps_);
        frame.push(pipeline, glm::mat4(1.0f), frame.aspect());
        plane_.draw(frame.cmd);
    }

    void finish(const lit::Context& ctx) override { normal_map_options_.write(ctx, normal_); }

private:
    lit::PointLight light_ = maps::light();
    lit::Material material_ = maps::material();
    lit::Terms terms_;
    bool specular_map_ = true;
    lit::NormalMapOptions normal_map_options_{maps::kHeightMap};
    lit::Image normal_, color_, specular_;
    lit::UniqueSampler sampler_, normal_sampler_;
    lit::DescriptorSets maps_;
    lit::Mesh plane_;
    lit::Pipeline pipelines_[2];
};

int main(int argc, char** argv) {
    return lit::run<SpecularMap>(argc, argv);
}
