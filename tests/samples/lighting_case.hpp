// What the lighting sample tests (04 onwards) share: the oracle's light and material filled
// from a sample's own values (its scene.hpp), and the --set text that gives the sample them.
#pragma once

#include "gltf.hpp"
#include "harness.hpp"
#include "lighting.hpp"
#include "oracle.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <string>

namespace lit::test {

inline oracle::Light to_oracle(const PointLight& l, const Terms& terms = {}) {
    oracle::Light o{l.position, l.ambient, l.diffuse, l.specular, l.kc, l.kl, l.kq, l.directional};
    if (!terms.attenuation) // the sample's switch: the factor is 1
        o.kc = 1, o.kl = 0, o.kq = 0;
    return o;
}

inline oracle::Material to_oracle(const Material& m) {
    return {m.ambient, m.diffuse, m.specular, m.shininess};
}

inline oracle::Terms to_oracle(const Terms& t) {
    return {t.ambient, t.diffuse, t.specular};
}

// Every term on but the one a sample's switch `name` ("diffuse_term") turns off.
inline Terms all_but(const std::string& name) {
    return {.ambient = name != "ambient_term",
            .diffuse = name != "diffuse_term",
            .specular = name != "specular_term"};
}

// The shortest text that parses back to exactly `v`, so sample and oracle see the same float.
inline std::string text(float v) {
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

inline std::string text(glm::vec3 v) {
    return text(v.x) + "," + text(v.y) + "," + text(v.z);
}

// "--set", "name=value" for an argument list.
template <typename T>
std::vector<std::string> set(const std::string& name, T value) {
    return {"--set", name + "=" + text(value)};
}

inline std::vector<std::string> set(const std::string& name, bool on) {
    std::string assignment = name;
    assignment += on ? "=on" : "=off"; // not name + "=" + ...: GCC 12's -Warray-bounds misfires
    return {"--set", assignment};
}

// The interior object pixels whose surface faces away from the light (L.N <= 0): past the
// terminator, where neither the diffuse nor the specular term may add anything.
inline std::vector<std::pair<int, int>> past_terminator(const oracle::Expected& e,
                                                        const oracle::Light& light) {
    std::vector<std::pair<int, int>> out;
    for (int y = 0; y < e.height; ++y)
        for (int x = 0; x < e.width; ++x) {
            const oracle::Pixel& p = e.at(x, y);
            if (p.object >= 0 && p.interior &&
                glm::dot(oracle::to_light(light, p.surface), p.surface.normal) <= 0.0f)
                out.emplace_back(x, y);
        }
    return out;
}

// The oracle's rule (2/255) cannot see a normal left unnormalized after interpolation: across
// one of the sphere's triangles it is at most about 0.5% short, one level at full brightness.
// Exact agreement can: with normalize() lavapipe's frame equals the oracle's on 99.9% of the
// pixels (one level off on the rest), without it on 66-95% of them (06 and 08's cases).
inline void expect_exact_agreement(const img::Image& frame, const oracle::Expected& expected,
                                   const std::string& tag) {
    oracle::expect_agreement(frame, expected, tag + "-exact", {}, 0, 0.99);
}

inline std::vector<std::string> operator+(std::vector<std::string> a,
                                          const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

// The sample's lecture quantities and window keys are listed by --help. (How any sample treats
// a bad --set is the framework's, tested by cli_test; 07's test checks one here too.)
inline void expect_parameters(const std::string& id, const std::vector<std::string>& names,
                              const std::vector<std::string>& keys) {
    const RunResult help = run(id, {"--help"});
    EXPECT_EQ(help.exit_code, 0) << help.err;
    for (const std::string& name : names)
        EXPECT_NE(help.out.find("\n  " + name + "  ("), std::string::npos)
            << id << " --help does not list the parameter " << name;
    for (const std::string& key : keys)
        EXPECT_NE(help.out.find("\n  " + key + " "), std::string::npos)
            << id << " --help does not list the key " << key;
}

// `mesh` saved as a glTF model at `path` without its attribute `name` ("NORMAL", "TANGENT",
// "TEXCOORD_0"): a --model file lacking it, which the loader makes up and the sample says so.
inline void save_gltf_without(const std::filesystem::path& path, const MeshData& mesh,
                              const std::string& name) {
    save_gltf(path, mesh, "without " + name);
    std::string text;
    {
        std::ifstream in(path);
        text.assign(std::istreambuf_iterator<char>(in), {});
    }
    const size_t at = text.find("\"" + name + "\": ");
    ASSERT_NE(at, std::string::npos) << "save_gltf wrote no " << name;
    // With its comma: the one after it, or before it when it is the last attribute.
    const size_t end = text.find_first_of(",}", at);
    ASSERT_NE(end, std::string::npos);
    if (text[end] == ',')
        text.erase(at, end + 1 - at);
    else
        text.erase(text.rfind(',', at), end - text.rfind(',', at));
    std::ofstream(path) << text;
}

// Sample `id` (10, 13), whose spin turns only a --model model, run without one: the spin is
// said to be ignored, and the run goes on.
inline void expect_spin_ignored_without_model(const std::string& id) {
    const RunResult r = run(id, {"--headless", "--set", "spin=1", "--output",
                                 (artifact_dir(id) / "spin.ppm").string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("--set spin=1 is ignored: only a --model model turns"), std::string::npos)
        << r.err;
}

// Sample `id` run headless with `mesh`, saved without its attribute `without`, as its --model
// (and `args` after): it renders, and names each of `warnings` on stderr as "ID: warning: ...".
inline void expect_model_warnings(const std::string& id, const MeshData& mesh,
                                  const std::string& without,
                                  const std::vector<std::string>& warnings,
                                  const std::vector<std::string>& args = {}) {
    const std::filesystem::path model = artifact_dir(id) / ("no-" + without + ".gltf");
    save_gltf_without(model, mesh, without);
    std::vector<std::string> all = {"--headless",
                                    "--size",
                                    "64x48",
                                    "--model",
                                    model.string(),
                                    "--output",
                                    (artifact_dir(id) / "x.ppm").string()};
    all.insert(all.end(), args.begin(), args.end());
    const RunResult r = run(id, all);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    for (const std::string& warning : warnings)
        EXPECT_NE(r.err.find(id + ": warning: " + warning), std::string::npos) << r.err;
}

} // namespace lit::test
