#version 460

// docs:begin smooth
// Per vertex: the colours lit at the three vertices are blended across the triangle
// (perspective-correct), Gouraud shading.
layout(location = 0) in vec3 v_color;
// docs:end smooth
layout(location = 0) out vec4 out_color;

void main() {
    out_color = vec4(v_color, 1.0);
}
