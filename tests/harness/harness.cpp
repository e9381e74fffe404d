#include "harness.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <sys/wait.h>

namespace lit::test {

namespace fs = std::filesystem;

namespace {

std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string slurp(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

fs::path artifact_dir(const std::string& id) {
    fs::path dir = fs::path(LIT_ARTIFACT_DIR) / id;
    fs::create_directories(dir);
    return dir;
}

RunResult run(const std::string& id, const std::vector<std::string>& args, const RunEnv& env) {
    return run_command(sample_path(id).string(), args, env);
}

fs::path sample_path(const std::string& id) {
    return fs::path(LIT_BIN_DIR) / id;
}

RunResult run_command(const std::string& executable, const std::vector<std::string>& args,
                      const RunEnv& env) {
    RunResult r;
    const fs::path err_file =
        fs::temp_directory_path() / ("lit-stderr." + std::to_string(getpid()));
    r.command = "env";
    for (const auto& name : env.unset)
        r.command += " -u " + quote(name);
    for (const auto& assignment : env.set)
        r.command += " " + quote(assignment);
    if (!env.wrapper.empty())
        r.command += " " + env.wrapper;
    r.command += " " + quote(executable);
    for (const auto& a : args)
        r.command += " " + quote(a);
    std::string shell = r.command + " 2>" + quote(err_file.string()) + " </dev/null";
    if (!env.cwd.empty())
        shell = "cd " + quote(env.cwd.string()) + " && " + shell;
    FILE* pipe = popen(shell.c_str(), "r");
    if (!pipe)
        throw std::runtime_error("cannot run " + r.command);
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0)
        r.out.append(buf.data(), n);
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.err = slurp(err_file);
    fs::remove(err_file);
    return r;
}

img::Image render(const std::string& id, const std::string& tag,
                  const std::vector<std::string>& args, const std::string& size) {
    // PPM: the sample writes it without loading OpenImageIO, which keeps each run fast.
    const fs::path output = artifact_dir(id) / (tag + ".ppm");
    fs::remove(output);
    std::vector<std::string> full{"--headless", "--validation", "--size",
                                  size,         "--output",     output.string()};
    full.insert(full.end(), args.begin(), args.end());
    RunResult r = run(id, full);
    EXPECT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.command << "\n" << r.err;
    if (r.exit_code != 0 || !fs::exists(output))
        return {};
    return img::load(output);
}

} // namespace lit::test
