#include "mesh.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace lit {

MeshData make_cube(float half) {
    // Each face: its normal and two in-plane axes (u, v) with u x v = normal, so the
    // corners below wind counter-clockwise seen from outside.
    struct Face {
        glm::vec3 n, u, v;
    };
    const Face faces[] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                          {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                          {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
    MeshData mesh;
    for (const Face& f : faces) {
        auto base = static_cast<uint32_t>(mesh.vertices.size());
        const glm::vec2 corners[] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (glm::vec2 c : corners) {
            Vertex v;
            v.position = half * (f.n + c.x * f.u + c.y * f.v);
            v.normal = f.n;
            v.uv = {0.5f * (c.x + 1), 0.5f * (1 - c.y)};
            v.tangent = {f.u, 1};
            mesh.vertices.push_back(v);
        }
        mesh.indices.insert(mesh.indices.end(),
                            {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return mesh;
}

MeshData make_sphere(float radius, uint32_t segments, uint32_t rings) {
    MeshData mesh;
    // Reserved: growing by push_back was most of 13_more_polygons' start-up at 256 segments.
    mesh.vertices.reserve(size_t(rings + 1) * (segments + 1));
    mesh.indices.reserve(size_t(rings) * segments * 6);
    const float pi = glm::pi<float>();
    for (uint32_t r = 0; r <= rings; ++r) {
        float v = float(r) / float(rings);
        float theta = v * pi; // from +Y (north pole) down
        for (uint32_t s = 0; s <= segments; ++s) {
            float u = float(s) / float(segments);
            float phi = u * 2 * pi;
            glm::vec3 n{std::sin(theta) * std::sin(phi), std::cos(theta),
                        std::sin(theta) * std::cos(phi)};
            Vertex vert;
            vert.position = radius * n;
            vert.normal = n;
            vert.uv = {u, v};
            vert.tangent = {std::cos(phi), 0, -std::sin(phi), 1};
            mesh.vertices.push_back(vert);
        }
    }
    const uint32_t row = segments + 1;
    for (uint32_t r = 0; r < rings; ++r)
        for (uint32_t s = 0; s < segments; ++s) {
            uint32_t a = r * row + s, b = a + row;
            if (r != 0)
                mesh.indices.insert(mesh.indices.end(), {a, b, a + 1});
            if (r != rings - 1)
                mesh.indices.insert(mesh.indices.end(), {a + 1, b, b + 1});
        }
    return mesh;
}

MeshData make_plane(float half, uint32_t cells) {
    MeshData mesh;
    for (uint32_t z = 0; z <= cells; ++z)
        for (uint32_t x = 0; x <= cells; ++x) {
            Vertex v;
            v.uv = {float(x) / float(cells), float(z) / float(cells)};
            v.position = {half * (2 * v.uv.x - 1), 0, half * (2 * v.uv.y - 1)};
            v.normal = {0, 1, 0};
            v.tangent = {1, 0, 0, 1};
            mesh.vertices.push_back(v);
        }
    const uint32_t row = cells + 1;
    for (uint32_t z = 0; z < cells; ++z)
        for (uint32_t x = 0; x < cells; ++x) {
            uint32_t a = z * row + x, b = a + row;
            mesh.indices.insert(mesh.indices.end(), {a, b, b + 1, a, b + 1, a + 1});
        }
    return mesh;
}

MeshData make_torus(float major, float minor, uint32_t segments, uint32_t sides) {
    MeshData mesh;
    const float pi = glm::pi<float>();
    for (uint32_t i = 0; i <= segments; ++i) {
        const float u = float(i) / float(segments), phi = u * 2 * pi;
        const glm::vec3 ring{std::sin(phi), 0, std::cos(phi)};
        for (uint32_t j = 0; j <= sides; ++j) {
            const float v = float(j) / float(sides), theta = v * 2 * pi;
            const glm::vec3 n = std::cos(theta) * ring + std::sin(theta) * glm::vec3(0, 1, 0);
            Vertex vert;
            vert.position = major * ring + minor * n;
            vert.normal = n;
            vert.uv = {u, v};
            // cross(n, t) points along increasing v (towards +Y outside): mirrored, so w = -1.
            vert.tangent = {std::cos(phi), 0, -std::sin(phi), -1};
            mesh.vertices.push_back(vert);
        }
    }
    const uint32_t row = sides + 1;
    for (uint32_t i = 0; i < segments; ++i)
        for (uint32_t j = 0; j < sides; ++j) {
            const uint32_t a = i * row + j, b = a + row;
            mesh.indices.insert(mesh.indices.end(), {a, b, b + 1, a, b + 1, a + 1});
        }
    return mesh;
}

Mesh::Mesh(const Context& ctx, const MeshData& data)
    : vertices_(make_device_buffer(ctx, std::as_bytes(std::span(data.vertices)),
                                   VK_BUFFER_USAGE_VERTEX_BUFFER_BIT)),
      indices_(make_device_buffer(ctx, std::as_bytes(std::span(data.indices)),
                                  VK_BUFFER_USAGE_INDEX_BUFFER_BIT)),
      index_count_(static_cast<uint32_t>(data.indices.size())) {}

void Mesh::draw(VkCommandBuffer cmd) const {
    VkDeviceSize offset = 0;
    VkBuffer vb = vertices_;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    vkCmdBindIndexBuffer(cmd, indices_, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, index_count_, 1, 0, 0, 0);
}

glm::mat4 turned(float angle, glm::vec3 centre) {
    return glm::translate(glm::mat4(1.0f), centre) *
           glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0.0f, 1.0f, 0.0f)) *
           glm::translate(glm::mat4(1.0f), -centre);
}

} // namespace lit
