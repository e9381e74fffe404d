#include "gltf.hpp"

#include "paths.hpp"
#include "vk.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <iterator>
#include <string_view>
#include <tiny_gltf.h>

namespace lit {

namespace fs = std::filesystem;

namespace {

constexpr int kTriangles = 4; // glTF primitive mode

// A number from the file, as a message quotes it.
std::string number_text(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// The file tinygltf reads for a uri: a uri is a URI reference, "my%20tiles.png" names
// "my tiles.png"; and tinygltf also reads '+' as a space, as web forms do.
std::string decode_uri(const std::string& uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        unsigned byte = 0;
        if (uri[i] == '+') {
            out += ' ';
        } else if (uri[i] == '%' && i + 2 < uri.size() &&
                   std::from_chars(uri.data() + i + 1, uri.data() + i + 3, byte, 16).ptr ==
                       uri.data() + i + 3) {
            out += char(byte);
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

// Decodes each image with OpenImageIO, so a glTF can reference any format it reads.
bool decode(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
            const unsigned char* bytes, int size, void*) {
    // An image embedded in the file (a buffer view, a data uri) has no name of its own: it is
    // named for what it says it is, as OpenImageIO picks its first reader by the extension.
    const std::string name = !image->uri.empty()               ? image->uri
                             : image->mimeType == "image/jpeg" ? "embedded image.jpg"
                                                               : "embedded image.png";
    try {
        ImageData pixels = decode_image({bytes, size_t(size)}, name);
        image->width = int(pixels.width);
        image->height = int(pixels.height);
        image->component = 4;
        image->bits = 8;
        image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        image->image = std::move(pixels.rgba);
        return true;
    } catch (const Error& e) {
        *err += "image " + std::to_string(index) + ": " + e.what();
        return false;
    }
}

// More elements than any model the suite lights has: a file's counts are untrusted, and a
// sparse-only accessor's zeros are allocated from its count alone.
constexpr size_t kMaxElements = size_t(1) << 24;

// Where accessor `index`'s elements, `element` bytes each, lie in its buffer. A file's offsets,
// lengths and counts are untrusted, so they are checked without arithmetic that could wrap.
struct Elements {
    const unsigned char* first = nullptr; // null: no buffer view (all zero)
    size_t stride = 0, count = 0;
};

// Accessor `index`'s element count, refused past kMaxElements.
size_t element_count(const tinygltf::Model& model, int index) {
    const tinygltf::Accessor& a = model.accessors.at(size_t(index));
    if (a.count > kMaxElements)
        throw Error("accessor " + std::to_string(index) + " has " + std::to_string(a.count) +
                    " elements, more than the " + std::to_string(kMaxElements) +
                    " the suite reads");
    return a.count;
}

Elements locate(const tinygltf::Model& model, int index, size_t element) {
    const tinygltf::Accessor& a = model.accessors.at(size_t(index));
    const std::string name = "accessor " + std::to_string(index);
    element_count(model, index);
    // Read without its substitutions, it would be the wrong geometry, said nowhere.
    if (a.sparse.isSparse)
        throw Error(name + " is sparse, which the suite does not read");
    if (a.bufferView < 0)
        return {nullptr, 0, a.count};
    const tinygltf::BufferView& view = model.bufferViews.at(size_t(a.bufferView));
    const size_t size = model.buffers.at(size_t(view.buffer)).data.size();
    if (view.byteOffset > size || view.byteLength > size - view.byteOffset)
        throw Error("buffer view " + std::to_string(a.bufferView) +
                    " lies past the end of its buffer");
    const size_t stride = view.byteStride ? view.byteStride : element;
    const size_t length = view.byteLength;
    if (a.count && (a.byteOffset > length || element > length - a.byteOffset ||
                    a.count - 1 > (length - a.byteOffset - element) / stride))
        throw Error(name + " reads past the end of its buffer view");
    return {model.buffers[size_t(view.buffer)].data.data() + view.byteOffset + a.byteOffset, stride,
            a.count};
}

// Reads accessor `index` as `n`-component floats (normalised integers become [0, 1]).
std::vector<float> read_floats(const tinygltf::Model& model, int index, int n) {
    const tinygltf::Accessor& a = model.accessors.at(size_t(index));
    const int components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    if (components != n)
        throw Error("accessor " + std::to_string(index) + " has " + std::to_string(components) +
                    " components, expected " + std::to_string(n));
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
        throw Error("accessor " + std::to_string(index) + " has an unsupported type");
    const size_t size = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType)));
    const Elements e = locate(model, index, size * size_t(n));
    std::vector<float> out(e.count * size_t(n), 0.0f);
    if (!e.first)
        return out; // all zero, as glTF defines for a sparse-only accessor without a view
    for (size_t i = 0; i < e.count; ++i)
        for (int c = 0; c < n; ++c) {
            const unsigned char* p = e.first + i * e.stride + size_t(c) * size;
            float v = 0;
            switch (a.componentType) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT:
                std::memcpy(&v, p, 4);
                break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                v = *p / 255.0f;
                break;
            default: { // unsigned short
                uint16_t u;
                std::memcpy(&u, p, 2);
                v = u / 65535.0f;
                break;
            }
            }
            out[i * size_t(n) + size_t(c)] = v;
        }
    return out;
}

std::vector<uint32_t> read_indices(const tinygltf::Model& model, int index) {
    const tinygltf::Accessor& a = model.accessors.at(size_t(index));
    if (a.bufferView < 0)
        throw Error("index accessor " + std::to_string(index) + " has no buffer view");
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        throw Error("index accessor " + std::to_string(index) + " is not unsigned integers");
    const size_t size = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType)));
    const Elements e = locate(model, index, size);
    std::vector<uint32_t> out(e.count);
    for (size_t i = 0; i < e.count; ++i) {
        uint32_t v = 0;
        std::memcpy(&v, e.first + i * e.stride, size); // little-endian, as glTF is
        out[i] = v;
    }
    return out;
}

glm::mat4 node_matrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i)
            glm::value_ptr(m)[i] = float(node.matrix[size_t(i)]);
        return m;
    }
    glm::mat4 m(1.0f);
    if (node.translation.size() == 3)
        m = glm::translate(
            m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4)
        m *= glm::mat4_cast(glm::quat(float(node.rotation[3]), float(node.rotation[0]),
                                      float(node.rotation[1]), float(node.rotation[2])));
    if (node.scale.size() == 3)
        m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
}

// `v` scaled to a largest component of 1, or zero: the vectors of a model of nanometres, whose
// products underflow a float, keep their direction.
glm::vec3 scaled_to_one(glm::vec3 v) {
    const float largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    return largest > 0 && std::isfinite(largest) ? v / largest : glm::vec3(0);
}

// The unit vector along `v`, or `otherwise` for a zero vector.
glm::vec3 direction(glm::vec3 v, glm::vec3 otherwise) {
    v = scaled_to_one(v);
    return v != glm::vec3(0) ? glm::normalize(v) : otherwise;
}

// Whether `transform` mirrors, turning the winding around: its determinant is negative, taken in
// double (a float's underflows to 0 for a node scaled by 1e-16, and overflows past 1e13).
bool mirrors(const glm::mat4& transform) {
    return glm::determinant(glm::dmat3(glm::mat3(transform))) < 0;
}

// What turns a normal under `transform`: the inverse transpose up to a positive factor (the
// cofactor matrix, less the division by the determinant, see mirrors), scaled to a largest element
// of 1.
glm::mat3 normal_matrix(const glm::mat4& transform) {
    const glm::dmat3 m{glm::mat3(transform)};
    glm::dmat3 c(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
    if (mirrors(transform)) // the cofactors are the inverse transpose times the determinant
        c = -c;
    double largest = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            largest = std::max(largest, std::abs(c[i][j]));
    return largest > 0 ? glm::mat3(c / largest) : glm::mat3(1.0f);
}

// Without normals glTF asks for flat ones: each triangle gets its own three vertices.
void make_flat_normals(MeshData& mesh) {
    MeshData flat;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        Vertex v[3] = {mesh.vertices[mesh.indices[t]], mesh.vertices[mesh.indices[t + 1]],
                       mesh.vertices[mesh.indices[t + 2]]};
        const glm::vec3 n = direction(glm::cross(scaled_to_one(v[1].position - v[0].position),
                                                 scaled_to_one(v[2].position - v[0].position)),
                                      {0, 0, 1});
        for (Vertex& vertex : v) {
            vertex.normal = n;
            flat.indices.push_back(uint32_t(flat.vertices.size()));
            flat.vertices.push_back(vertex);
        }
    }
    mesh = std::move(flat);
}

// Primitive `p`'s accessor for attribute `name`, -1 when it has none.
int attribute(const tinygltf::Primitive& p, const char* name) {
    auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
}

bool triangles(const tinygltf::Primitive& p) {
    return p.mode == kTriangles || p.mode == -1;
}

// Whether the loader reads `p`: triangles with positions (it skips the others, with a warning).
bool readable(const tinygltf::Primitive& p) {
    return triangles(p) && attribute(p, "POSITION") >= 0;
}

// What the loaded model may hold in all, vertices and indices, a mesh counted once for every
// node that draws it. The per-accessor limit does not bound a model: a file of a few hundred
// bytes can name 2^24 elements (without data: zeros) in each of many primitives, or one mesh
// under many nodes, and ask for tens of gigabytes. 1 GiB is 16.7 million vertices, or about 12
// million with a closed mesh's six indices per vertex: several times the largest models of the
// glTF sample collections (a few million vertices; the bundled ones are a few thousand).
constexpr size_t kMaxModelBytes = size_t(1) << 30;

// What the part loaded from `p` will hold, from its counts alone (each at most kMaxElements, so
// the sum cannot wrap): every vertex, or without normals three for each triangle (flat normals,
// see make_flat_normals), and its indices, whole triangles only.
size_t part_bytes(const tinygltf::Model& model, const tinygltf::Primitive& p) {
    if (!readable(p))
        return 0;
    const size_t vertices = element_count(model, attribute(p, "POSITION"));
    size_t indices = p.indices >= 0 ? element_count(model, p.indices) : vertices;
    indices -= indices % 3;
    const size_t stored = attribute(p, "NORMAL") >= 0 ? vertices : indices;
    return stored * sizeof(Vertex) + indices * sizeof(uint32_t);
}

// Calls f(primitive, transform) for each primitive of the default scene, once for every node
// that draws its mesh, with the node's transform; without a scene, for every mesh's, untransformed.
template <typename F>
void for_each_primitive(const tinygltf::Model& model, F f) {
    std::vector<bool> visited(model.nodes.size()); // by index: each node is met once
    auto node = [&](auto& self, int index, const glm::mat4& parent, int depth) -> void {
        if (depth > 64)
            throw Error("the node hierarchy is more than 64 levels deep");
        const tinygltf::Node& n = model.nodes.at(size_t(index));
        // glTF's nodes form trees: a node met twice (two parents, or twice in a scene) would be
        // drawn twice, and a few levels of that multiply into more meshes than memory holds.
        if (visited[size_t(index)])
            throw Error("node " + std::to_string(index) + " is reached twice: nodes form trees");
        visited[size_t(index)] = true;
        const glm::mat4 transform = parent * node_matrix(n);
        if (n.mesh >= 0)
            for (const tinygltf::Primitive& p : model.meshes.at(size_t(n.mesh)).primitives)
                f(p, transform);
        for (int child : n.children)
            self(self, child, transform, depth + 1);
    };
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (size_t(scene) < model.scenes.size()) {
        for (int index : model.scenes[size_t(scene)].nodes)
            node(node, index, glm::mat4(1.0f), 0);
    } else {
        for (const tinygltf::Mesh& mesh : model.meshes)
            for (const tinygltf::Primitive& p : mesh.primitives)
                f(p, glm::mat4(1.0f));
    }
}

struct Loader {
    const tinygltf::Model& model;
    ModelData& out;

    // Once each: a model of many primitives lacking normals says so once, not once a primitive.
    // `maps`: it matters only to a sample that maps the model (texture coordinates, tangents).
    void warn(const std::string& text, bool maps = false) {
        if (std::ranges::find(out.warnings, text) != out.warnings.end())
            return;
        out.warnings.push_back(text);
        if (!maps)
            out.geometry_warnings.push_back(text);
    }

    void primitive(const tinygltf::Primitive& p, const glm::mat4& transform) {
        if (!triangles(p)) {
            static const char* const kModes[] = {"points",        "lines",     "a line loop",
                                                 "a line strip",  "triangles", "a triangle strip",
                                                 "a triangle fan"};
            warn("a primitive of " +
                 (p.mode >= 0 && p.mode < 7 ? std::string(kModes[p.mode])
                                            : "mode " + std::to_string(p.mode)) +
                 " was skipped: the suite draws triangle lists");
            return;
        }
        if (!readable(p)) {
            warn("a primitive without positions was skipped");
            return;
        }
        const int position = attribute(p, "POSITION");
        // -1: none given (the default material); below, no index at all.
        if (p.material < -1 || p.material >= int(model.materials.size()))
            throw Error("a primitive's material is " + std::to_string(p.material) +
                        ", and the file has " + std::to_string(model.materials.size()));
        const std::vector<float> pos = read_floats(model, position, 3);
        const size_t count = pos.size() / 3;
        ModelPart part;
        part.material = p.material;
        part.mesh.vertices.resize(count);
        const glm::mat3 normals = normal_matrix(transform);
        for (size_t i = 0; i < count; ++i)
            part.mesh.vertices[i].position =
                glm::vec3(transform * glm::vec4(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], 1));

        // Every attribute has one element per vertex (glTF requires it; a shorter one would be
        // read past its end).
        auto read_attribute = [&](const char* name, int accessor, int n) {
            std::vector<float> values = read_floats(model, accessor, n);
            if (values.size() != count * size_t(n))
                throw Error(std::string(name) + " has " +
                            std::to_string(values.size() / size_t(n)) + " elements for " +
                            std::to_string(count) + " positions");
            return values;
        };
        const int normal = attribute(p, "NORMAL");
        if (normal >= 0) {
            const std::vector<float> n = read_attribute("NORMAL", normal, 3);
            for (size_t i = 0; i < count; ++i)
                part.mesh.vertices[i].normal =
                    direction(normals * glm::vec3(n[3 * i], n[3 * i + 1], n[3 * i + 2]), {0, 0, 1});
        }
        const int uv = attribute(p, "TEXCOORD_0");
        if (uv >= 0) {
            const std::vector<float> t = read_attribute("TEXCOORD_0", uv, 2);
            for (size_t i = 0; i < count; ++i)
                part.mesh.vertices[i].uv = {t[2 * i], t[2 * i + 1]};
        } else {
            warn("a primitive has no texture coordinates: its textures are "
                 "ignored",
                 true);
            if (p.material >= 0 && size_t(p.material) < out.materials.size()) {
                MaterialData& m = out.materials[size_t(p.material)];
                m.base_color_texture = m.metallic_roughness_texture = m.normal_texture =
                    m.occlusion_texture = -1;
            }
        }
        // A mirroring transform turns the winding around, and the bitangent: cross(N, T) of the
        // transformed N and T points the other way from the transformed bitangent.
        const bool mirrored = mirrors(transform);
        const int tangent = normal >= 0 && uv >= 0 ? attribute(p, "TANGENT") : -1;
        if (tangent >= 0) {
            const std::vector<float> t = read_attribute("TANGENT", tangent, 4);
            for (size_t i = 0; i < count; ++i)
                part.mesh.vertices[i].tangent =
                    glm::vec4(direction(glm::mat3(transform) *
                                            glm::vec3(t[4 * i], t[4 * i + 1], t[4 * i + 2]),
                                        {1, 0, 0}),
                              (t[4 * i + 3] < 0) != mirrored ? -1.0f : 1.0f);
        }
        const int color = attribute(p, "COLOR_0");
        if (color >= 0) {
            const int n =
                tinygltf::GetNumComponentsInType(uint32_t(model.accessors.at(size_t(color)).type));
            if (n != 3 && n != 4)
                throw Error("COLOR_0 has " + std::to_string(n) + " components, not 3 or 4");
            const std::vector<float> c = read_attribute("COLOR_0", color, n);
            for (size_t i = 0; i < count; ++i)
                part.mesh.vertices[i].color = {c[n * i], c[n * i + 1], c[n * i + 2],
                                               n == 4 ? c[n * i + 3] : 1.0f};
        }

        if (p.indices >= 0) {
            part.mesh.indices = read_indices(model, p.indices);
            for (uint32_t index : part.mesh.indices)
                if (index >= count)
                    throw Error("an index points past the vertices");
        } else {
            for (uint32_t i = 0; i < count; ++i)
                part.mesh.indices.push_back(i);
        }
        part.mesh.indices.resize(part.mesh.indices.size() / 3 * 3);
        // Front faces stay counter-clockwise.
        if (mirrored)
            for (size_t t = 0; t < part.mesh.indices.size(); t += 3)
                std::swap(part.mesh.indices[t + 1], part.mesh.indices[t + 2]);

        if (normal < 0) {
            make_flat_normals(part.mesh);
            warn("a primitive has no normals: flat normals were computed");
        }
        if (tangent < 0 && uv >= 0) {
            generate_tangents(part.mesh);
            // glTF: tangents are for the file's normals, and so are left with them.
            warn(attribute(p, "TANGENT") >= 0 ? "a primitive has tangents but no normals: tangents "
                                                "were generated for the flat normals"
                                              : "a primitive has no tangents: they were generated",
                 true);
        }
        if (!part.mesh.indices.empty())
            out.parts.push_back(std::move(part));
    }
};

} // namespace

void generate_tangents(MeshData& mesh) {
    std::vector<glm::vec3> tan(mesh.vertices.size(), glm::vec3(0));
    std::vector<glm::vec3> bitan(mesh.vertices.size(), glm::vec3(0));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        const Vertex &a = mesh.vertices[i[0]], &b = mesh.vertices[i[1]], &c = mesh.vertices[i[2]];
        const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-12f)
            continue; // degenerate in UV space: contributes nothing
        const float r = 1.0f / det;
        const glm::vec3 sdir = (e1 * d2.y - e2 * d1.y) * r; // direction of increasing u
        const glm::vec3 tdir = (e2 * d1.x - e1 * d2.x) * r; // direction of increasing v
        for (uint32_t k : i) {
            tan[k] += sdir;
            bitan[k] += tdir;
        }
    }
    for (size_t k = 0; k < mesh.vertices.size(); ++k) {
        Vertex& v = mesh.vertices[k];
        // Unit length first: the sum is as long as the model is large.
        const glm::vec3 along = direction(tan[k], glm::vec3(0));
        glm::vec3 t = along - v.normal * glm::dot(v.normal, along);
        if (glm::length(t) < 1e-6f) { // no UV gradient: any vector perpendicular to the normal
            const glm::vec3 axis =
                std::abs(v.normal.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            t = glm::cross(axis, v.normal);
        }
        t = glm::normalize(t);
        // The bitangent must point up the image, against increasing v (see Vertex::tangent).
        const float w = glm::dot(glm::cross(v.normal, t), bitan[k]) > 0 ? -1.0f : 1.0f;
        v.tangent = glm::vec4(t, w);
    }
}

namespace {

// tinygltf's JSON parser recurses into each array and object: a file nesting tens of thousands
// of levels deep would overflow the stack. A glTF nests about ten.
constexpr size_t kMaxJsonDepth = 1000;

size_t json_depth(std::string_view json) {
    size_t depth = 0, deepest = 0;
    bool in_string = false, escaped = false;
    for (const char c : json) {
        if (in_string) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

// A .glb's JSON: its first chunk, whose length is the little-endian word at byte 12 and whose
// data starts at byte 20 (a short file gives what there is; tinygltf names the problem).
std::string_view glb_json(std::string_view glb) {
    if (glb.size() < 20)
        return {};
    uint32_t length = 0;
    std::memcpy(&length, glb.data() + 12, 4);
    return glb.substr(20, length);
}

} // namespace

// How far from the origin a model may reach. Past it the 32-bit floats that frame and light it
// overflow, finite as its positions are, and it draws as background or unlit: a bounding box's
// diagonal squares its sides, a flat normal's length squares a cross product of two edges (the
// fourth power of their length, past 3.4e38 for edges of 4e9), and the shaders square distances
// to a light and an eye some tens of bounding radii away. A billion units is a million
// kilometres in glTF's metres (nearly three times the Moon's distance), or a thousand kilometres
// in millimetres.
constexpr float kMaxReach = 1e9f;

ModelData load_gltf(const fs::path& path, bool images) {
    const std::string what = path.string();
    const auto invalid = [&](const std::string& why) {
        return Error("cannot read model " + what + ": " + why);
    };
    if (const std::optional<std::string> why = why_unreadable(path))
        throw invalid(*why);
    note_input(path);

    tinygltf::TinyGLTF gltf;
    if (images)
        gltf.SetImageLoader(decode, nullptr);
    else
        gltf.SetImageLoader([](tinygltf::Image*, int, std::string*, std::string*, int, int,
                               const unsigned char*, int, void*) { return true; },
                            nullptr);
    // The same for the files the model's uris name: one that cannot be read is missing.
    gltf.SetFsCallbacks(
        {.FileExists = [](const std::string& name, void*) { return !why_unreadable(name); },
         .ExpandFilePath = tinygltf::ExpandFilePath,
         .ReadWholeFile =
             [](std::vector<unsigned char>* out, std::string* err, const std::string& name,
                void* user) {
                 note_input(name);
                 return tinygltf::ReadWholeFile(out, err, name, user);
             },
         .WriteWholeFile = tinygltf::WriteWholeFile,
         .user_data = nullptr});
    tinygltf::Model model;
    std::string err, warn;
    std::ifstream in(path, std::ios::binary);
    // Told from its first bytes and its size, before a large file that is not glTF is read.
    std::string head(4096, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(size_t(in.gcount()));
    const bool binary = head.starts_with("glTF");
    const size_t first =
        head.find_first_not_of(" \t\r\n", head.starts_with("\xEF\xBB\xBF") ? 3 : 0);
    if (!binary && first != std::string::npos && head[first] != '{')
        throw invalid("not glTF: neither JSON nor a binary .glb");
    std::error_code ec;
    if (const uintmax_t size = fs::file_size(path, ec); !ec && size > UINT32_MAX)
        throw invalid("it is " + std::to_string(size) +
                      " bytes, and tinygltf reads files of less than 4 GiB");
    in.clear();
    in.seekg(0);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    if (json_depth(binary ? glb_json(bytes) : bytes) > kMaxJsonDepth)
        throw invalid("its JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    // Parsed from the bytes read above; the uris it names are found beside the file.
    const std::string base_dir = path.parent_path().string();
    const auto length = static_cast<unsigned>(bytes.size());
    const bool ok =
        binary ? gltf.LoadBinaryFromMemory(&model, &err, &warn,
                                           reinterpret_cast<const unsigned char*>(bytes.data()),
                                           length, base_dir)
               : gltf.LoadASCIIFromString(&model, &err, &warn, bytes.data(), length, base_dir);
    if (!ok) {
        std::string why = err.empty() ? warn : err;
        // tinygltf quotes a data uri it could not decode whole: megabytes, for a buffer. The uri
        // runs to the " in Buffer" after it, or else to the end of its line, whatever it holds
        // (characters that are not base64, line breaks); it is said in a few words.
        const std::string data_uri = "an embedded data uri";
        for (size_t at = 0; (at = why.find("data:", at)) != std::string::npos;) {
            const std::string_view undecoded = "Failed to decode 'uri' : ";
            const bool in_buffer =
                at >= undecoded.size() &&
                why.compare(at - undecoded.size(), undecoded.size(), undecoded) == 0;
            const size_t end =
                std::min(why.size(), in_buffer ? why.find(" in Buffer\n", at) : why.find('\n', at));
            const size_t comma = why.find(',', at);
            if (comma >= end) { // not a data uri, which has a comma before its data
                at = end;
                continue;
            }
            const bool base64 = std::string_view(why).substr(at, comma - at).ends_with(";base64") &&
                                why.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                      "abcdefghijklmnopqrstuvwxyz0123456789+/=",
                                                      comma + 1) >= end;
            const std::string said =
                data_uri + " (" + std::to_string(end - comma - 1) +
                (base64 ? " characters of base64)" : " characters, not base64)");
            why.replace(at, end - at, said);
            at += said.size();
        }
        // tinygltf says "File not found" of every file the FileExists above refused: why instead.
        // It says so too of a data uri it does not decode, which is no file.
        const std::string not_found = "File not found : ";
        for (size_t at; (at = why.find(not_found)) != std::string::npos;) {
            const size_t end = std::min(why.size(), why.find('\n', at));
            const std::string uri = why.substr(at + not_found.size(), end - at - not_found.size());
            if (uri.empty()) { // a buffer without a uri, which tinygltf has said already
                why.erase(at, end - at);
                continue;
            }
            why.replace(
                at, end - at,
                "cannot read " + uri + ": " +
                    (uri.starts_with(data_uri)
                         ? "the loader reads base64 ones, of application/octet-stream or "
                           "application/gltf-buffer"
                         : why_unreadable(path.parent_path() / uri).value_or("no such file")));
        }
        while (!why.empty() && (why.back() == '\n' || why.back() == ' '))
            why.pop_back();
        for (size_t at; (at = why.find('\n')) != std::string::npos;)
            why.replace(at, 1, "; ");
        for (size_t at; (at = why.find("; ; ")) != std::string::npos;)
            why.replace(at, 4, "; ");
        if (why.empty() || why == "JSON string too short.") // "{}", say: no asset, no scene
            why = "not glTF: too short to hold a glTF document";
        throw invalid(why);
    }

    // glTF: a file that requires an extension the loader does not know must not be loaded as if
    // it were not there (a Draco-compressed mesh would draw nothing).
    if (!model.extensionsRequired.empty()) {
        std::string names;
        for (const std::string& e : model.extensionsRequired)
            names += (names.empty() ? "" : ", ") + e;
        throw invalid("it requires glTF extensions this loader does not support: " + names);
    }

    // Versions and indices tinygltf reads without checking them.
    uint32_t glb_version = 2;
    if (binary && bytes.size() >= 8)
        std::memcpy(&glb_version, bytes.data() + 4, 4); // little-endian, as is this machine
    if (glb_version != 2)
        throw invalid("a binary glTF of version " + std::to_string(glb_version) +
                      "; this loader reads glTF 2.0");
    if (!model.asset.version.starts_with("2."))
        throw invalid("it is glTF " + model.asset.version + "; this loader reads glTF 2.0");
    if (model.defaultScene >= int(model.scenes.size()))
        throw invalid("its scene is " + std::to_string(model.defaultScene) + ", and the file has " +
                      std::to_string(model.scenes.size()));
    for (size_t i = 0; i < model.textures.size(); ++i)
        if (model.textures[i].source >= int(model.images.size()))
            throw invalid("texture " + std::to_string(i) + "'s image is " +
                          std::to_string(model.textures[i].source) + ", and the file has " +
                          std::to_string(model.images.size()));

    ModelData out;
    if (!images)
        model.images.clear();
    for (const tinygltf::Image& image : model.images) {
        if (image.image.empty()) {
            out.images.emplace_back();
            const std::optional<std::string> why =
                why_unreadable(path.parent_path() / decode_uri(image.uri));
            out.warnings.push_back("texture " + image.uri + " cannot be read (" +
                                   why.value_or("no such file") +
                                   "): its map is replaced by its material factor");
        } else {
            out.images.push_back(
                ImageData{uint32_t(image.width), uint32_t(image.height), image.image});
        }
    }
    auto texture_image = [&](int texture) {
        if (texture >= int(model.textures.size()))
            throw invalid("a material's texture is " + std::to_string(texture) +
                          ", and the file has " + std::to_string(model.textures.size()));
        if (texture < 0)
            return -1;
        const int source = model.textures[size_t(texture)].source;
        if (source < 0 || size_t(source) >= out.images.size() || !out.images[size_t(source)])
            return -1;
        return source;
    };
    for (const tinygltf::Material& m : model.materials) {
        MaterialData mat;
        mat.name = m.name;
        // glTF holds these factors to 0..1; past it, the lighting they scale goes out of range
        // too (a roughness of 1e30 turned the model black).
        auto factor = [&](double v, const std::string& what) {
            if (!(v >= 0.0 && v <= 1.0))
                throw invalid("material " + std::to_string(out.materials.size()) + "'s " + what +
                              " is " + number_text(v) + ", outside glTF's 0..1");
            return float(v);
        };
        const auto& pbr = m.pbrMetallicRoughness;
        for (size_t i = 0; i < 4; ++i)
            mat.base_color[int(i)] =
                factor(pbr.baseColorFactor[i], "baseColorFactor[" + std::to_string(i) + "]");
        mat.metallic = factor(pbr.metallicFactor, "metallicFactor");
        mat.roughness = factor(pbr.roughnessFactor, "roughnessFactor");
        if (!std::isfinite(float(m.normalTexture.scale)))
            throw invalid("material " + std::to_string(out.materials.size()) +
                          "'s normalTexture.scale is " + number_text(m.normalTexture.scale) +
                          ", not a finite float");
        mat.normal_scale = float(m.normalTexture.scale);
        mat.occlusion_strength = factor(m.occlusionTexture.strength, "occlusionTexture.strength");
        mat.base_color_texture = texture_image(pbr.baseColorTexture.index);
        mat.metallic_roughness_texture = texture_image(pbr.metallicRoughnessTexture.index);
        mat.normal_texture = texture_image(m.normalTexture.index);
        mat.occlusion_texture = texture_image(m.occlusionTexture.index);
        out.materials.push_back(mat);
    }

    Loader loader{model, out};
    try {
        // Added up before anything is read, so a model over the budget allocates nothing.
        size_t bytes = 0;
        for_each_primitive(model, [&](const tinygltf::Primitive& p, const glm::mat4&) {
            bytes += part_bytes(model, p);
            if (bytes > kMaxModelBytes)
                throw Error("its meshes would take more than " +
                            std::to_string(kMaxModelBytes >> 20) +
                            " MiB of vertices and indices, the most the suite loads (a mesh "
                            "counts once for every node that draws it)");
        });
        for_each_primitive(model, [&](const tinygltf::Primitive& p, const glm::mat4& transform) {
            loader.primitive(p, transform);
        });
    } catch (const std::out_of_range&) {
        throw invalid("an index points past the end of a list");
    } catch (const Error& e) {
        throw invalid(e.what());
    }
    if (out.parts.empty()) {
        // What was skipped is why.
        std::string skipped;
        for (const std::string& warning : out.warnings)
            skipped += (skipped.empty() ? " (" : "; ") + warning;
        throw invalid("it has no triangles" + (skipped.empty() ? "" : skipped + ")"));
    }
    // Such a model would draw nothing, or nothing that can be framed (and positions that are
    // not finite numbers, which make an area of NaN, are refused with the bounds below).
    bool area = false;
    for (const ModelPart& part : out.parts) {
        const auto& v = part.mesh.vertices;
        for (size_t t = 0; t + 2 < part.mesh.indices.size() && !area; t += 3) {
            const glm::vec3 a = v[part.mesh.indices[t]].position;
            // Not its length, whose square underflows for a model of nanometres.
            area = glm::cross(v[part.mesh.indices[t + 1]].position - a,
                              v[part.mesh.indices[t + 2]].position - a) != glm::vec3(0.0f);
        }
    }
    if (!area)
        throw invalid("none of its triangles has an area");

    out.bounds_min = glm::vec3(std::numeric_limits<float>::max());
    out.bounds_max = glm::vec3(std::numeric_limits<float>::lowest());
    for (const ModelPart& part : out.parts)
        for (const Vertex& v : part.mesh.vertices) {
            if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) ||
                !std::isfinite(v.position.z))
                throw invalid("a position, once transformed, is not a finite number");
            out.bounds_min = glm::min(out.bounds_min, v.position);
            out.bounds_max = glm::max(out.bounds_max, v.position);
        }
    const glm::vec3 reach = glm::max(glm::abs(out.bounds_min), glm::abs(out.bounds_max));
    const float farthest = std::max({reach.x, reach.y, reach.z});
    if (farthest > kMaxReach) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "its positions reach %g from the origin, more than the %g within which the "
                      "suite can frame and light a model",
                      double(farthest), double(kMaxReach));
        throw invalid(text);
    }
    return out;
}

MeshData fitted_mesh(const ModelData& model, float radius) {
    const glm::vec3 centre = (model.bounds_min + model.bounds_max) * 0.5f;
    const float half_diagonal = glm::length(model.bounds_max - model.bounds_min) * 0.5f;
    const float scale = radius / half_diagonal; // load_gltf refuses a model without an area
    MeshData out;
    for (const ModelPart& part : model.parts) {
        const auto base = uint32_t(out.vertices.size());
        for (Vertex v : part.mesh.vertices) {
            v.position = (v.position - centre) * scale; // a uniform scale keeps the normals
            out.vertices.push_back(v);
        }
        for (uint32_t i : part.mesh.indices)
            out.indices.push_back(base + i);
    }
    return out;
}

OrbitCamera unit_sphere_view(OrbitCamera camera) {
    camera.target = glm::vec3(0.0f);
    camera.distance = 1.0f / std::tan(camera.fov_y * 0.5f);
    camera.min_pitch = OrbitCamera{}.min_pitch; // a model has no floor under it
    return camera;
}

void save_gltf(const fs::path& path, const MeshData& mesh, const std::string& name,
               const MaterialFiles* material) {
    const bool binary = path.extension() == ".glb";
    tinygltf::Model model;
    tinygltf::Buffer buffer;
    auto append = [&](const void* data, size_t bytes) {
        const size_t offset = buffer.data.size();
        buffer.data.resize(offset + bytes);
        std::memcpy(buffer.data.data() + offset, data, bytes);
        return offset;
    };
    auto add_accessor = [&](const std::vector<float>& values, int type, int components,
                            int target) {
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = append(values.data(), values.size() * 4);
        view.byteLength = values.size() * 4;
        view.target = target;
        model.bufferViews.push_back(view);
        tinygltf::Accessor a;
        a.bufferView = int(model.bufferViews.size() - 1);
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.count = values.size() / size_t(components);
        a.type = type;
        if (type == TINYGLTF_TYPE_VEC3) { // glTF requires bounds on positions
            a.minValues = {1e30, 1e30, 1e30};
            a.maxValues = {-1e30, -1e30, -1e30};
            for (size_t i = 0; i < a.count; ++i)
                for (int c = 0; c < 3; ++c) {
                    a.minValues[size_t(c)] =
                        std::min(a.minValues[size_t(c)], double(values[3 * i + c]));
                    a.maxValues[size_t(c)] =
                        std::max(a.maxValues[size_t(c)], double(values[3 * i + c]));
                }
        }
        model.accessors.push_back(a);
        return int(model.accessors.size() - 1);
    };
    std::vector<float> pos, nrm, uv, tan;
    for (const Vertex& v : mesh.vertices) {
        pos.insert(pos.end(), {v.position.x, v.position.y, v.position.z});
        nrm.insert(nrm.end(), {v.normal.x, v.normal.y, v.normal.z});
        uv.insert(uv.end(), {v.uv.x, v.uv.y});
        tan.insert(tan.end(), {v.tangent.x, v.tangent.y, v.tangent.z, v.tangent.w});
    }
    tinygltf::Primitive prim;
    prim.mode = kTriangles;
    prim.attributes["POSITION"] =
        add_accessor(pos, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
    // Only positions carry min/max; the normals' accessor must not, so clear it.
    prim.attributes["NORMAL"] =
        add_accessor(nrm, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER);
    model.accessors.back().minValues.clear();
    model.accessors.back().maxValues.clear();
    prim.attributes["TEXCOORD_0"] =
        add_accessor(uv, TINYGLTF_TYPE_VEC2, 2, TINYGLTF_TARGET_ARRAY_BUFFER);
    prim.attributes["TANGENT"] =
        add_accessor(tan, TINYGLTF_TYPE_VEC4, 4, TINYGLTF_TARGET_ARRAY_BUFFER);

    tinygltf::BufferView index_view;
    index_view.buffer = 0;
    index_view.byteOffset = append(mesh.indices.data(), mesh.indices.size() * 4);
    index_view.byteLength = mesh.indices.size() * 4;
    index_view.target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
    model.bufferViews.push_back(index_view);
    tinygltf::Accessor indices;
    indices.bufferView = int(model.bufferViews.size() - 1);
    indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    indices.count = mesh.indices.size();
    indices.type = TINYGLTF_TYPE_SCALAR;
    model.accessors.push_back(indices);
    prim.indices = int(model.accessors.size() - 1);

    if (material) {
        const MaterialData& f = material->factors;
        tinygltf::Material mat;
        mat.name = f.name.empty() ? name : f.name;
        mat.pbrMetallicRoughness.baseColorFactor = {f.base_color.r, f.base_color.g, f.base_color.b,
                                                    f.base_color.a};
        mat.pbrMetallicRoughness.metallicFactor = f.metallic;
        mat.pbrMetallicRoughness.roughnessFactor = f.roughness;
        // One texture per map file, referring to the file (.gltf) or to its bytes in the
        // buffer (.glb); -1 where the material has no map.
        auto texture = [&](const fs::path& file) {
            if (file.empty())
                return -1;
            tinygltf::Image image;
            if (binary) {
                std::ifstream in(file, std::ios::binary);
                const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
                if (bytes.empty())
                    throw Error("cannot read " + file.string() + ": missing or empty");
                tinygltf::BufferView view;
                view.buffer = 0;
                view.byteOffset = append(bytes.data(), bytes.size());
                view.byteLength = bytes.size();
                buffer.data.resize((buffer.data.size() + 3) / 4 * 4); // keep views aligned
                model.bufferViews.push_back(view);
                image.bufferView = int(model.bufferViews.size() - 1);
                image.mimeType = file.extension() == ".jpg" ? "image/jpeg" : "image/png";
            } else {
                image.uri = fs::relative(file, path.parent_path()).generic_string();
            }
            model.images.push_back(image);
            tinygltf::Texture t;
            t.source = int(model.images.size() - 1);
            model.textures.push_back(t);
            return int(model.textures.size() - 1);
        };
        mat.pbrMetallicRoughness.baseColorTexture.index = texture(material->base_color);
        mat.pbrMetallicRoughness.metallicRoughnessTexture.index =
            texture(material->metallic_roughness);
        mat.normalTexture.index = texture(material->normal);
        mat.normalTexture.scale = f.normal_scale;
        mat.occlusionTexture.index = texture(material->occlusion);
        mat.occlusionTexture.strength = f.occlusion_strength;
        model.materials.push_back(mat);
        prim.material = 0;
    }
    // A .gltf with a material keeps its buffer beside it, as models made to be edited do.
    const bool external_buffer = material && !binary;
    if (external_buffer)
        buffer.uri = path.stem().string() + ".bin";
    model.buffers.push_back(std::move(buffer));
    tinygltf::Mesh m;
    m.name = name;
    m.primitives.push_back(prim);
    model.meshes.push_back(m);
    tinygltf::Node node;
    node.mesh = 0;
    node.name = name;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    model.asset.version = "2.0";
    model.asset.generator = "lit asset generator";

    tinygltf::TinyGLTF gltf;
    // Images are never re-encoded: a .gltf refers to the files as they are, a .glb holds their
    // bytes. A writer that declines keeps each image's uri.
    gltf.SetImageWriter([](const std::string*, const std::string*, const tinygltf::Image*, bool,
                           std::string*, void*) { return false; },
                        nullptr);
    if (!gltf.WriteGltfSceneToFile(&model, path.string(), true, !external_buffer, !binary, binary))
        throw Error("cannot write model " + path.string());
}

} // namespace lit
