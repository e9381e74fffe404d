// Soak: thousands of frames of the most complex sample (a loaded glTF model, four maps and a
// uniform block per material, updated every frame) with validation on. After warm-up, resident
// memory may not grow by a MiB, and the framework's count of live Vulkan objects may not grow at
// all.
#include "harness.hpp"

#include <gtest/gtest.h>
#include <regex>

using namespace lit::test;

TEST(Soak, FiveThousandFramesHoldMemoryAndObjectsSteady) {
    const std::string out = (artifact_dir("soak") / "last.ppm").string();
    const RunResult r = run("21_gltf_model", {"--headless", "--validation", "--size", "64x64",
                                              "--frames", "5000", "--stats", "--output", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m,
                                  std::regex(R"(stats: frames (\d+), rss_kib (\d+) -> (\d+), )"
                                             R"(vulkan_objects (\d+) -> (\d+))")))
        << r.out;
    EXPECT_EQ(std::stoll(m[1]), 5000);
    const long long rss_warm = std::stoll(m[2]), rss_end = std::stoll(m[3]);
    EXPECT_LT(rss_end - rss_warm, 1024)
        << "resident memory grew from " << rss_warm << " KiB to " << rss_end << " KiB";
    EXPECT_EQ(std::stoll(m[4]), std::stoll(m[5])) << "live Vulkan objects grew";
    EXPECT_GT(std::stoll(m[4]), 10) << "the counter should see the sample's objects";
}
