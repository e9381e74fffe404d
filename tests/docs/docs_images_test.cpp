// docs/images.txt names pictures of samples that exist. Each sample's test program checks its
// own pictures against fresh renders (tests/samples/every_sample_test.cpp).
#include "docs_pictures.hpp"
#include "harness.hpp"

#include <gtest/gtest.h>

using namespace lit::test;

TEST(DocsImages, TheListNamesPictures) {
    const std::vector<Picture> list = docs_pictures();
    ASSERT_FALSE(list.empty()) << LIT_DOCS_DIR "/images.txt lists no picture";
    for (const Picture& p : list) {
        EXPECT_TRUE(p.name.ends_with(".png")) << "images.txt:" << p.line << ": " << p.name;
        EXPECT_TRUE(std::filesystem::exists(sample_path(p.sample)))
            << "images.txt:" << p.line << ": no sample " << p.sample;
    }
}
