#version 460

// docs:begin flat-in
// `flat`: every fragment gets the provoking (first) vertex's value, unblended.
layout(location = 0) flat in vec3 v_color;
// docs:end flat-in
layout(location = 0) out vec4 out_color;

void main() {
    out_color = vec4(v_color, 1.0);
}
