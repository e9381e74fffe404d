// Runs one sample headless with the validation layer's best-practices checks on
// (--validation=best-practices) and compares the message IDs it reports with the allow-list
// (tests/best_practices_allowed.txt): a message the list does not allow for this sample fails,
// and so does an entry for this sample that no message needed.
//
//   best_practices_test <allow-list> <sample id>
#include "harness.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace lit::test;

namespace {

// The allow-list's entries that apply to `sample`, each with its line number.
std::map<std::string, int> allowed_for(const std::string& file, const std::string& sample) {
    std::ifstream in(file);
    if (!in)
        throw std::runtime_error("cannot read " + file);
    std::map<std::string, int> allowed;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::istringstream words(line);
        std::string id, who;
        if (!(words >> id) || id[0] == '#')
            continue;
        bool applies = false, any = false;
        while (words >> who) {
            any = true;
            applies = applies || who == "all" || who == sample;
        }
        if (!any)
            throw std::runtime_error(file + ":" + std::to_string(number) + ": " + id +
                                     " names no sample (\"all\" or sample ids)");
        if (applies)
            allowed[id] = number;
    }
    return allowed;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s <allow-list> <sample id>\n", argv[0]);
        return 2;
    }
    const std::string list = argv[1], sample = argv[2];
    try {
        const std::map<std::string, int> allowed = allowed_for(list, sample);
        // A few frames, so the frame loop's reuse of its frame slots is checked too.
        const std::string output = (artifact_dir(sample) / "best_practices.ppm").string();
        const RunResult r = run(sample, {"--headless", "--validation=best-practices", "--size",
                                         "160x120", "--frames", "3", "--output", output});

        std::set<std::string> seen;
        int failures = 0;
        std::istringstream lines(r.err);
        std::string line;
        while (std::getline(lines, line)) {
            // "validation warning [ID]: text" (or error), as the framework reports a message.
            const size_t open = line.find(" ["), close = line.find("]: ");
            if (!(line.starts_with("validation warning [") ||
                  line.starts_with("validation error [")) ||
                close == std::string::npos || close < open)
                continue;
            const std::string id = line.substr(open + 2, close - open - 2);
            if (!allowed.count(id) && seen.insert(id).second) {
                std::printf("not allowed for %s: %s\n", sample.c_str(), line.c_str());
                ++failures;
            }
            seen.insert(id);
        }
        for (const auto& [id, number] : allowed)
            if (!seen.count(id)) {
                std::printf("%s:%d: %s is not needed by %s: remove the entry or narrow it\n",
                            list.c_str(), number, id.c_str(), sample.c_str());
                ++failures;
            }
        // 3 is the framework's "validation messages" status; anything else is a real failure.
        const bool clean_exit = r.exit_code == 0 || (r.exit_code == 3 && !seen.empty());
        if (!clean_exit) {
            std::printf("%s exited with %d\n%s\n", r.command.c_str(), r.exit_code, r.err.c_str());
            ++failures;
        }
        if (failures == 0)
            std::printf("%s: %zu best-practices message IDs, all allowed\n", sample.c_str(),
                        seen.size());
        return failures == 0 ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "best_practices_test: %s\n", e.what());
        return 1;
    }
}
