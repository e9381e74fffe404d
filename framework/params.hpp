// A sample's named parameters: the lecture's quantities (light, material, kc/kl/kq, shininess).
//
// One registry serves `--set name=value`, `--help` and the window's controls, so each parameter
// is declared once, next to the variable it drives.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <variant>
#include <vector>

namespace lit {

struct Param {
    enum class Kind { Float, Int, Bool, Vec3, Color };
    std::string name;
    std::string help;
    Kind kind;
    std::variant<float*, int*, bool*, glm::vec3*> value;
    float min = 0, max = 0; // per component for Vec3 and Color
    std::string default_text;
};

class Params {
public:
    void add(std::string name, float& value, float min, float max, std::string help);
    void add(std::string name, int& value, int min, int max, std::string help);
    void add(std::string name, bool& value, std::string help);
    void add(std::string name, glm::vec3& value, float min, float max, std::string help);
    void add_color(std::string name, glm::vec3& value, std::string help);

    // Applies "name=value"; throws UsageError naming the parameter or the value.
    void set(const std::string& assignment);

    const std::vector<Param>& all() const { return params_; }
    std::string describe() const; // the --help section
    static std::string format(const Param& p);

private:
    Param& push(Param p);
    std::vector<Param> params_;
};

} // namespace lit
