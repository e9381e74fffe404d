// 02_flat_shading: each visible face is one constant colour, its provoking corner's.
#include "harness.hpp"
#include "raycast.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>
#include <set>

using namespace lit;
using namespace lit::test;

namespace {

void expect_flat_faces(const std::string& tag, const std::vector<std::string>& args, float time,
                       float spin) {
    const img::Image frame = render(LIT_SAMPLE_ID, tag, args);
    ASSERT_FALSE(frame.empty());
    const MeshData cube = corner_cube::mesh();
    const glm::mat4 model = corner_cube::model(time, spin);

    std::map<uint32_t, std::set<img::Rgba>> colours_per_face;
    size_t compared = 0, wrong = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const PixelHit hit =
                cast_pixel(corner_cube::camera(), full_frame(frame), cube, model, x, y);
            if (!hit.centre || !hit.interior_triangle)
                continue;
            // The colour of the triangle's first vertex, as the face table says.
            const uint32_t face = hit.centre->triangle / 2;
            const img::Rgba want =
                to_rgba8(corner_cube::colors[corner_cube::faces[face].corners[0]]);
            const img::Rgba got = frame.at(x, y);
            colours_per_face[face].insert(got);
            ++compared;
            const int err = std::max(
                {std::abs(got.r - want.r), std::abs(got.g - want.g), std::abs(got.b - want.b)});
            if (err > 1 && ++wrong <= 5)
                ADD_FAILURE() << tag << ": face " << face << " pixel (" << x << ", " << y << ") is "
                              << img::to_string(got) << ", expected " << img::to_string(want);
        }
    EXPECT_EQ(wrong, 0u) << "of " << compared << " pixels inside faces";
    EXPECT_GE(colours_per_face.size(), 2u) << "visible faces";
    for (const auto& [face, colours] : colours_per_face)
        EXPECT_EQ(colours.size(), 1u)
            << "distinct colours on face " << face << " (" << tag << "): a flat face has one";
}

} // namespace

TEST(FlatShading, DefaultFrame) {
    expect_flat_faces("default", {}, 0, corner_cube::default_spin);
}

TEST(FlatShading, OtherAngles) {
    expect_flat_faces("time", {"--time", "2.2"}, 2.2f, corner_cube::default_spin);
    expect_flat_faces("spin", {"--time", "1", "--set", "spin=-2.5"}, 1.0f, -2.5f);
}
