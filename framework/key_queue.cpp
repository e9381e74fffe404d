#include "key_queue.hpp"

namespace lit {

namespace {

bool is_key(const KeyEvent& e) {
    return e.action != KeyEvent::Character && e.key >= 0 && e.key < 512;
}

} // namespace

void KeyQueue::add(const KeyEvent& e) {
    if (waiting_.empty() && can_go(e))
        deliver(e);
    else if (e.action != KeyEvent::Repeat)
        waiting_.push_back(e);
}

void KeyQueue::frame_built() {
    pressed_ = false;
    changed_.reset();
    size_t n = 0;
    while (n < waiting_.size() && can_go(waiting_[n]))
        deliver(waiting_[n++]);
    waiting_.erase(waiting_.begin(), waiting_.begin() + long(n));
}

bool KeyQueue::can_go(const KeyEvent& e) const {
    if (e.action == KeyEvent::Repeat)
        return true;
    return !pressed_ && (!is_key(e) || !changed_.test(size_t(e.key)));
}

void KeyQueue::deliver(const KeyEvent& e) {
    if (e.action == KeyEvent::Press)
        pressed_ = true;
    if (is_key(e) && e.action != KeyEvent::Repeat)
        changed_.set(size_t(e.key));
    deliver_(e);
}

} // namespace lit
