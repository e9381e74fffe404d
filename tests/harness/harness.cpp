#include "harness.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <gtest/gtest.h>
#include <list>
#include <map>
#include <set>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace lit::test {

namespace fs = std::filesystem;

namespace {

std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// The file's text from byte `from` on.
std::string slurp(const fs::path& path, size_t from = 0) {
    std::ifstream in(path);
    in.seekg(std::streamoff(from));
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
    // The command as a shell would run it, for failure messages to show.
    r.command = "env";
    for (const auto& name : env.unset)
        r.command += " -u " + quote(name);
    for (const auto& assignment : env.set)
        r.command += " " + quote(assignment);
    std::vector<std::string> argv_text = env.wrapper;
    argv_text.push_back(executable);
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    for (const auto& a : argv_text)
        r.command += " " + quote(a);

    // Spawned directly, without a shell and env(1) in between: two processes fewer per run.
    std::vector<std::string> env_text;
    for (char** e = environ; *e; ++e) {
        const std::string entry = *e, name = entry.substr(0, entry.find('='));
        auto named = [&](const std::string& s) { return s.substr(0, s.find('=')) == name; };
        if (std::ranges::find(env.unset, name) == env.unset.end() &&
            std::ranges::none_of(env.set, named))
            env_text.push_back(entry);
    }
    env_text.insert(env_text.end(), env.set.begin(), env.set.end());
    auto pointers = [](std::vector<std::string>& strings) {
        std::vector<char*> p;
        for (std::string& s : strings)
            p.push_back(s.data());
        p.push_back(nullptr);
        return p;
    };
    const std::vector<char*> argv = pointers(argv_text), envp = pointers(env_text);

    const fs::path err_file =
        fs::temp_directory_path() / ("lit-stderr." + std::to_string(getpid()));
    const std::string input = env.input.empty() ? "/dev/null" : env.input.string();
    int out[2];
    if (pipe2(out, O_CLOEXEC) != 0)
        throw std::runtime_error("cannot make a pipe for " + r.command);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, input.c_str(), O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    if (!env.cwd.empty())
        posix_spawn_file_actions_addchdir_np(&actions, env.cwd.c_str());
    pid_t pid = -1;
    const int failed = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    close(out[1]);
    if (failed) {
        close(out[0]);
        throw std::runtime_error("cannot run " + r.command + ": " + std::strerror(failed));
    }
    std::array<char, 4096> buf;
    for (ssize_t n; (n = read(out[0], buf.data(), buf.size())) != 0;)
        if (n > 0)
            r.out.append(buf.data(), size_t(n));
        else if (errno != EINTR)
            break;
    close(out[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.err = slurp(err_file);
    fs::remove(err_file);
    return r;
}

std::map<std::string, int> allowed_messages(const std::string& id) {
    std::ifstream in(LIT_BEST_PRACTICES_ALLOWED);
    if (!in)
        throw std::runtime_error("cannot read " LIT_BEST_PRACTICES_ALLOWED);
    std::map<std::string, int> allowed;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::istringstream words(line);
        std::string message, who;
        if (!(words >> message) || message[0] == '#')
            continue;
        bool applies = false, any = false;
        while (words >> who) {
            any = true;
            applies = applies || who == "all" || who == id;
        }
        if (!any)
            throw std::runtime_error(LIT_BEST_PRACTICES_ALLOWED ":" + std::to_string(number) +
                                     ": " + message + " names no sample (\"all\" or sample ids)");
        if (applies)
            allowed[message] = number;
    }
    return allowed;
}

namespace {

// A sample started with --batch, which renders this test process's frames of it one request at
// a time: one device, one set of pipelines, one start-up of lavapipe and the validation layer for
// all of them, where a process per frame paid each every time.
class BatchSample {
public:
    explicit BatchSample(std::string id)
        : id_(std::move(id)), allowed_(allowed_messages(id_)),
          err_file_(fs::temp_directory_path() /
                    ("lit-batch-" + id_ + "." + std::to_string(getpid()))) {
        int in[2], out[2];
        if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0)
            throw std::runtime_error("cannot make pipes for " + id_);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, in[0], 0);
        posix_spawn_file_actions_adddup2(&actions, out[1], 1);
        posix_spawn_file_actions_addopen(&actions, 2, err_file_.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const std::string path = sample_path(id_).string();
        std::vector<std::string> args{path, "--batch", "--validation=best-practices"};
        std::vector<char*> argv;
        for (std::string& a : args)
            argv.push_back(a.data());
        argv.push_back(nullptr);
        const int failed =
            posix_spawn(&pid_, path.c_str(), &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        close(in[0]);
        close(out[1]);
        to_ = fdopen(in[1], "w");
        from_ = fdopen(out[0], "r");
        if (failed)
            pid_ = -1;
    }

    ~BatchSample() {
        if (to_)
            std::fclose(to_);
        if (from_)
            std::fclose(from_);
        if (pid_ > 0)
            waitpid(pid_, nullptr, 0);
        fs::remove(err_file_);
    }
    BatchSample(const BatchSample&) = delete;
    BatchSample& operator=(const BatchSample&) = delete;

    const std::string& id() const { return id_; }

    // Renders one request; false (with the test failed) when the sample could not.
    bool render(const fs::path& output, const std::string& size,
                const std::vector<std::string>& args, const std::string& command) {
        if (pid_ <= 0) {
            ADD_FAILURE() << "cannot start " << sample_path(id_);
            return false;
        }
        std::string request = "--output\n" + output.string() + "\n--size\n" + size + "\n";
        for (const std::string& a : args)
            request += a + "\n";
        request += "\n";
        {
            // A sample that has died must fail the test, not end the test program with SIGPIPE.
            // Ignored only here: the processes the tests start inherit what is ignored.
            struct sigaction ignore {
            }, before{};
            ignore.sa_handler = SIG_IGN;
            sigaction(SIGPIPE, &ignore, &before);
            std::fputs(request.c_str(), to_);
            std::fflush(to_);
            sigaction(SIGPIPE, &before, nullptr);
        }
        std::string reply;
        while (reply.rfind("done ", 0) != 0 && reply.rfind("error: ", 0) != 0) {
            reply.clear();
            for (int c; (c = std::fgetc(from_)) != EOF && c != '\n';)
                reply += char(c);
            if (std::feof(from_))
                break;
        }
        const std::string err = new_stderr();
        if (reply.rfind("done ", 0) != 0) {
            ADD_FAILURE() << command << "\n"
                          << id_ << " --batch: " << (reply.empty() ? "exited" : reply) << "\n"
                          << err << finish();
            return false;
        }
        EXPECT_EQ(not_allowed(err), "") << command;
        // The sample's own count: no message went unseen in a form the harness does not read.
        const std::string count = " validation_messages=";
        const size_t at = reply.rfind(count);
        EXPECT_TRUE(at != std::string::npos &&
                    reply.substr(at + count.size()) == std::to_string(messages_))
            << command << "\n"
            << reply << " (the harness read " << messages_ << ")\n"
            << err;
        return true;
    }

    // Ends the process: "" when it exited cleanly, else what went wrong. Status 3 (validation
    // messages) is clean when every message was an allowed one.
    std::string finish() {
        if (pid_ <= 0)
            return "";
        std::fclose(to_);
        to_ = nullptr;
        std::fclose(from_); // nothing more is read: a sample writing at exit must not block
        from_ = nullptr;
        int status = 0;
        waitpid(pid_, &status, 0);
        pid_ = -1;
        const std::string err = new_stderr();
        const std::string bad = not_allowed(err);
        const bool clean = WIFEXITED(status) && (WEXITSTATUS(status) == 0 ||
                                                 (WEXITSTATUS(status) == 3 && !seen_.empty()));
        if (clean && bad.empty())
            return "";
        return id_ + " --batch ended with " +
               (WIFEXITED(status) ? "status " + std::to_string(WEXITSTATUS(status))
                                  : "signal " + std::to_string(WTERMSIG(status))) +
               "\n" + bad + err;
    }

    // The message IDs reported so far, all of them allowed.
    const std::set<std::string>& seen() const { return seen_; }

private:
    // The validation messages in `err` ("validation LEVEL [ID]: text" lines) that the allow-list
    // does not allow for this sample. Counts every message in messages_.
    std::string not_allowed(const std::string& err) {
        std::string bad;
        std::istringstream lines(err);
        for (std::string line; std::getline(lines, line);) {
            if (!line.starts_with("validation "))
                continue;
            ++messages_;
            const size_t open = line.find(" ["), close = line.find("]: ");
            const std::string message = open < close && close != std::string::npos
                                            ? line.substr(open + 2, close - open - 2)
                                            : "";
            if (allowed_.count(message))
                seen_.insert(message);
            else
                bad +=
                    "not allowed for " + id_ + " by " LIT_BEST_PRACTICES_ALLOWED ": " + line + "\n";
        }
        return bad;
    }

    std::string new_stderr() {
        std::string text = slurp(err_file_, err_read_);
        err_read_ += text.size();
        return text;
    }

    std::string id_;
    std::map<std::string, int> allowed_;
    std::set<std::string> seen_;
    size_t messages_ = 0;
    fs::path err_file_;
    size_t err_read_ = 0;
    pid_t pid_ = -1;
    FILE* to_ = nullptr;
    FILE* from_ = nullptr;
};

// The batch samples alive, most recently used first. A test suite renders one or two samples,
// the docs pictures one sample after another: two stay alive, and the others end.
std::list<BatchSample> g_batch;

void end_batch(std::list<BatchSample>::iterator it) {
    const std::string failure = it->finish();
    EXPECT_EQ(failure, "");
    g_batch.erase(it);
}

std::list<BatchSample>::iterator find_batch(const std::string& id) {
    return std::find_if(g_batch.begin(), g_batch.end(),
                        [&](const BatchSample& b) { return b.id() == id; });
}

BatchSample& batch_sample(const std::string& id) {
    auto it = find_batch(id);
    if (it != g_batch.end())
        g_batch.splice(g_batch.begin(), g_batch, it);
    else
        g_batch.emplace_front(id);
    while (g_batch.size() > 2)
        end_batch(std::prev(g_batch.end()));
    return g_batch.front();
}

// At the end of the test program every batch sample ends, and one that exits with an error (a
// validation message its replies missed, a failure in finish) fails the program.
struct EndBatches : ::testing::Environment {
    void TearDown() override {
        while (!g_batch.empty())
            end_batch(g_batch.begin());
    }
};
const auto* const g_end_batches = ::testing::AddGlobalTestEnvironment(new EndBatches);

} // namespace

std::set<std::string> batch_messages(const std::string& id) {
    auto it = find_batch(id);
    return it == g_batch.end() ? std::set<std::string>{} : it->seen();
}

namespace {

// Options a batch request takes; any other (a sample's own, read at start-up) needs a process.
bool per_request(const std::vector<std::string>& args) {
    for (size_t i = 0; i < args.size(); i += 2)
        if (args[i] != "--set" && args[i] != "--time" && args[i] != "--frames")
            return false;
    // A request is a line per argument and ends at an empty line.
    for (const std::string& a : args)
        if (a.empty() || a.find('\n') != std::string::npos)
            return false;
    return args.size() % 2 == 0;
}

// --headless --validation --size SIZE --output OUTPUT ARGS...
std::vector<std::string> headless_args(const std::string& size, const fs::path& output,
                                       const std::vector<std::string>& args) {
    std::vector<std::string> full{"--headless", "--validation", "--size",
                                  size,         "--output",     output.string()};
    full.insert(full.end(), args.begin(), args.end());
    return full;
}

// PPM: the sample writes it without loading OpenImageIO, which keeps each frame fast.
fs::path fresh_output(const std::string& id, const std::string& tag) {
    const fs::path output = artifact_dir(id) / (tag + ".ppm");
    fs::remove(output);
    return output;
}

} // namespace

img::Image render_alone(const std::string& id, const std::string& tag,
                        const std::vector<std::string>& args, const std::string& size) {
    const fs::path output = fresh_output(id, tag);
    const RunResult r = run(id, headless_args(size, output, args));
    EXPECT_EQ(r.exit_code, 0) << r.command << "\n" << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.command << "\n" << r.err;
    if (r.exit_code != 0)
        return {};
    if (!fs::exists(output)) {
        ADD_FAILURE() << r.command << "\nsucceeded and wrote no " << output;
        return {};
    }
    return img::load(output);
}

img::Image render(const std::string& id, const std::string& tag,
                  const std::vector<std::string>& args, const std::string& size) {
    if (!per_request(args))
        return render_alone(id, tag, args, size);
    const fs::path output = fresh_output(id, tag);
    std::string command = "the same frame alone: " + quote(sample_path(id).string());
    for (const auto& a : headless_args(size, output, args))
        command += " " + quote(a == "--validation" ? "--validation=best-practices" : a);
    if (!batch_sample(id).render(output, size, args, command)) {
        g_batch.pop_front(); // reported; the next render starts it again
        return {};
    }
    if (!fs::exists(output)) {
        ADD_FAILURE() << command << "\nanswered done and wrote no " << output;
        return {};
    }
    return img::load(output);
}

} // namespace lit::test
