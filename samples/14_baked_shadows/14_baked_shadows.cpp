// 14 Texture with Shadows: shading painted into the texture, and why it stays behind
//
// Lecture slides: "Ideas (cont.)", "Solution" ("most textures encode shadow information"),
//   "Texture with Shadows".
// What to look at: the floor's texture has the sphere's shadow painted in (baked) for one
//   light position, the one the light starts at; the sample computes no shadow at all. At the
//   start the picture is right: the painted shadow lies where the sphere blocks the light.
//   Then the light circles the sphere: the lit side of the sphere and the bright part of the
//   floor follow it, because they are computed every frame, but the shadow stays where it was
//   painted, now sometimes on the side facing the light. Baking is cheap and looks real only
//   while nothing moves; a shadow that follows the light has to be computed every frame.
//   `light_angle` places the light by hand, `light_speed` 0 stops it.
// See also: shaders/14_baked_shadows.frag, assets/generate.cpp (how the shadow was painted),
//   12_texture_mapping, docs/14_baked_shadows.md.
#include "app.hpp"
#include "image_io.hpp"
#include "scene.hpp"
#include "texture.hpp"

class BakedShadows : public lit::Sample {
public:
    BakedShadows() { camera = baked_shadows::camera(); }

    void declare(lit::Params& params) override {
        params.add("light_angle", angle_, -360.0f, 360.0f,
                   "degrees the light is turned around the sphere from where the shadow was "
                   "painted");
        params.add("light_speed", speed_, -180.0f, 180.0f,
                   "degrees per second the light circles the sphere (0: it stays)");
        lit::add_switch(params, '1', "ambient_term", terms_.ambient, "the ambient term on or off");
        lit::add_switch(params, '2', "diffuse_term", terms_.diffuse, "the diffuse term on or off");
    }

    void setup(lit::Renderer& renderer) override {
        const lit::Context& ctx = renderer.context();
        floor_ = renderer.mesh(baked_shadows::floor());
        sphere_ = renderer.mesh(baked_shadows::sphere());
        texture_ = lit::make_texture(
            ctx, lit::read_image(lit::asset_dir() / baked_shadows::kFloorTexture), {});
        sampler_ = lit::make_sampler(ctx);
        floor_set_ = renderer.descriptors(
            {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}});
        floor_set_.write_image(0, texture_.view, sampler_,
                               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        floor_pipeline_ = renderer.pipeline({.vertex = "12_texture_mapping.vert",
                                             .fragment = "14_baked_shadows.frag",
                                             .sample_sets = {floor_set_.layout()}});
        sphere_pipeline_ = renderer.pipeline(
            {.vertex = "04_lighting_components.vert", .fragment = "10_full_lighting.frag"});
    }

    void draw(lit::Frame& frame) override {
        // docs:begin moving-light
        // The light moves; the texture, and the shadow in it, does not.
        light_.position = baked_shadows::light_position(angle_, speed_, frame.time);
        lit::write_scene(frame.scene, light_, material_, terms_);
        // docs:end moving-light
        frame.bind(floor_pipeline_, floor_set_);
        frame.push(floor_pipeline_, glm::mat4(1.0f), frame.aspect());
        floor_.draw(frame.cmd);

        frame.bind(sphere_pipeline_);
        frame.push(sphere_pipeline_, baked_shadows::sphere_model(), frame.aspect());
        sphere_.draw(frame.cmd);
    }

    bool animated() const override { return speed_ != 0; }

private:
    float angle_ = 0.0f, speed_ = 30.0f;
    lit::PointLight light_ = baked_shadows::light();
    lit::Material material_ = baked_shadows::material();
    lit::Terms terms_;
    lit::Mesh floor_, sphere_;
    lit::Image texture_;
    lit::UniqueSampler sampler_;
    lit::DescriptorSets floor_set_;
    lit::Pipeline floor_pipeline_, sphere_pipeline_;
};

int main(int argc, char** argv) {
    return lit::run<BakedShadows>(argc, argv);
}
