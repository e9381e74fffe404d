// The sample interface and the frame loop that runs it, headless or in a window.
//
// A sample declares its parameters, creates its pipelines and meshes in setup(), and records
// its draws in draw(). Everything else (device, targets, swapchain, command buffers, frames in
// flight, readback, the command line) belongs to the framework.
#pragma once

#include "camera.hpp"
#include "descriptors.hpp"
#include "gltf.hpp"
#include "mesh.hpp"
#include "params.hpp"
#include "pipeline.hpp"
#include "sample_info.hpp"
#include "shared.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace lit {

// What setup() may create. Pipelines made here draw into the frame's target and have the
// frame's Scene block bound at set 0.
class Renderer {
public:
    Renderer(const Context& ctx, TargetFormats formats);

    const Context& context() const { return ctx_; }
    Pipeline pipeline(const PipelineDesc& desc) const;
    Pipeline compute_pipeline(const ComputeDesc& desc) const {
        return make_compute_pipeline(ctx_, desc);
    }
    Mesh mesh(const MeshData& data) const { return Mesh(ctx_, data); }
    DescriptorSets descriptors(std::vector<BindingDesc> bindings) const {
        return DescriptorSets(ctx_, std::move(bindings));
    }

    DescriptorSets& scene_sets() { return scene_; }

private:
    const Context& ctx_;
    TargetFormats formats_;
    DescriptorSets scene_;
};

// One frame being recorded. The main pass has begun when draw() is called, with a viewport
// covering the whole target.
struct Frame {
    VkCommandBuffer cmd;
    uint32_t slot;     // which frame in flight: index for per-frame resources
    uint64_t number;   // frames rendered before this one
    float time;        // seconds; fixed by --time, so a headless frame is reproducible
    VkExtent2D extent; // of the target
    const OrbitCamera& camera;
    gpu::Scene& scene; // uploaded after draw() returns; eye and time are already filled in
    VkDescriptorSet scene_set;
    // The size of one view through the camera: the target's, or a column's once column() has
    // been asked for one. A window's pan scales the pointer's movement by it.
    mutable VkExtent2D view = extent;

    float aspect() const { return float(extent.width) / float(extent.height); }

    // The i-th of n equal side-by-side panels, for samples that compare variants.
    VkRect2D column(uint32_t i, uint32_t n) const;
    // Restricts drawing to `area`, with OpenGL's y-up orientation (a flipped viewport).
    void viewport(VkRect2D area) const;

    // Binds `pipeline` and the Scene block at set 0.
    void bind(const Pipeline& pipeline) const;
    // The same, and this frame's set of `sets` at set 1 (the sample's own resources).
    void bind(const Pipeline& pipeline, const DescriptorSets& sets) const;
    // Binds this frame's set of `sets` at set 1 for `pipeline`, already bound.
    void bind_sample_set(const Pipeline& pipeline, const DescriptorSets& sets) const;
    // Pushes the transforms of an object drawn at `model` through the camera, for a viewport of
    // the given aspect ratio.
    void push(const Pipeline& pipeline, const glm::mat4& model, float viewport_aspect) const;
};

class Sample {
public:
    virtual ~Sample() = default;

    // Registers the sample's parameters; called before the command line is read.
    virtual void declare(Params&) {}
    // Creates pipelines, meshes and descriptor sets, once the device exists.
    virtual void setup(Renderer&) = 0;
    // Records work that must happen before the main pass (compute, shadow maps).
    virtual void prepare(Frame&) {}
    // Records the main pass.
    virtual void draw(Frame&) = 0;
    // Called once after the last frame, with the device idle: for results the sample writes
    // out itself (a computed texture, say).
    virtual void finish(const Context&) {}
    // True while frames change by themselves, with time (a spinning model): a window then draws
    // continuously; otherwise it draws when something may have changed.
    virtual bool animated() const { return false; }

    OrbitCamera camera;                        // as set by the constructor: what R resets to
    glm::vec3 background{0.08f, 0.08f, 0.10f}; // the target's clear colour
    VkExtent2D size{800, 600};                 // frame size unless --size says otherwise
    // False where the frame shows flat pictures rather than a scene (15): the window then has
    // no orbit, pan, zoom or R, and neither --help nor the overlay offers them.
    bool moves_camera = true;
    // The window's parameter panel starts folded to its title bar: where the frame compares
    // columns side by side, it would cover most of the first; elsewhere, where it would hide
    // what the sample is about.
    bool fold_panel = false;
};

// The sample is made twice: once to read its parameters for the command line, and once inside
// the device's lifetime, so its GPU resources are destroyed before the device is.
using SampleFactory = std::unique_ptr<Sample> (*)();
int run(int argc, char** argv, const SampleInfo& info, SampleFactory make);

// A message on one line whatever it quotes: a value given with a newline or a terminal's escape
// in it has them written as C escapes.
std::string one_line(std::string_view text);

// What a loader made up for a file (ModelData::warnings: flat normals, tangents, a missing map),
// named on stderr one line each: the documented fallback, not an error.
inline void report_warnings(const std::vector<std::string>& warnings) {
    for (const std::string& warning : warnings)
        std::fprintf(stderr, "%s: warning: %s\n", kThisSample.id, one_line(warning).c_str());
}

// A --model file's geometry alone, fitted into the unit sphere (fitted_mesh), for a sample that
// draws it with no maps, with what the loader made up for its shape named (report_warnings).
inline MeshData load_fitted_mesh(const std::filesystem::path& path) {
    const ModelData model = load_gltf(path, false);
    report_warnings(model.geometry_warnings);
    return fitted_mesh(model);
}

// The main() of every sample: `return lit::run<MySample>(argc, argv);`.
template <typename S>
int run(int argc, char** argv) {
    return run(argc, argv, kThisSample, [] { return std::unique_ptr<Sample>(new S()); });
}

} // namespace lit
