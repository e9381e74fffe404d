#include "script.hpp"

#include "params.hpp"

#include <cmath>
#include <sstream>

namespace lit {

namespace {

std::string trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\n");
    if (first == std::string_view::npos)
        return {};
    const auto last = s.find_last_not_of(" \t\n");
    return std::string(s.substr(first, last - first + 1));
}

bool parse_count(std::string_view text, uint64_t& out) {
    const std::optional<uint64_t> n = number<uint64_t>(text);
    if (!n || *n == 0)
        return false;
    out = *n;
    return true;
}

// "X,Y" as two numbers.
bool parse_point(std::string_view text, double& x, double& y) {
    const size_t comma = text.find(',');
    if (comma == std::string_view::npos)
        return false;
    const std::optional<double> px = finite_number<double>(text.substr(0, comma));
    const std::optional<double> py = finite_number<double>(text.substr(comma + 1));
    if (!px || !py)
        return false;
    x = *px, y = *py;
    return true;
}

bool ends_window(const ScriptStep& s) {
    return s.kind == ScriptStep::Kind::Close ||
           (s.kind == ScriptStep::Kind::Key && s.key == keys::Escape);
}

bool is_screenshot(const ScriptStep& s) {
    return s.kind == ScriptStep::Kind::Key && s.key == keys::F12;
}

} // namespace

std::vector<ScriptStep> parse_script(const std::string& text) {
    std::vector<ScriptStep> steps;
    bool hidden = false; // by a 'hide' step not yet undone by 'show'
    size_t begin = 0;
    while (begin <= text.size()) {
        size_t end = text.find(';', begin);
        if (end == std::string::npos)
            end = text.size();
        const std::string step = trim(std::string_view(text).substr(begin, end - begin));
        begin = end + 1;
        if (step.empty())
            continue;
        const auto space = step.find(' ');
        const std::string verb = step.substr(0, space);
        const std::string arg = space == std::string::npos ? "" : trim(step.substr(space + 1));
        auto bad = [&](const std::string& why) {
            return UsageError("--script step '" + step + "': " + why);
        };
        auto no_arg = [&] {
            if (!arg.empty())
                throw bad("takes no argument");
        };
        ScriptStep s{.text = step};
        if (verb == "frames") {
            s.kind = ScriptStep::Kind::Frames;
            if (!parse_count(arg, s.frames))
                throw bad("expected a number of frames, at least 1");
        } else if (verb == "size") {
            s.kind = ScriptStep::Kind::Size;
            const auto x = arg.find('x');
            uint64_t w = 0, h = 0;
            if (x == std::string::npos || !parse_count(std::string_view(arg).substr(0, x), w) ||
                !parse_count(std::string_view(arg).substr(x + 1), h) || w > 16384 || h > 16384)
                throw bad("expected WxH, each side 1..16384");
            s.size = {uint32_t(w), uint32_t(h)};
        } else if (verb == "hide") {
            s.kind = ScriptStep::Kind::Hide;
            no_arg();
        } else if (verb == "show") {
            s.kind = ScriptStep::Kind::Show;
            no_arg();
        } else if (verb == "key") {
            s.kind = ScriptStep::Kind::Key;
            s.key = keys::from_label(arg);
            if (s.key < 0)
                throw bad("expected a key: a character, Escape, F1, F12, Left, Up, ...");
        } else if (verb == "drag") {
            s.kind = ScriptStep::Kind::Drag;
            std::istringstream words(arg);
            std::string b, from, to, more;
            if (!(words >> b >> from >> to) || (words >> more) || !parse_point(from, s.x0, s.y0) ||
                !parse_point(to, s.x1, s.y1))
                throw bad("expected left|right|shift-left X,Y X,Y");
            if (b != "left" && b != "right" && b != "shift-left")
                throw bad("the button is left, right or shift-left");
            s.button = b == "right" ? 1 : 0;
            s.shift = b == "shift-left";
        } else if (verb == "scroll") {
            s.kind = ScriptStep::Kind::Scroll;
            const std::optional<double> amount = finite_number<double>(arg);
            if (!amount)
                throw bad("expected a number of steps");
            s.amount = *amount;
        } else if (verb == "ui") {
            s.kind = ScriptStep::Kind::Ui;
            if (arg.find('=') == std::string::npos)
                throw bad("expected NAME=VALUE");
            s.assignment = arg;
        } else if (verb == "ui-state") {
            s.kind = ScriptStep::Kind::UiState;
            no_arg();
        } else if (verb == "close") {
            s.kind = ScriptStep::Kind::Close;
            no_arg();
        } else {
            throw bad("unknown step (frames, size, hide, show, key, drag, scroll, ui, ui-state, "
                      "close)");
        }
        if (!steps.empty() && ends_window(steps.back()))
            throw bad("the window is closed by the step before ('" + steps.back().text +
                      "'): nothing can follow it");
        // A hidden window presents no frames, gets no new swapchain and draws no overlay, so
        // these would wait until the step's time runs out (ui-state too, hidden before the
        // first frame: it waits for the overlay's first build).
        if (hidden && (s.kind == ScriptStep::Kind::Frames || s.kind == ScriptStep::Kind::Size ||
                       s.kind == ScriptStep::Kind::Ui || s.kind == ScriptStep::Kind::UiState ||
                       is_screenshot(s)))
            throw bad("the window is hidden by an earlier 'hide'; 'show' it first");
        if (s.kind == ScriptStep::Kind::Hide || s.kind == ScriptStep::Kind::Show)
            hidden = s.kind == ScriptStep::Kind::Hide;
        if (ends_window(s))
            hidden = false;
        steps.push_back(std::move(s));
    }
    // Nobody could close a window left hidden, and it would never present another frame.
    if (hidden)
        throw UsageError("--script ends with the window hidden: end it with 'show' or 'close'");
    return steps;
}

void Script::advance(ScriptHost& host) {
    while (next_ < steps_.size()) {
        const ScriptStep& step = steps_[next_];
        if (!started_) {
            started_ = true;
            start_frames_ = host.frames_presented();
            start_undrawable_ = host.undrawable_turns();
            deadline_ = std::chrono::steady_clock::now() + std::chrono::seconds(30);
            if (!start(host, step))
                return;
        } else if (!finished(host, step)) {
            if (std::chrono::steady_clock::now() > deadline_)
                throw Error("--script step '" + step.text + "' did not finish within 30 s");
            return;
        }
        if (step.kind == ScriptStep::Kind::UiState) {
            std::fputs(host.ui_state().c_str(), stdout);
            std::fflush(stdout);
        }
        ++next_;
        started_ = false;
    }
}

bool Script::start(ScriptHost& host, const ScriptStep& step) {
    using Kind = ScriptStep::Kind;
    switch (step.kind) {
    case Kind::Frames:
        return false;
    case Kind::Size:
        host.resize(step.size);
        break;
    case Kind::Hide:
        host.hide();
        break;
    case Kind::Show:
        host.show();
        break;
    case Kind::Key:
        host.press(step.key);
        break;
    case Kind::Drag:
        host.drag(step.button, step.shift, step.x0, step.y0, step.x1, step.y1);
        break;
    case Kind::Scroll:
        host.scroll(step.amount);
        break;
    case Kind::Ui:
        if (!host.ui_visible())
            throw Error("--script step '" + step.text + "': the overlay is hidden");
        host.ui_inject(step.assignment);
        break;
    case Kind::UiState: // printed once finished
        break;
    case Kind::Close:
        host.close();
        break;
    }
    return finished(host, step);
}

bool Script::finished(ScriptHost& host, const ScriptStep& step) const {
    using Kind = ScriptStep::Kind;
    switch (step.kind) {
    case Kind::Frames:
        return host.frames_presented() >= start_frames_ + step.frames;
    case Kind::Size: {
        const VkExtent2D e = host.swapchain_extent();
        return e.width == step.size.width && e.height == step.size.height;
    }
    case Kind::Hide:
        return host.undrawable_turns() > start_undrawable_;
    case Kind::Show:
        return host.drawable();
    case Kind::Ui:
        return !host.ui_injecting();
    case Kind::Key: // F12 saves the next frame: the steps after it are not in it
        return !is_screenshot(step) || host.frames_presented() > start_frames_;
    case Kind::UiState: // the overlay has been built: the first frame has been presented
        return host.frames_presented() > 0;
    default:
        return true;
    }
}

} // namespace lit
