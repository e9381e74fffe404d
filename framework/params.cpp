#include "params.hpp"

#include "vk.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace lit {

namespace {

std::string range_text(const Param& p) {
    std::ostringstream s;
    s << p.min << ".." << p.max;
    return s.str();
}

} // namespace

Param& Params::push(Param p) {
    params_.push_back(std::move(p));
    params_.back().default_text = format(params_.back());
    return params_.back();
}

void Params::add(std::string name, float& value, float min, float max, std::string help) {
    push({std::move(name), std::move(help), Param::Kind::Float, &value, min, max, {}});
}

void Params::add(std::string name, int& value, int min, int max, std::string help) {
    push({std::move(name), std::move(help), Param::Kind::Int, &value, float(min), float(max), {}});
}

void Params::add(std::string name, bool& value, std::string help) {
    push({std::move(name), std::move(help), Param::Kind::Bool, &value, 0, 1, {}});
}

void Params::add(std::string name, glm::vec3& value, float min, float max, std::string help) {
    push({std::move(name), std::move(help), Param::Kind::Vec3, &value, min, max, {}});
}

void Params::add_color(std::string name, glm::vec3& value, std::string help) {
    push({std::move(name), std::move(help), Param::Kind::Color, &value, 0, 1, {}});
}

namespace {

// Shortest text that parses back to the same float, so a value read off the overlay and given
// to --set reproduces the frame exactly.
void put(std::string& out, float v) {
    char buf[32];
    auto [end, err] = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, err == std::errc() ? end : buf);
}

} // namespace

void Params::press(const KeyBinding& key) const {
    const std::vector<std::string> before = values();
    key.action();
    report_changes(before);
}

std::vector<std::string> Params::values() const {
    std::vector<std::string> v;
    for (const Param& p : params_)
        v.push_back(format(p));
    return v;
}

void Params::report_changes(const std::vector<std::string>& before) const {
    for (size_t i = 0; i < before.size() && i < params_.size(); ++i)
        if (const std::string now = format(params_[i]); now != before[i])
            std::printf("%s=%s\n", params_[i].name.c_str(), now.c_str());
    std::fflush(stdout);
}

std::string Params::format(const Param& p) {
    std::string s;
    switch (p.kind) {
    case Param::Kind::Float:
        put(s, *std::get<float*>(p.value));
        break;
    case Param::Kind::Int:
        s = std::to_string(*std::get<int*>(p.value));
        break;
    case Param::Kind::Bool:
        s = *std::get<bool*>(p.value) ? "on" : "off";
        break;
    case Param::Kind::Vec3:
    case Param::Kind::Color: {
        const glm::vec3& v = *std::get<glm::vec3*>(p.value);
        for (int i = 0; i < 3; ++i) {
            if (i)
                s += ',';
            put(s, v[i]);
        }
        break;
    }
    }
    return s;
}

void Params::set(const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw UsageError("--set expects name=value, got '" + assignment + "'");
    const std::string name = assignment.substr(0, eq);
    const std::string text = assignment.substr(eq + 1);
    Param* param = nullptr;
    for (Param& p : params_)
        if (p.name == name)
            param = &p;
    if (!param)
        throw UsageError("--set: unknown parameter '" + name + "'");
    auto bad = [&](const std::string& why) {
        return UsageError("--set " + name + "=" + text + ": " + why);
    };
    auto in_range = [&](float v) { return v >= param->min && v <= param->max; };

    switch (param->kind) {
    case Param::Kind::Float: {
        const std::optional<float> parsed = finite_number<float>(text);
        if (!parsed && out_of_range<float>(text))
            throw bad("out of range " + range_text(*param));
        if (!parsed)
            throw bad("not a number");
        const float v = *parsed;
        if (!in_range(v))
            throw bad("out of range " + range_text(*param));
        *std::get<float*>(param->value) = v;
        break;
    }
    case Param::Kind::Int: {
        const std::optional<int> parsed = number<int>(text);
        if (!parsed && out_of_range<int>(text))
            throw bad("out of range " + range_text(*param));
        if (!parsed)
            throw bad("not an integer");
        const int v = *parsed;
        if (!in_range(float(v)))
            throw bad("out of range " + range_text(*param));
        *std::get<int*>(param->value) = v;
        break;
    }
    case Param::Kind::Bool:
        if (text == "on" || text == "true" || text == "1")
            *std::get<bool*>(param->value) = true;
        else if (text == "off" || text == "false" || text == "0")
            *std::get<bool*>(param->value) = false;
        else
            throw bad("expected on/off, true/false or 1/0");
        break;
    case Param::Kind::Vec3:
    case Param::Kind::Color: {
        glm::vec3 v;
        std::string_view rest = text;
        for (int i = 0; i < 3; ++i) {
            auto comma = rest.find(',');
            const std::string_view part = rest.substr(0, comma);
            const std::optional<float> component = finite_number<float>(part);
            if ((i < 2) != (comma != std::string_view::npos))
                throw bad(param->kind == Param::Kind::Color ? "expected three numbers r,g,b"
                                                            : "expected three numbers x,y,z");
            if (!component && out_of_range<float>(part))
                throw bad("component out of range " + range_text(*param));
            if (!component)
                throw bad("'" + std::string(part) + "' is not a number");
            v[i] = *component;
            if (!in_range(v[i]))
                throw bad("component out of range " + range_text(*param));
            rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
        }
        *std::get<glm::vec3*>(param->value) = v;
        break;
    }
    }
}

namespace keys {

namespace {
constexpr std::pair<int, const char*> kNamed[] = {
    {Right, "Right"},       {Left, "Left"},     {Down, "Down"}, {Up, "Up"},   {PageUp, "PageUp"},
    {PageDown, "PageDown"}, {Escape, "Escape"}, {F1, "F1"},     {F12, "F12"},
};
} // namespace

bool reserved(int key) {
    return key == 'R' || key == 'H' || key == Escape || key == F1 || key == F12;
}

std::string label(int key) {
    for (const auto& [code, name] : kNamed)
        if (code == key)
            return name;
    return std::string(1, char(key));
}

int from_label(std::string_view name) {
    // Named keys in any case, as single characters are ("r" is R, so "left" is Left).
    auto same = [name](std::string_view label) {
        return name.size() == label.size() &&
               std::equal(name.begin(), name.end(), label.begin(), [](char a, char b) {
                   return std::tolower(static_cast<unsigned char>(a)) ==
                          std::tolower(static_cast<unsigned char>(b));
               });
    };
    for (const auto& [code, label] : kNamed)
        if (same(label))
            return code;
    if (same("Esc"))
        return Escape;
    // Printable keys: GLFW's codes for them are their upper-case ASCII characters.
    if (name.size() == 1 && name[0] > ' ' && name[0] < 127)
        return std::toupper(static_cast<unsigned char>(name[0]));
    return -1;
}

} // namespace keys

void Params::key(int key, std::string help, std::function<void()> action, bool repeats) {
    if (keys::reserved(key))
        throw std::logic_error("Params::key: '" + keys::label(key) +
                               "' is one of the framework's window keys (R, H, Esc, F1, F12)");
    keys_.push_back({key, keys::label(key), std::move(help), std::move(action), repeats});
}

void Params::ignored_when(std::string_view name, std::function<std::string()> why) {
    for (Param& p : params_)
        if (p.name == name) {
            p.ignored = std::move(why);
            return;
        }
    throw std::logic_error("ignored_when: no parameter " + std::string(name));
}

std::vector<std::string> Params::ignored_sets(const std::vector<std::string>& assignments) const {
    std::vector<std::string> warnings;
    for (const std::string& assignment : assignments)
        if (const Param* p = find(assignment.substr(0, assignment.find('=')))) {
            if (const std::string why = ignored(*p); !why.empty())
                warnings.push_back("--set " + assignment + " is ignored: " + why);
        }
    return warnings;
}

const Param* Params::find(std::string_view name) const {
    for (const Param& p : params_)
        if (p.name == name)
            return &p;
    return nullptr;
}

void Params::option(std::string flag, std::string metavar, std::string& value, std::string help) {
    options_.push_back({std::move(flag), std::move(metavar), std::move(help), &value});
}

const SampleOption* Params::find_option(const std::string& flag) const {
    for (const SampleOption& o : options_)
        if (o.flag == flag)
            return &o;
    return nullptr;
}

namespace {

constexpr size_t kHelpWidth = 98; // the width the framework's own --help text is wrapped to

// `text` from column `indent` (the cursor is there already), wrapped at word breaks to
// kHelpWidth, each further line indented as far.
void wrapped(std::ostringstream& s, const std::string& text, size_t indent) {
    std::istringstream words(text);
    size_t column = indent;
    bool first = true;
    for (std::string word; words >> word; first = false) {
        if (!first && column + 1 + word.size() > kHelpWidth) {
            s << '\n' << std::string(indent, ' ');
            column = indent;
        } else if (!first) {
            s << ' ';
            ++column;
        }
        s << word;
        column += word.size();
    }
    s << '\n';
}

// One entry of --help's two columns, as the framework's own options are laid out: the help at
// column 22, or on the next line when the label reaches it.
void help_row(std::ostringstream& s, const std::string& label, const std::string& help) {
    constexpr size_t kColumn = 22;
    const std::string row = "  " + label;
    s << row
      << (row.size() >= kColumn ? "\n" + std::string(kColumn, ' ')
                                : std::string(kColumn - row.size(), ' '));
    wrapped(s, help, kColumn);
}

} // namespace

std::string Params::describe_options() const {
    if (options_.empty())
        return "";
    std::ostringstream s;
    s << "Options of this sample:\n";
    for (const SampleOption& o : options_)
        help_row(s, o.flag + " " + o.metavar, o.help);
    return s.str() + "\n";
}

std::string Params::describe_keys() const {
    std::ostringstream s;
    for (const KeyBinding& k : keys_)
        help_row(s, k.label, k.help);
    return s.str();
}

std::string Params::describe() const {
    if (params_.empty())
        return "";
    std::ostringstream s;
    s << "Parameters (--set name=value; a switch takes on|off, true|false or 1|0):\n";
    for (const Param& p : params_) {
        std::string kind;
        switch (p.kind) {
        case Param::Kind::Float:
        case Param::Kind::Int:
            kind = range_text(p);
            break;
        case Param::Kind::Bool:
            kind = "on|off";
            break;
        case Param::Kind::Vec3:
            kind = "x,y,z in " + range_text(p);
            break;
        case Param::Kind::Color:
            kind = "r,g,b in 0..1";
            break;
        }
        s << "  " << p.name << "  (" << kind << ", default " << p.default_text << ")\n      ";
        wrapped(s, p.help, 6);
    }
    return s.str();
}

} // namespace lit
