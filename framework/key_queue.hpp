// The overlay's keyboard and mouse buttons, a frame at a time.
//
// Dear ImGui 1.86's GLFW backend records only whether each key is down, and Dear ImGui reads that
// once a frame, typed characters before keys: a key pressed and released within one
// glfwPollEvents (a quick tap, a slow frame) would never be seen, and "4, Backspace, 8" would
// come out as "4". So key and character events go on in order, a frame at a time: a frame's
// events end with its first key press (the keys and modifiers down then are the ones it sees),
// and each key changes once a frame at most (a release once a frame has seen the key down, a
// press again once one has seen it up). Mouse buttons queue with the keys, as keys of their own:
// a click after typing ends the typed edit only once the typing has gone in.
#pragma once

#include <bitset>
#include <functional>
#include <vector>

struct GLFWwindow;

namespace lit {

struct KeyEvent {
    // GLFW's actions, and one of ours: a typed character, `key` its code point.
    enum Action { Release = 0, Press = 1, Repeat = 2, Character = -1 };
    // Mouse button b is key kButton0 + b (GLFW's key codes end at 348).
    static constexpr int kButton0 = 400, kButtons = 8;
    GLFWwindow* window = nullptr;
    int key = 0, scancode = 0, action = Press, mods = 0;
};

class KeyQueue {
public:
    explicit KeyQueue(std::function<void(const KeyEvent&)> deliver)
        : deliver_(std::move(deliver)) {}

    // An event from GLFW: delivered now, or once the frames it waits for have been built. A
    // repeat that would wait is dropped (held down, the key repeats again).
    void add(const KeyEvent& e);
    // A frame has been built: it has seen what was delivered before; delivers what may go to
    // the next one.
    void frame_built();
    // Events wait for frames still to be built.
    bool waiting() const { return !waiting_.empty(); }

private:
    bool can_go(const KeyEvent& e) const;
    void deliver(const KeyEvent& e);

    std::function<void(const KeyEvent&)> deliver_;
    std::vector<KeyEvent> waiting_;
    bool pressed_ = false;     // a key press went to this frame: nothing more
    std::bitset<512> changed_; // keys pressed or released in this frame (GLFW's codes: < 349)
};

} // namespace lit
