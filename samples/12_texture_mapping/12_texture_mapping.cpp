// 12 Texture Mapping: an image on a polygon, times the lighting
//
// Lecture slides: "Texture Mapping", "Texture Mapping Example".
// What to look at: two triangles make the floor; the tiles come from an image. Each vertex
//   carries texture coordinates (u, v); the rasterizer interpolates them, and the fragment
//   shader looks the texel up there and multiplies it with the lit colour: texture x (ambient +
//   diffuse + specular). Detail without more polygons. Towards the horizon many texels fall
//   into one pixel: press F to cycle the filter. Nearest and bilinear read level 0 only and
//   shimmer into noise there; trilinear reads the mip level whose texels are about a pixel
//   wide (the level of detail comes from how fast u and v change between pixels) and blends
//   two levels. C shows the UV checker instead, whose cells show where u and v run.
// See also: shaders/12_texture_mapping.frag, framework/texture.hpp (the mip chain and the
//   sampler), 14_baked_shadows, docs/12_texture_mapping.md.
#include "app.hpp"
#include "image_io.hpp"
#include "scene.hpp"

class TextureMapping : public lit::Sample {
public:
    TextureMapping() { camera = texture_mapping::camera(); }

    void declare(lit::Params& params) override {
        params.add("filter", filter_, 0, texture_mapping::kFilters - 1,
                   "0: nearest texel, 1: bilinear, 2: trilinear (bilinear in two mip levels)");
        params.key('F', "cycle the filter: nearest, bilinear, trilinear",
                   [this] { filter_ = (filter_ + 1) % texture_mapping::kFilters; });
        lit::add_switch(params, 'C', "uv_checker", checker_,
                        "show the UV checker texture instead of the tiles");
        params.add("light_position", light_.position, -20.0f, 20.0f,
                   "where the point light is, in world space");
        params.add_color("material_specular", material_.specular,
                         "specular_material: how much highlight the texture gets");
        lit::bind_light_keys(params, light_.position);
    }

    void setup(lit::Renderer& renderer) override {
        const lit::Context& ctx = renderer.context();
        floor_ = renderer.mesh(texture_mapping::floor());
        // docs:begin texture
        // The full mip chain is built on the CPU: each level halves the last, averaging 2x2
        // texels. The texels are the surface's reflectance, used as stored (UNORM).
        const std::string files[2] = {texture_mapping::kTiles, texture_mapping::kChecker};
        for (int t = 0; t < 2; ++t)
            textures_[t] = lit::make_texture(ctx, lit::read_image(lit::asset_dir() / files[t]),
                                             {.mipmaps = true, .srgb = false});
        // One sampler per filter; the filter is a property of the sampler, not of the image.
        for (int f = 0; f < texture_mapping::kFilters; ++f)
            samplers_[f] = lit::make_sampler(ctx, texture_mapping::sampler(f));
        // docs:end texture
        const lit::BindingDesc binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                       VK_SHADER_STAGE_FRAGMENT_BIT};
        for (int t = 0; t < 2; ++t)
            for (int f = 0; f < texture_mapping::kFilters; ++f) {
                sets_[t][f] = renderer.descriptors({binding});
                sets_[t][f].write_image(0, textures_[t].view, samplers_[f],
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
            }
        pipeline_ = renderer.pipeline({.vertex = "12_texture_mapping.vert",
                                       .fragment = "12_texture_mapping.frag",
                                       .sample_sets = {sets_[0][0].layout()}});
    }

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, light_, material_, terms_);
        frame.bind(pipeline_, sets_[checker_ ? 1 : 0][filter_]);
        frame.push(pipeline_, glm::mat4(1.0f), frame.aspect());
        floor_.draw(frame.cmd);
    }

private:
    int filter_ = texture_mapping::Trilinear;
    bool checker_ = false;
    lit::PointLight light_ = texture_mapping::light();
    lit::Material material_ = texture_mapping::material();
    lit::Terms terms_;
    lit::Mesh floor_;
    lit::Image textures_[2];
    lit::UniqueSampler samplers_[texture_mapping::kFilters];
    lit::DescriptorSets sets_[2][texture_mapping::kFilters];
    lit::Pipeline pipeline_;
};

int main(int argc, char** argv) {
    return lit::run<TextureMapping>(argc, argv);
}
