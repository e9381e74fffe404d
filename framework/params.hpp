// A sample's named parameters: the lecture's quantities (light, material, kc/kl/kq, shininess).
//
// One registry serves `--set name=value`, `--help` and the window's controls, so each parameter
// is declared once, next to the variable it drives.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace lit {

// The whole of `text` as a number, in the plain form --set reads: no sign "+", no spaces, no
// hexadecimal; nothing when it is not one, or one too large for T (out_of_range says which). A
// number too small for a float is the nearest one T holds, as strtof rounds it. The command line
// and --script read numbers so too.
template <typename T>
std::optional<T> number(std::string_view text) {
    const char* const last = text.data() + text.size();
    T value{};
    auto [end, err] = std::from_chars(text.data(), last, value);
    if constexpr (std::is_floating_point_v<T>) {
        long double wide = 0;
        if (err == std::errc::result_out_of_range && end == last &&
            std::from_chars(text.data(), last, wide).ec == std::errc() && std::fabs(wide) < 1)
            return T(wide);
    }
    if (err != std::errc() || end != last)
        return std::nullopt;
    return value;
}

// `text` is a number, but one too large for T (or, for a float, an infinity).
template <typename T>
bool out_of_range(std::string_view text) {
    if constexpr (std::is_floating_point_v<T>)
        if (const std::optional<T> v = number<T>(text); v && std::isinf(*v))
            return true;
    T value{};
    const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), value);
    return err == std::errc::result_out_of_range && end == text.data() + text.size() &&
           !number<T>(text);
}

// The same, and finite (not inf or nan).
template <typename T>
std::optional<T> finite_number(std::string_view text) {
    const std::optional<T> value = number<T>(text);
    if (!value || !std::isfinite(*value))
        return std::nullopt;
    return value;
}

struct Param {
    enum class Kind { Float, Int, Bool, Vec3, Color };
    std::string name;
    std::string help;
    Kind kind;
    std::variant<float*, int*, bool*, glm::vec3*> value;
    float min = 0, max = 0; // per component for Vec3 and Color
    std::string default_text;
    // The overlay's slider for a range from 0 or above over two decades and more (shininess 1 to
    // 512, a bias 0 to 10000) is logarithmic: its useful small values take more than a pixel.
    bool logarithmic() const { return min >= 0 && max >= 100 * std::max(min, 1.0f); }
    // Why the parameter has no effect in this run, or empty (Params::ignored_when).
    std::function<std::string()> ignored;
};

// Key codes for Params::key: printable keys are their upper-case character ('A', '1', '+');
// these name the others (the values are GLFW's).
namespace keys {
inline constexpr int Right = 262, Left = 263, Down = 264, Up = 265, PageUp = 266, PageDown = 267;
inline constexpr int Escape = 256, F1 = 290, F12 = 301;

// The framework's own window keys (R, H, Esc, F1, F12), which a sample cannot rebind.
bool reserved(int key);
// "Left", "F12", "R": the label --help shows, and back (-1 when `name` is no key).
std::string label(int key);
int from_label(std::string_view name);
} // namespace keys

// A window key and what it does.
struct KeyBinding {
    int key;
    std::string label; // as --help shows it: "1", "Left", "PageUp"
    std::string help;
    std::function<void()> action;
    bool repeats = false; // held down, it acts again and again (a move, not a toggle)
};

// A command-line option of one sample, taking a value: `--height-map PATH`.
struct SampleOption {
    std::string flag; // "--height-map"
    std::string metavar;
    std::string help;
    std::string* value;
};

class Params {
public:
    void add(std::string name, float& value, float min, float max, std::string help);
    void add(std::string name, int& value, int min, int max, std::string help);
    void add(std::string name, bool& value, std::string help);
    void add(std::string name, glm::vec3& value, float min, float max, std::string help);
    void add_color(std::string name, glm::vec3& value, std::string help);

    // Binds a window key, e.g. key('1', "toggle the ambient term", [&] { ambient = !ambient; }).
    // A key held down acts once, unless it `repeats`. Throws std::logic_error for a key the
    // framework reserves (keys::reserved).
    void key(int key, std::string help, std::function<void()> action, bool repeats = false);

    // Declares a sample-specific option, e.g. option("--height-map", "PATH", path, "...").
    void option(std::string flag, std::string metavar, std::string& value, std::string help);
    // The option with this flag, or nullptr.
    const SampleOption* find_option(const std::string& flag) const;

    // Marks `name` as having no effect in a run where `why` gives a reason ("--model draws the
    // model in place of the spheres"), asked once the command line is read: the overlay shows
    // it disabled, and a --set of it is warned about.
    void ignored_when(std::string_view name, std::function<std::string()> why);
    static std::string ignored(const Param& p) { return p.ignored ? p.ignored() : std::string(); }
    // Each of `assignments` ("name=value", as --set took them) whose parameter is ignored, as a
    // warning: "--set segments=8 is ignored: ...".
    std::vector<std::string> ignored_sets(const std::vector<std::string>& assignments) const;

    // Applies "name=value"; throws UsageError naming the parameter or the value.
    void set(const std::string& assignment);

    const std::vector<Param>& all() const { return params_; }
    const Param* find(std::string_view name) const;
    const std::vector<KeyBinding>& key_bindings() const { return keys_; }
    // Runs a key's action, from the keyboard or the overlay's button, and prints each
    // parameter it changed (report_changes).
    void press(const KeyBinding& key) const;
    // Every parameter's value, as format() writes it.
    std::vector<std::string> values() const;
    // Prints each parameter whose value differs from `before` (values() taken earlier) as a
    // NAME=VALUE line, as --set takes it back.
    void report_changes(const std::vector<std::string>& before) const;
    const std::vector<SampleOption>& options() const { return options_; }
    std::string describe() const;         // the --help section on parameters
    std::string describe_keys() const;    // and on the sample's keys
    std::string describe_options() const; // and on its own options
    // The value as --set takes it; floats in the shortest text that reads back exactly.
    static std::string format(const Param& p);

private:
    Param& push(Param p);
    std::vector<Param> params_;
    std::vector<KeyBinding> keys_;
    std::vector<SampleOption> options_;
};

} // namespace lit
