// Soak: thousands of frames of the most complex sample (a loaded glTF model, four maps and a
// uniform block per material, updated every frame) with validation on. After warm-up, resident
// memory may not grow by a MiB, and the framework's count of live Vulkan objects may not grow at
// all.
#include "harness.hpp"

#include <cstdio>
#include <gtest/gtest.h>

using namespace lit::test;

TEST(Soak, FiveThousandFramesHoldMemoryAndObjectsSteady) {
    const std::string out = (artifact_dir("soak") / "last.ppm").string();
    const RunResult r = run("21_gltf_model", {"--headless", "--validation", "--size", "64x64",
                                              "--frames", "5000", "--stats", "--output", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    const size_t at = r.out.find("stats: ");
    long long frames = 0, rss_warm = 0, rss_end = 0, objects_warm = 0, objects_end = 0;
    ASSERT_TRUE(at != std::string::npos &&
                std::sscanf(r.out.c_str() + at,
                            "stats: frames %lld, rss_kib %lld -> %lld, vulkan_objects %lld -> %lld",
                            &frames, &rss_warm, &rss_end, &objects_warm, &objects_end) == 5)
        << r.out;
    EXPECT_EQ(frames, 5000);
    EXPECT_LT(rss_end - rss_warm, 1024)
        << "resident memory grew from " << rss_warm << " KiB to " << rss_end << " KiB";
    EXPECT_EQ(objects_warm, objects_end) << "live Vulkan objects grew";
    EXPECT_GT(objects_warm, 10) << "the counter should see the sample's objects";
}
