// Runs samples the way a user does (their executable, their command line) and hands the frame
// to the checks. Every run is headless, with validation (core + synchronization) on.
#pragma once

#include "imagecheck.hpp"

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace lit::test {

struct RunResult {
    int exit_code = -1;
    std::string out, err;
    std::filesystem::path output; // where --output pointed
    std::string command;
};

struct RunEnv {
    std::vector<std::string> set;     // "NAME=value" added to the environment
    std::vector<std::string> unset;   // names removed from it
    std::filesystem::path cwd;        // working directory (default: the test's)
    std::vector<std::string> wrapper; // a command the sample runs under: {"sh", "x_driver.sh", ...}
    std::filesystem::path input;      // its standard input (default: /dev/null)
};

// Runs `executable` with `args` and captures its exit code and output.
RunResult run_command(const std::string& executable, const std::vector<std::string>& args,
                      const RunEnv& env = {});

// Runs bin/<id> with `args` and captures its exit code and output. No options are added.
RunResult run(const std::string& id, const std::vector<std::string>& args, const RunEnv& env = {});

// Renders one headless frame of `id` at `size` with validation on, into
// <build dir>/test-output/<id>/<tag>.ppm (kept for inspection), and loads it. A non-zero exit
// or any validation message fails the calling test with the sample's stderr.
//
// When `args` are only --set, --time and --frames, the frame is a request to the sample running
// with --batch, started by the first such render of `id` in this test program and kept for the
// next ones (the two samples rendered last stay running); other options (a sample's own, read at
// start-up) get a process of their own, as render_alone. The batch sample runs with
// --validation=best-practices: a best-practices message the allow-list
// (tests/best_practices_allowed.txt) allows for `id` is no failure.
img::Image render(const std::string& id, const std::string& tag,
                  const std::vector<std::string>& args = {}, const std::string& size = "160x120");

// The same frame rendered by a process of its own, without --batch.
img::Image render_alone(const std::string& id, const std::string& tag,
                        const std::vector<std::string>& args = {},
                        const std::string& size = "160x120");

// The best-practices message IDs tests/best_practices_allowed.txt allows sample `id`, each with
// the number of the line that allows it.
std::map<std::string, int> allowed_messages(const std::string& id);

// The allowed message IDs the batch sample of `id` has reported since it started (empty when
// none is running).
std::set<std::string> batch_messages(const std::string& id);

// The executable of sample `id`: <build dir>/bin/<id>.
std::filesystem::path sample_path(const std::string& id);

// Where failing tests leave their images: <build dir>/test-output/<id>.
std::filesystem::path artifact_dir(const std::string& id);

} // namespace lit::test
