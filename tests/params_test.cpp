// What the window's input drives: the parameter registry that --set, --help and the window's
// overlay share, the orbit camera, and the overlay's key queue.
#include "camera.hpp"
#include "key_queue.hpp"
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
// Numbers as the command line reads them: too large for the type is none (out_of_range says
// so), too small for a float is the float nearest to it, as strtof would round.
TEST(Params, NumbersTooLargeAreOutOfRangeAndTooSmallRoundToZero) {
    using lit::number, lit::out_of_range;
    EXPECT_FALSE(number<float>("1e39"));
    EXPECT_TRUE(out_of_range<float>("1e39"));
    EXPECT_TRUE(out_of_range<float>("-1e39"));
    EXPECT_TRUE(out_of_range<int64_t>("99999999999999999999"));
    EXPECT_EQ(number<float>("1e-50"), 0.0f);
    EXPECT_EQ(number<float>("-1e-50"), -0.0f);
    EXPECT_FALSE(out_of_range<float>("1e-50"));
    EXPECT_EQ(number<double>("1e-400"), 0.0);
    EXPECT_EQ(number<float>("1e-40"), 1e-40f); // a subnormal float holds it
    for (const char* not_a_number : {"", "x", "1e", "+1", " 1", "0x1", "1e39x"}) {
        EXPECT_FALSE(number<float>(not_a_number)) << not_a_number;
        EXPECT_FALSE(out_of_range<float>(not_a_number)) << not_a_number;
    }
}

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

// Each light key moves the light along the axis its help names ("along -z", "up (+y)"), by one
// step, and along no other.
TEST(Params, LightKeysMoveAlongTheAxisTheySay) {
    glm::vec3 position{0.0f};
    Params params;
    bind_light_keys(params, position, 0.25f);
    ASSERT_EQ(params.key_bindings().size(), 6u);
    for (const KeyBinding& k : params.key_bindings()) {
        const size_t axis_at = k.help.find_last_of("xyz");
        ASSERT_NE(axis_at, std::string::npos) << k.help;
        ASSERT_GT(axis_at, 0u);
        const char sign = k.help[axis_at - 1];
        ASSERT_TRUE(sign == '+' || sign == '-') << k.help;
        glm::vec3 want{0.0f};
        want[int(k.help[axis_at] - 'x')] = sign == '+' ? 0.25f : -0.25f;
        position = glm::vec3(0.0f);
        k.action();
        EXPECT_EQ(position, want) << k.label << ": " << k.help;
    }
}

// A switch takes every spelling its error message offers, and no other, and --help lists them.
TEST(Params, SwitchesTakeTheSpellingsTheirErrorOffers) {
    bool on = false;
    Params params;
    params.add("flag", on, "");
    std::string offered;
    try {
        params.set("flag=maybe");
        FAIL() << "maybe was taken";
    } catch (const UsageError& e) {
        offered = e.what();
    }
    // "expected on/off, true/false or 1/0": each pair is a value that sets it, then one that
    // clears it.
    const std::string pairs[] = {"on/off", "true/false", "1/0"};
    const std::string help = params.describe();
    for (const std::string& pair : pairs) {
        ASSERT_NE(offered.find(pair), std::string::npos) << offered;
        std::string listed = pair;
        listed[listed.find('/')] = '|';
        EXPECT_NE(help.find(listed), std::string::npos) << help;
        params.set("flag=" + pair.substr(0, pair.find('/')));
        EXPECT_TRUE(on) << pair;
        params.set("flag=" + pair.substr(pair.find('/') + 1));
        EXPECT_FALSE(on) << pair;
    }
}

// However the camera is panned, orbited and zoomed, the eye stays min_distance or more from the
// target, outside the object: panning moves the point looked at, and an orbit or a zoom around
// that point would otherwise pass through the object. Each trial pans by up to 1.6 units
// along each of two axes, so the point looked at stays near the object, then orbits and
// zooms all the way in.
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

// A scene on a floor sets min_pitch: however far a learner drags the view down, the eye stays
// above the floor's plane (here y = 0, the target on it), and can still go up to the pole.
TEST(Camera, OrbitingStopsAtTheLowestPitch) {
    OrbitCamera camera{.pitch = 0.5f, .distance = 6.0f, .min_pitch = kAboveTheFloor};
    for (int i = 0; i < 50; ++i)
        camera.orbit(0.3f, -0.2f);
    EXPECT_FLOAT_EQ(camera.pitch, kAboveTheFloor);
    EXPECT_NEAR(camera.eye().y, 6.0f * std::sin(kAboveTheFloor), 1e-4f);
    camera.orbit(0.0f, 10.0f);
    EXPECT_FLOAT_EQ(camera.pitch, 1.55f);
    OrbitCamera free{.distance = 6.0f}; // no floor: below the horizontal too
    free.orbit(0.0f, -10.0f);
    EXPECT_FLOAT_EQ(free.pitch, -1.55f);
}

// Panned past the target, the eye that would stand inside the keep-out sphere stands where its
// ray meets the sphere on the nearer side. Looking along -z at (0, 0, -3): the ray from there
// towards +z meets the sphere of radius 1.5 around the origin at 1.5 and 4.5 along it, so an eye
// asked for at 2 stands at 1.5, at z = -1.5, and one at 4 at 4.5, z = 1.5.
TEST(Camera, AnEyeInsideTheObjectStandsOnItsNearerSide) {
    OrbitCamera camera{.panned = {0.0f, 0.0f, -3.0f}, .distance = 2.0f, .min_distance = 1.5f};
    EXPECT_NEAR(glm::distance(camera.eye(), glm::vec3(0.0f, 0.0f, -1.5f)), 0.0f, 1e-5f);
    camera.distance = 4.0f;
    EXPECT_NEAR(glm::distance(camera.eye(), glm::vec3(0.0f, 0.0f, 1.5f)), 0.0f, 1e-5f);
    camera.distance = 6.0f; // past the sphere: as asked
    EXPECT_NEAR(glm::distance(camera.eye(), glm::vec3(0.0f, 0.0f, 3.0f)), 0.0f, 1e-5f);
}

// Zoomed all the way in the eye is min_distance from the target; from there, zooming out by 2
// doubles it.
TEST(Camera, ZoomingStopsAtTheSmallestDistance) {
    OrbitCamera camera{.distance = 4.0f, .min_distance = 1.5f};
    camera.zoom(0.01f);
    EXPECT_FLOAT_EQ(glm::length(camera.eye()), 1.5f);
    camera.zoom(2.0f);
    EXPECT_FLOAT_EQ(glm::length(camera.eye()), 3.0f);
}

// Kept out of the object, the eye comes back: an orbit that swings it past the object and back,
// or a zoom out and in again, returns it to where it was (the distance asked for is kept, not
// the one the object pushed it to).
TEST(Camera, AnOrbitOrAZoomUndoneReturnsTheEye) {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> step(-1.0f, 1.0f);
    for (int trial = 0; trial < 300; ++trial) {
        OrbitCamera camera{.target = {0.3f, -0.2f, 0.1f}, .distance = 4.0f};
        camera.pan(0.4f * step(random), 0.4f * step(random));
        camera.zoom(0.01f); // all the way in
        const glm::vec3 before = camera.eye();
        const float yaw = 3.0f * step(random), pitch = 0.6f * step(random);
        camera.orbit(yaw, pitch);
        camera.orbit(-yaw, -pitch);
        ASSERT_LT(glm::length(camera.eye() - before), 1e-4f) << "trial " << trial << ": orbit";
        camera.zoom(1.25f);
        camera.zoom(0.8f);
        ASSERT_LT(glm::length(camera.eye() - before), 1e-4f) << "trial " << trial << ": zoom";
    }
}

// Events that GLFW gives in bursts (a poll's worth) come out a frame at a time: all of them, in
// order; each frame's ending at its first key press, so the keys and modifiers down in a frame
// are those down at its press; and no key changing twice in a frame, so a tap is seen down, then
// up. The bursts: taps of four keys, some held over others (a modifier), with the characters
// that follow their presses.
TEST(KeyQueue, HandsOnEventsAFrameAtATimeInOrder) {
    std::mt19937 random(3);
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<KeyEvent> in;
        bool down[4] = {};
        for (int i = 0; i < 24; ++i) {
            const int key = int(random() % 4);
            in.push_back({.key = key, .action = down[key] ? KeyEvent::Release : KeyEvent::Press});
            if (!down[key] && random() % 2)
                in.push_back({.key = 'a' + key, .action = KeyEvent::Character});
            down[key] = !down[key];
        }
        std::vector<std::vector<KeyEvent>> frames(1);
        KeyQueue queue([&](const KeyEvent& e) { frames.back().push_back(e); });
        for (size_t i = 0; i < in.size(); ++i) {
            queue.add(in[i]);
            if (random() % 4 == 0) { // a frame is built between two polls
                frames.emplace_back();
                queue.frame_built();
            }
        }
        for (int i = 0; i < 100; ++i) {
            frames.emplace_back();
            queue.frame_built();
        }
        std::vector<KeyEvent> out;
        for (const std::vector<KeyEvent>& frame : frames) {
            for (size_t i = 0; i < frame.size(); ++i) {
                const KeyEvent& e = frame[i];
                if (e.action == KeyEvent::Press) {
                    ASSERT_EQ(i + 1, frame.size()) << "trial " << trial << ": a press mid-frame";
                }
                for (size_t j = 0; j < i; ++j)
                    ASSERT_FALSE(e.action != KeyEvent::Character &&
                                 frame[j].action != KeyEvent::Character && frame[j].key == e.key)
                        << "trial " << trial << ": key " << e.key << " changed twice in a frame";
            }
            out.insert(out.end(), frame.begin(), frame.end());
        }
        ASSERT_EQ(out.size(), in.size()) << "trial " << trial;
        for (size_t i = 0; i < in.size(); ++i)
            ASSERT_TRUE(out[i].key == in[i].key && out[i].action == in[i].action)
                << "trial " << trial << ": event " << i << " out of order";
    }
}

// A repeat (a key held down) goes at once when nothing waits; behind waiting events it is
// dropped, as the key repeats again anyway.
TEST(KeyQueue, RepeatsGoAtOnceOrNotAtAll) {
    std::vector<KeyEvent> out;
    KeyQueue queue([&](const KeyEvent& e) { out.push_back(e); });
    queue.add({.key = 1, .action = KeyEvent::Press});
    queue.add({.key = 1, .action = KeyEvent::Repeat});
    queue.add({.key = 2, .action = KeyEvent::Press}); // waits for the next frame
    queue.add({.key = 1, .action = KeyEvent::Repeat});
    queue.frame_built();
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out[1].action, KeyEvent::Repeat);
    EXPECT_EQ(out[2].key, 2);
}
