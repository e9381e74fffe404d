// What the window's input drives: the parameter registry that --set, --help and the window's
// overlay share, and the orbit camera.
#include "camera.hpp"
#include "lighting.hpp"
#include "params.hpp"
#include "vk.hpp"

#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <vector>

using namespace lit;

// The overlay writes an edited value back through Params::set as text, and shows the --set
// options that reproduce it: the text must read back as exactly the same value.
TEST(Params, FormattedValuesReadBackExactly) {
    float f = 0;
    glm::vec3 v{};
    int i = 0;
    bool b = false;
    Params params;
    params.add("f", f, -10, 10, "");
    params.add("v", v, -1, 1, "");
    params.add_color("c", v, "");
    params.add("i", i, -5, 5, "");
    params.add("b", b, "");
    for (float value : {0.1f, 1.0f / 3.0f, -7.123457f, 0.0f, 9.999999f, 1e-7f}) {
        f = value;
        const std::string text = Params::format(params.all()[0]);
        f = 42;
        params.set("f=" + text);
        EXPECT_EQ(f, value) << text;
    }
    v = {0.3f, -0.7f, 1.0f / 7.0f};
    const glm::vec3 expected = v;
    const std::string text = Params::format(params.all()[1]);
    v = {};
    params.set("v=" + text);
    EXPECT_EQ(v, expected) << text;
    i = -3;
    EXPECT_EQ(Params::format(params.all()[3]), "-3");
    b = true;
    EXPECT_EQ(Params::format(params.all()[4]), "on");
}

// R, H, Esc, F1 and F12 belong to the framework in every sample.
TEST(Params, TheFrameworkKeysCannotBeRebound) {
    Params params;
    for (int key : {int('R'), int('H'), keys::Escape, keys::F1, keys::F12})
        EXPECT_THROW(params.key(key, "", [] {}), std::logic_error) << keys::label(key);
    params.key('1', "one", [] {});
    params.key(keys::Left, "left", [] {});
    ASSERT_EQ(params.key_bindings().size(), 2u);
    EXPECT_EQ(params.key_bindings()[1].label, "Left");
}

TEST(Params, KeyLabelsReadBack) {
    for (int key : {int('1'), int('A'), int('+'), keys::Left, keys::PageDown, keys::F12})
        EXPECT_EQ(keys::from_label(keys::label(key)), key) << keys::label(key);
    EXPECT_EQ(keys::from_label("a"), 'A');
    EXPECT_EQ(keys::from_label("Esc"), keys::Escape);
    EXPECT_EQ(keys::from_label("left"), keys::Left); // any case, as "a" is A
    EXPECT_EQ(keys::from_label("f12"), keys::F12);
    EXPECT_EQ(keys::from_label("NoSuchKey"), -1);
    EXPECT_EQ(keys::from_label(""), -1);
}

// --help's sample sections read as the framework's own options do: the help in a column of its
// own from column 22 (below a label too long for it), wrapped at word breaks to 98 columns.
TEST(Params, HelpIsInColumnsAndWrapped) {
    std::string path;
    float f = 0;
    Params params;
    const std::string words = "a few words of help, repeated to run well past one line of text;";
    params.option("--m", "PATH", path, words + " " + words);
    params.option("--a-rather-long-option", "PATH", path, "short help");
    params.add("f", f, 0, 1, words + " " + words);
    const std::string text = params.describe_options() + params.describe();
    std::istringstream in(text);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
        EXPECT_LE(line.size(), 98u) << line;
        lines.push_back(line);
    }
    ASSERT_GE(lines.size(), 8u) << text;
    EXPECT_EQ(lines[1].substr(0, 22), "  --m PATH            ") << text;
    EXPECT_EQ(lines[1].substr(22, 5), "a few") << text;
    EXPECT_EQ(lines[2].find_first_not_of(' '), 22u) << text; // the wrapped rest, in the column
    EXPECT_EQ(lines[3], "  --a-rather-long-option PATH") << text;
    EXPECT_EQ(lines[4], std::string(22, ' ') + "short help") << text;
    // The words are all there, in order, whatever the breaks.
    std::string rejoined;
    for (size_t i = 1; i <= 2; ++i)
        rejoined += (i > 1 ? " " : "") + lines[i].substr(22);
    EXPECT_EQ(rejoined, words + " " + words);
}

// The light keys stop at the ends of light_position's range, so the position they print can be
// given back with --set.
TEST(Params, LightKeysStayInTheParametersRange) {
    glm::vec3 position{19.9f, -19.9f, 0.0f};
    Params params;
    params.add("light_position", position, -20, 20, "");
    bind_light_keys(params, position);
    for (const KeyBinding& k : params.key_bindings())
        if (k.key == keys::Right || k.key == keys::PageDown)
            k.action();
    EXPECT_EQ(position, glm::vec3(20.0f, -20.0f, 0.0f));
    params.set("light_position=" + Params::format(*params.find("light_position")));
}

// However the camera is panned, orbited and zoomed, the eye stays min_distance or more from the
// target, outside the object: panning moves the point looked at, and an orbit or a zoom around
// that point would otherwise pass through the object. Each trial pans by up to a unit and a
// half, so the point looked at stays near the object, then orbits and zooms all the way in.
TEST(Camera, NoPanOrbitOrZoomTakesTheEyeInsideTheObject) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> step(-1.0f, 1.0f);
    for (int trial = 0; trial < 500; ++trial) {
        OrbitCamera camera{.target = {0.3f, -0.2f, 0.1f}, .distance = 4.0f};
        for (int i = 0; i < 8; ++i) {
            if (i == 0)
                camera.pan(0.4f * step(random), 0.4f * step(random));
            else if (i % 2)
                camera.orbit(1.5f * step(random), 0.8f * step(random));
            else
                camera.zoom(0.25f);
            const float from_target = glm::length(camera.eye() - camera.target);
            ASSERT_GE(from_target, camera.min_distance * 0.9999f)
                << "trial " << trial << ", step " << i;
        }
    }
}
