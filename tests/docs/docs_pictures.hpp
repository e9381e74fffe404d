// docs/images.txt, the pictures the docs show: `NAME.png SAMPLE WxH [ARGS...]` a line, fields
// separated by blanks, # comments. Read by docs_images_test (the list itself) and by every
// sample's test program (its own pictures against fresh renders).
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace lit::test {

struct Picture {
    std::string name, sample, size;
    std::vector<std::string> args;
    int line = 0;
};

inline std::vector<Picture> docs_pictures() {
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

} // namespace lit::test
