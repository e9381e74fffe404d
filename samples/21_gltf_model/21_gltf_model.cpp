// 21 Another Bump Mapping Example: every map of a glTF model, lit by the lecture's equation
//
// Lecture slide: "Another Bump Mapping Example".
// What to look at: a rounded box of tiles from a glTF 2.0 file, with the four maps of 16, 17
//   and 18 at once: base colour (the ambient and diffuse material), a normal map (the bevels
//   catch the light though the box's faces are flat), roughness as the specular map (the
//   glaze shines, the grout does not) and occlusion as the ambient map (the grout stays darker
//   in the ambient light, which the tiles around it shade). The equation is the lecture's; glTF
//   only supplies the maps. N, S and O switch the normal, specular and occlusion maps off to
//   compare; 2 and 3 switch the diffuse and specular terms off to see the ambient term and its
//   occlusion alone; spin turns the model under the light.
//   --model PATH lights any glTF 2.0 file the same way, framed by its bounds; what a file
//   lacks (normals, texture coordinates, tangents, maps) is made up and named on stderr.
// See also: shaders/21_gltf_model.frag, framework/gltf.hpp, 16_normal_mapping,
//   17_specular_map, 18_ambient_map, docs/21_gltf_model.md.
#include "app.hpp"
#include "gltf.hpp"
#include "maps.h"
#include "model.h"
#include "paths.hpp"
#include "scene.hpp"
#include "texture.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

class GltfModel : public lit::Sample {
public:
    GltfModel() { size = {800, 600}; }

    void declare(lit::Params& params) override {
        params.add("light_position", offset_, -20.0f, 20.0f,
                   "where the point light is, in bounding radii from the model's centre");
        params.add("spin", spin_, -5.0f, 5.0f,
                   "radians per second the model turns about its vertical axis (0: still)");
        params.add("shininess", material_.shininess, 1.0f, 512.0f,
                   "specular exponent: the larger, the smaller and sharper the highlight");
        params.add_color("material_specular", material_.specular,
                         "specular_material: the specular colour where roughness is 0");
        lit::add_switch(params, 'N', "normal_map", use_normal_,
                        "light with the normal map (off: the geometric normal)");
        lit::add_switch(params, 'S', "specular_map", use_specular_,
                        "scale the specular term by 1 - roughness per texel (off: by 1 - the "
                        "roughness factor alone, which on the bundled box is 1: no highlight)");
        lit::add_switch(params, 'O', "occlusion_map", use_occlusion_,
                        "scale the ambient term by the occlusion map (off: no occlusion)");
        lit::add_switch(params, '1', "ambient_term", terms_.ambient, "the ambient term on or off");
        lit::add_switch(params, '2', "diffuse_term", terms_.diffuse, "the diffuse term on or off");
        lit::add_switch(params, '3', "specular_term", terms_.specular,
                        "the specular term on or off");
        lit::bind_light_keys(params, offset_);
        params.option("--model", "PATH", model_path_,
                      "glTF 2.0 file (.gltf or .glb) to light instead of the bundled model");
    }

    void setup(lit::Renderer& renderer) override {
        const lit::Context& ctx = renderer.context();
        // docs:begin load
        const std::filesystem::path path = model_path_.empty() ? lit::asset_dir() / model::kModel
                                                               : std::filesystem::path(model_path_);
        const lit::ModelData data = lit::load_gltf(path);
        if (data.parts.size() > model::kMaxParts)
            throw lit::Error("cannot draw model " + path.string() + ": it has " +
                             std::to_string(data.parts.size()) + " parts, more than the " +
                             std::to_string(model::kMaxParts) + " this sample draws");
        // What the file lacked and the loader made up (flat normals, tangents, a map replaced
        // by its factor) is the documented fallback: named, one line each, not an error.
        lit::report_warnings(data.warnings);
        frame_ = model::frame(data.bounds_min, data.bounds_max);
        camera = model::camera(frame_);
        // docs:end load
        // glTF's default material, white with a roughness of 1, has no highlight at all: said,
        // as it looks like a fault of the sample's (the bundled meshes in assets/meshes have none).
        if (std::ranges::any_of(data.parts, [](const lit::ModelPart& p) { return p.material < 0; }))
            lit::report_warnings({"a primitive has no material: glTF's default applies, white and "
                                  "of roughness 1, which has no highlight"});

        sampler_ = lit::make_sampler(ctx);
        // Where a map is missing, a one-texel stand-in whose value the factor alone survives:
        // white for the colour, roughness and occlusion; (0.5, 0.5, 1) for the normal, which the
        // shader turns into the geometric normal with a scale of 0.
        white_ = lit::make_texture(ctx, {1, 1, {255, 255, 255, 255}}, {.mipmaps = false});
        flat_ = lit::make_texture(ctx, {1, 1, {128, 128, 255, 255}}, {.mipmaps = false});

        const VkDescriptorType texture = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        const VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
        const VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
        for (const lit::ModelPart& part : data.parts) {
            const lit::MaterialData material =
                part.material >= 0 && size_t(part.material) < data.materials.size()
                    ? data.materials[size_t(part.material)]
                    : lit::MaterialData{};
            // docs:begin material
            Part p{renderer.mesh(part.mesh),
                   renderer.descriptors(
                       {{LIT_BINDING_COLOR_MAP, texture, fragment},
                        {LIT_BINDING_NORMAL_MAP, texture, fragment},
                        {LIT_BINDING_SPECULAR_MAP, texture, fragment},
                        {LIT_BINDING_AMBIENT_MAP, texture, fragment},
                        {LIT_BINDING_MODEL_MATERIAL, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fragment,
                         sizeof(lit::gpu::ModelMaterial)}}),
                   {}};
            // Every map is used as stored, the base colour too (see this sample's README).
            p.sets.write_image(LIT_BINDING_COLOR_MAP,
                               map(ctx, data, material.base_color_texture, white_), sampler_,
                               layout);
            p.sets.write_image(LIT_BINDING_NORMAL_MAP,
                               map(ctx, data, material.normal_texture, flat_), sampler_, layout);
            p.sets.write_image(LIT_BINDING_SPECULAR_MAP,
                               map(ctx, data, material.metallic_roughness_texture, white_),
                               sampler_, layout);
            p.sets.write_image(LIT_BINDING_AMBIENT_MAP,
                               map(ctx, data, material.occlusion_texture, white_), sampler_,
                               layout);
            p.factors.base_color = material.base_color;
            p.factors.factors = {material.roughness, material.metallic,
                                 material.normal_texture >= 0 ? material.normal_scale : 0.0f,
                                 material.occlusion_texture >= 0 ? material.occlusion_strength
                                                                 : 0.0f};
            // docs:end material
            parts_.push_back(std::move(p));
        }
        pipeline_ = renderer.pipeline({.vertex = "16_normal_mapping.vert",
                                       .fragment = "21_gltf_model.frag",
                                       .sample_sets = {parts_.front().sets.layout()}});
    }

    void draw(lit::Frame& frame) override {
        lit::write_scene(frame.scene, model::light(model::light_position(frame_, offset_)),
                         material_, terms_);
        frame.bind(pipeline_);
        for (Part& part : parts_) {
            lit::gpu::ModelMaterial m = part.factors;
            m.use_maps = {use_normal_ ? 1.0f : 0.0f, use_specular_ ? 1.0f : 0.0f,
                          use_occlusion_ ? 1.0f : 0.0f, 0.0f};
            part.sets.update(LIT_BINDING_MODEL_MATERIAL, frame.slot, m);
            frame.bind_sample_set(pipeline_, part.sets);
            // The loader has applied the node transforms: the parts are in model space, and the
            // model matrix only turns the whole model, about its centre (the light and the
            // camera stay, so the bevels catch the light as they come round).
            frame.push(pipeline_, lit::turned(frame.time * spin_, frame_.centre), frame.aspect());
            part.mesh.draw(frame.cmd);
        }
    }

    bool animated() const override { return spin_ != 0; }

private:
    struct Part {
        lit::Mesh mesh;
        lit::DescriptorSets sets;
        lit::gpu::ModelMaterial factors;
    };

    // The texture of image `index` (uploaded once), or `fallback` for none.
    VkImageView map(const lit::Context& ctx, const lit::ModelData& data, int index,
                    const lit::Image& fallback) {
        if (index < 0 || !data.images[size_t(index)])
            return fallback.view;
        auto [it, added] = textures_.try_emplace(index);
        if (added)
            it->second = lit::make_texture(ctx, *data.images[size_t(index)]);
        return it->second.view;
    }

    glm::vec3 offset_ = model::kLightOffset;
    float spin_ = 0.0f;
    lit::Material material_ = model::material();
    lit::Terms terms_;
    bool use_normal_ = true, use_specular_ = true, use_occlusion_ = true;
    std::string model_path_;
    model::Frame frame_{};
    lit::UniqueSampler sampler_;
    lit::Image white_, flat_;
    std::map<int, lit::Image> textures_;
    std::vector<Part> parts_;
    lit::Pipeline pipeline_;
};

int main(int argc, char** argv) {
    return lit::run<GltfModel>(argc, argv);
}
