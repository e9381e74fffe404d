// The pictures in docs/images/ are what the suite renders now: each line of docs/images.txt is
// rendered again, headless at the same size, time and parameters, and compared with the
// committed PNG within the harness tolerance (1/255 per channel; lavapipe is bit-identical in
// practice). A stale picture fails with the command that re-renders it.
#include "harness.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace lit;
using namespace lit::test;

namespace {

struct Picture {
    std::string name, sample, size;
    std::vector<std::string> args;
    int line = 0;
};

// docs/images.txt: `NAME.png SAMPLE WxH [ARGS...]`, fields separated by blanks, # comments.
std::vector<Picture> pictures() {
    std::ifstream in(LIT_DOCS_DIR "/images.txt");
    std::vector<Picture> out;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::istringstream fields(line);
        Picture p;
        if (!(fields >> p.name) || p.name.starts_with("#"))
            continue;
        fields >> p.sample >> p.size;
        for (std::string arg; fields >> arg;)
            p.args.push_back(arg);
        p.line = number;
        out.push_back(p);
    }
    return out;
}

} // namespace

TEST(DocsImages, TheListNamesPictures) {
    const std::vector<Picture> list = pictures();
    ASSERT_FALSE(list.empty()) << LIT_DOCS_DIR "/images.txt lists no picture";
    for (const Picture& p : list) {
        EXPECT_TRUE(p.name.ends_with(".png")) << "images.txt:" << p.line << ": " << p.name;
        EXPECT_TRUE(std::filesystem::exists(sample_path(p.sample)))
            << "images.txt:" << p.line << ": no sample " << p.sample;
    }
}

TEST(DocsImages, CommittedPicturesAreCurrent) {
    for (const Picture& p : pictures()) {
        SCOPED_TRACE("docs/images.txt:" + std::to_string(p.line) + ": " + p.name);
        const std::filesystem::path committed = LIT_DOCS_DIR "/images/" + p.name;
        ASSERT_TRUE(std::filesystem::exists(committed))
            << committed << " is missing: run `cmake --build --preset default --target "
            << "docs_images`";
        const std::string tag = "docs-" + p.name.substr(0, p.name.size() - 4);
        const img::Image fresh = render(p.sample, tag, p.args, p.size);
        ASSERT_FALSE(fresh.empty());
        const img::Image old = img::load(committed);
        ASSERT_EQ(old.width, fresh.width) << "size differs from " << p.size;
        ASSERT_EQ(old.height, fresh.height) << "size differs from " << p.size;
        const img::DiffReport report = img::diff(fresh, old, 1);
        EXPECT_EQ(report.over_tolerance, 0u)
            << committed << " is out of date (" << report.describe()
            << "): run `cmake --build --preset default --target docs_images`";
    }
}
