// Soak: thousands of frames of the most complex sample (a loaded glTF model, four maps and a
// uniform block per material, updated every frame) with validation on. After warm-up, neither
// the heap in use nor resident memory may keep growing, and the framework's count of live Vulkan
// objects may not grow at all.
#include "harness.hpp"

#include <algorithm>
#include <cstdio>
#include <gtest/gtest.h>
#include <sstream>

using namespace lit::test;

namespace {

// The numbers after `name` in a --stats line, up to the next comma.
std::vector<long long> numbers_after(const std::string& stats, const std::string& name) {
    std::vector<long long> values;
    const size_t at = stats.find(" " + name + " ");
    if (at == std::string::npos)
        return values;
    const size_t from = at + name.size() + 2;
    std::istringstream in(stats.substr(from, stats.find(',', from) - from));
    for (long long v; in >> v;)
        values.push_back(v);
    return values;
}

// A leak grows memory in every tenth of the run; a step (an allocator taking a new block once)
// in one. So the median tenth's growth, over the whole run, is the leak.
void expect_no_lasting_growth(const std::vector<long long>& tenths, long long bound_kib,
                              const std::string& what) {
    ASSERT_EQ(tenths.size(), 10u) << what;
    std::vector<long long> growth;
    for (size_t i = 1; i < tenths.size(); ++i)
        growth.push_back(tenths[i] - tenths[i - 1]);
    std::vector<long long> sorted = growth;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    std::ostringstream steps;
    for (long long g : growth)
        steps << " " << g;
    EXPECT_LT(sorted[sorted.size() / 2] * static_cast<long long>(growth.size()), bound_kib)
        << what << " grew in most tenths of the run (KiB per tenth:" << steps.str() << ")";
}

} // namespace

TEST(Soak, ThousandsOfFramesHoldMemoryAndObjectsSteady) {
    const std::string frames = "3000";
    const std::string out = (artifact_dir("soak") / "last.ppm").string();
    const RunResult r = run("21_gltf_model", {"--headless", "--validation", "--size", "64x64",
                                              "--frames", frames, "--stats", "--output", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    const size_t at = r.out.find("stats: frames " + frames + ",");
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::string stats = r.out.substr(at, r.out.find('\n', at) - at);

    // 64 KiB over the 2700 frames after warm-up is about 24 bytes a frame.
    expect_no_lasting_growth(numbers_after(stats, "heap_kib"), 64, "the heap in use");
    // Page by page, and what is mapped outside malloc too.
    expect_no_lasting_growth(numbers_after(stats, "rss_kib"), 1024, "resident memory");
    long long objects_warm = 0, objects_end = 0;
    const size_t objects = stats.find("vulkan_objects ");
    ASSERT_TRUE(objects != std::string::npos &&
                std::sscanf(stats.c_str() + objects, "vulkan_objects %lld -> %lld", &objects_warm,
                            &objects_end) == 2)
        << stats;
    EXPECT_EQ(objects_warm, objects_end) << "live Vulkan objects grew";
    EXPECT_GT(objects_warm, 10) << "the counter should see the sample's objects";
}
