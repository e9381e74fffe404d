// --script: a test's hands on the window.
//
// The steps run in order, and each waits for its effect before the next starts, so a test is
// driven by frame counts and window state, not by sleeps:
//
//   frames N        wait until N more frames have been presented
//   size WxH        resize the window; wait until the swapchain has been rebuilt at WxH
//   hide, show      unmap / map the window (what minimising and restoring do on X11); wait
//                   until the frame loop has skipped a turn for it / can draw again
//   key NAME        press a window key (R, H, F1, F12, Escape, or a sample's key); F12 waits
//                   until the frame it saves has been presented
//   drag B X,Y X,Y  drag with button B (left, right or shift-left) between two window points
//   scroll N        scroll by N steps (positive zooms in)
//   ui NAME=VALUE   edit a parameter through its overlay widget; wait until applied
//   ui-state        print what the overlay showed in the latest frame (Overlay::state); waits
//                   for the first frame
//   close           close the window, as the window manager's close button does
//
// Steps are separated by ';'; none may follow close or key Escape. A waiting step that has not
// finished after 30 s fails the run.
#pragma once

#include "vk.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace lit {

struct ScriptStep {
    enum class Kind { Frames, Size, Hide, Show, Key, Drag, Scroll, Ui, UiState, Close };
    Kind kind;
    std::string text; // the step as written, for messages
    uint64_t frames = 0;
    VkExtent2D size{};
    int key = 0;
    int button = 0; // drag: 0 left, 1 right
    bool shift = false;
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0, amount = 0; // drag; scroll
    std::string assignment;                            // ui
};

// Throws UsageError naming the step. `ui` assignments are checked by the caller (against the
// sample's Params).
std::vector<ScriptStep> parse_script(const std::string& text);

// What the steps act on: implemented by the window's frame loop.
class ScriptHost {
public:
    virtual ~ScriptHost() = default;
    virtual uint64_t frames_presented() const = 0;
    virtual bool drawable() const = 0;
    virtual uint64_t undrawable_turns() const = 0;   // turns the loop skipped, window undrawable
    virtual VkExtent2D swapchain_extent() const = 0; // {0, 0} until the swapchain is rebuilt
    virtual void resize(VkExtent2D size) = 0;
    virtual void hide() = 0;
    virtual void show() = 0;
    virtual void press(int key) = 0;
    // A press at (x0, y0), one move to (x1, y1), and the release; button 0 is left, 1 right.
    virtual void drag(int button, bool shift, double x0, double y0, double x1, double y1) = 0;
    virtual void scroll(double dy) = 0;
    virtual bool ui_visible() const = 0;
    virtual void ui_inject(const std::string& assignment) = 0;
    virtual bool ui_injecting() const = 0;
    virtual std::string ui_state() const = 0;
    virtual void close() = 0;
};

class Script {
public:
    explicit Script(std::vector<ScriptStep> steps) : steps_(std::move(steps)) {}

    // Runs steps until one has to wait; called once per turn of the frame loop, before the
    // frame. Throws Error when a step cannot finish.
    void advance(ScriptHost& host);
    bool done() const { return next_ == steps_.size(); }
    // The step the script is at; only while not done().
    const std::string& current() const { return steps_[next_].text; }

private:
    bool start(ScriptHost& host, const ScriptStep& step); // true when already finished
    bool finished(ScriptHost& host, const ScriptStep& step) const;

    std::vector<ScriptStep> steps_;
    size_t next_ = 0;
    bool started_ = false;
    uint64_t start_frames_ = 0, start_undrawable_ = 0;
    std::chrono::steady_clock::time_point deadline_;
};

} // namespace lit
