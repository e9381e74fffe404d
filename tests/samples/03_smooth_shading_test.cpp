// 03_smooth_shading: every pixel is the perspective-correct barycentric mix of its triangle's
// vertex colours, and the two diagonal splits of one quad disagree where the lecture says.
#include "harness.hpp"
#include "raycast.hpp"
#include "scene.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace {

const std::string kSize = "360x120"; // three 120x120 panels

// Compares panel `panel` pixel by pixel with the ray-cast interpolation of `mesh`.
void expect_interpolated(const img::Image& frame, uint32_t panel, const MeshData& mesh,
                         const glm::mat4& model, const std::string& what) {
    const Viewport vp = column(frame, panel, smooth::kPanels);
    size_t compared = 0, wrong = 0;
    int max_err = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = int(vp.x); x < int(vp.x + vp.width); ++x) {
            const PixelHit hit = cast_pixel(smooth::camera(), vp, mesh, model, x, y);
            if (!hit.centre || !hit.interior_object)
                continue;
            const img::Rgba want = to_rgba8(interpolate_color(mesh, *hit.centre));
            const img::Rgba got = frame.at(x, y);
            const int err = std::max(
                {std::abs(got.r - want.r), std::abs(got.g - want.g), std::abs(got.b - want.b)});
            max_err = std::max(max_err, err);
            ++compared;
            if (err > 1 && ++wrong <= 5)
                ADD_FAILURE() << what << ": pixel (" << x << ", " << y << ") is "
                              << img::to_string(got) << ", barycentric mix is "
                              << img::to_string(want);
        }
    EXPECT_GT(compared, 500u) << what << ": too few pixels on the object";
    EXPECT_EQ(wrong, 0u) << what << ": of " << compared << " pixels, max error " << max_err;
}

// The pixel the quad's centre projects to in a panel.
std::pair<int, int> project(const img::Image& frame, uint32_t panel, glm::vec3 p) {
    const Viewport vp = column(frame, panel, smooth::kPanels);
    const glm::vec4 clip = smooth::camera().projection(vp.width / vp.height) *
                           smooth::camera().view() * glm::vec4(p, 1);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {int(vp.x + (ndc.x + 1) / 2 * vp.width), int((1 - ndc.y) / 2 * vp.height)};
}

} // namespace

TEST(SmoothShading, EveryPixelIsTheBarycentricMix) {
    for (float time : {0.0f, 1.7f}) {
        const std::string tag = time == 0 ? "default" : "time";
        const img::Image frame =
            render(LIT_SAMPLE_ID, tag, {"--time", std::to_string(time)}, kSize);
        ASSERT_FALSE(frame.empty());
        expect_interpolated(frame, 0, corner_cube::mesh(),
                            smooth::model(time, corner_cube::default_spin), tag + " cube");
        expect_interpolated(frame, 1, smooth::quad(true), glm::mat4(1), tag + " quad A-C");
        expect_interpolated(frame, 2, smooth::quad(false), glm::mat4(1), tag + " quad B-D");
    }
}

TEST(SmoothShading, TheDiagonalDecidesTheCentreColour) {
    const img::Image frame = render(LIT_SAMPLE_ID, "default", {}, kSize);
    ASSERT_FALSE(frame.empty());
    // At the centre of the quad, split A-C mixes only A and C; split B-D only B and D.
    const auto& c = smooth::quad_colors;
    const img::Rgba want_ac = to_rgba8((c[0] + c[2]) / 2.0f);
    const img::Rgba want_bd = to_rgba8((c[1] + c[3]) / 2.0f);
    // A pixel just off the exact centre, so it lies inside one triangle of either split.
    auto [x1, y1] = project(frame, 1, {0.02f, 0.0f, 0});
    auto [x2, y2] = project(frame, 2, {0.02f, 0.0f, 0});
    const img::Rgba got_ac = frame.at(x1, y1), got_bd = frame.at(x2, y2);
    auto near = [](img::Rgba a, img::Rgba b, int tol) {
        return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol &&
               std::abs(a.b - b.b) <= tol;
    };
    EXPECT_TRUE(near(got_ac, want_ac, 6))
        << "A-C centre " << img::to_string(got_ac) << " vs (A+C)/2 " << img::to_string(want_ac);
    EXPECT_TRUE(near(got_bd, want_bd, 6))
        << "B-D centre " << img::to_string(got_bd) << " vs (B+D)/2 " << img::to_string(want_bd);
    // The splits must differ by at least half of what the two mixes differ by.
    auto distance = [](img::Rgba a, img::Rgba b) {
        return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
    };
    EXPECT_GT(distance(got_ac, got_bd), distance(want_ac, want_bd) / 2)
        << "the two splits should disagree at the centre";
}
