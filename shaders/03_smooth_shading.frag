#version 460

// docs:begin smooth-in
// No qualifier means `smooth`: each fragment gets the perspective-correct blend of the
// triangle's three vertex colours.
layout(location = 0) in vec3 v_color;
// docs:end smooth-in
layout(location = 0) out vec4 out_color;

void main() {
    out_color = vec4(v_color, 1.0);
}
