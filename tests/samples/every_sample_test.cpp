// What every sample's test program checks besides the sample's own tests, with frames from the
// same batch sample as the program's other renders:
// - its pictures in the docs: each line of docs/images.txt for it is rendered again, headless at
//   the same size, time and parameters, and compared with the committed PNG within the harness
//   tolerance (1/255 per channel; lavapipe is bit-identical in practice). A stale picture fails
//   with the command that re-renders it;
// - best practices: the batch sample runs with the layer's best-practices checks, and every
//   render fails on a message tests/best_practices_allowed.txt does not allow for the sample;
//   here, an entry for the sample that no message needed fails too, so the list cannot hide
//   more than it says. (Seen are the messages up to the last frame: one given only when the
//   sample ends would fail the render process's end, and could not be allowed.)
#include "docs_pictures.hpp"
#include "harness.hpp"

#include <gtest/gtest.h>

using namespace lit;
using namespace lit::test;

namespace lit::test {
// The sample this test program checks, defined in a file lit_sample() writes.
extern const char* const kSampleUnderTest;
} // namespace lit::test

TEST(DocsPictures, AreCurrent) {
    const std::string id = kSampleUnderTest;
    bool thumbnail = false;
    for (const Picture& p : docs_pictures()) {
        if (p.sample != id)
            continue;
        thumbnail = thumbnail || p.name == id + ".png";
        SCOPED_TRACE("docs/images.txt:" + std::to_string(p.line) + ": " + p.name);
        const std::filesystem::path committed = LIT_DOCS_DIR "/images/" + p.name;
        ASSERT_TRUE(std::filesystem::exists(committed))
            << committed << " is missing: run `cmake --build --preset default --target "
            << "docs_images`";
        const std::string tag = "docs-" + p.name.substr(0, p.name.size() - 4);
        const img::Image fresh = render(id, tag, p.args, p.size);
        ASSERT_FALSE(fresh.empty());
        const img::Image old = img::load(committed);
        ASSERT_EQ(old.width, fresh.width) << "size differs from " << p.size;
        ASSERT_EQ(old.height, fresh.height) << "size differs from " << p.size;
        const img::DiffReport report = img::diff(fresh, old, 1);
        EXPECT_EQ(report.over_tolerance, 0u)
            << committed << " is out of date (" << report.describe()
            << "): run `cmake --build --preset default --target docs_images`";
    }
    // The page's first picture, which the index and the README show.
    EXPECT_TRUE(thumbnail) << "docs/images.txt lists no " << id << ".png";
}

TEST(BestPractices, EveryAllowanceIsNeeded) {
    const std::string id = kSampleUnderTest;
    // Three frames, two in flight, so the frame loop's reuse of its frame slots is checked too.
    ASSERT_FALSE(render(id, "best-practices", {"--frames", "3"}, "160x120").empty());
    const std::set<std::string> seen = batch_messages(id);
    for (const auto& [message, line] : allowed_messages(id))
        EXPECT_TRUE(seen.count(message))
            << LIT_BEST_PRACTICES_ALLOWED ":" << line << ": " << message << " is not needed by "
            << id << ": remove the entry or narrow it";
}
