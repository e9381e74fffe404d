// Meshes: the CPU description (which the tests' oracle intersects too) and its GPU buffers.
#pragma once

#include "resources.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace lit {

// The one vertex layout of the suite; shaders read the attributes they need
// (locations in shaders/common/shared.h).
struct Vertex {
    glm::vec3 position{};
    glm::vec3 normal{0, 0, 1};
    glm::vec2 uv{};
    // xyz: the direction of increasing u. w: the handedness, so that the bitangent
    // cross(normal, xyz) * w points "up" in the texture image, towards decreasing v (v runs down
    // the image, as in glTF). That is the frame glTF's normal maps, green = up, are made for.
    glm::vec4 tangent{1, 0, 0, 1};
    glm::vec4 color{1, 1, 1, 1};
};

// Triangles as an indexed list, counter-clockwise when seen from the front.
struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
};

// A cube of side 2*half centred at the origin, four vertices per face so each face has its own
// normal and UVs.
MeshData make_cube(float half = 1.0f);

// A UV sphere: `segments` around the equator, `rings` from pole to pole; smooth normals.
MeshData make_sphere(float radius, uint32_t segments, uint32_t rings);

// A square in the XZ plane (normal +Y), side 2*half, split into `cells` x `cells` quads.
MeshData make_plane(float half, uint32_t cells = 1);

// A torus around +Y: ring radius `major`, tube radius `minor`.
MeshData make_torus(float major, float minor, uint32_t segments, uint32_t sides);

// The model matrix of an object on a turntable: turned `angle` radians about the vertical axis
// (+Y) through `centre`; a sample's `spin` is radians per second, so the angle is spin x time.
glm::mat4 turned(float angle, glm::vec3 centre = glm::vec3(0.0f));

class Mesh {
public:
    Mesh() = default;
    Mesh(const Context& ctx, const MeshData& data);

    void draw(VkCommandBuffer cmd) const;
    uint32_t index_count() const { return index_count_; }

private:
    Buffer vertices_;
    Buffer indices_;
    uint32_t index_count_ = 0;
};

} // namespace lit
