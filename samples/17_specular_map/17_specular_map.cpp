// 17 Specular Map: the specular term modulated per texel
//
// Lecture slide: "Specular Map" ("More Texture Maps").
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
    SpecularMap() { camera = maps::camera(); }

    void declare(lit::Params& params) override {
        params.add("light_position", light_.position, -20.0f, 20.0f,
                   "where the point light is, in world space: L points there");
        params.add("shininess", material_.shininess, 1.0f, 512.0f,
                   "specular exponent: the larger, the smaller and sharper the highlight");
        params.add_color("material_specular", material_.specular,
                         "specular_material: the specular colour where the map is 1");
        lit::add_switch(params, 'M', "specular_map", specular_map_,
                        "scale the specular term by the specular map (off: shiny everywhere)");
        lit::add_switch(params, '1', "ambient_term", terms_.ambient, "the ambient term on or off");
        lit::add_switch(params, '2', "diffuse_term", terms_.diffuse, "the diffuse term on or off");
        lit::add_switch(params, '3', "specular_term", terms_.specular,
                        "the specular term on or off");
        lit::bind_light_keys(params, light_.position);
        params.option("--height-map", "PATH", height_path_,
                      "height map the normal map is computed from (red channel)");
        params.option("--output-normal-map", "PATH", output_path_,
                      "write the normal map the sample lights with there");
    }

    void setup(lit::Renderer& renderer) override {
        const lit::Context& ctx = renderer.context();
        if (!output_path_.empty())
            lit::check_writable(output_path_);
        const lit::ImageData heights =
            lit::read_image(height_path_.empty() ? lit::asset_dir() / maps::kHeightMap
                                                 : std::filesystem::path(height_path_));
        normal_ = lit::make_normal_map(ctx, heights, maps::kStrength);
        color_ = lit::make_texture(ctx, lit::read_image(lit::asset_dir() / maps::kColorMap),
                                   {.srgb = true});
        // docs:begin maps
        // A data map, not a colour: its values are used as they are stored (no sRGB).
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
        frame.bind(pipeline);
        VkDescriptorSet set = maps_.set(frame.slot);
        vkCmdBindDescriptorSets(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.layout,
                                LIT_SET_SAMPLE, 1, &set, 0, nullptr);
        frame.push(pipeline, glm::mat4(1.0f), frame.aspect());
        plane_.draw(frame.cmd);
    }

    void finish(const lit::Context& ctx) override {
        if (output_path_.empty())
            return;
        const lit::ImageData normals =
            lit::download(ctx, normal_, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        lit::write_image(output_path_, normals.width, normals.height, normals.rgba);
    }

private:
    lit::PointLight light_ = maps::light();
    lit::Material material_ = maps::material();
    lit::Terms terms_;
    bool specular_map_ = true;
    std::string height_path_, output_path_;
    lit::Image normal_, color_, specular_;
    lit::UniqueSampler sampler_, normal_sampler_;
    lit::DescriptorSets maps_;
    lit::Mesh plane_;
    lit::Pipeline pipelines_[2];
};

int main(int argc, char** argv) {
    return lit::run<SpecularMap>(argc, argv);
}
