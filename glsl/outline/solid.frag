// Outline colour: one solid colour, alpha 1.
uniform vec3 u_color;
layout(location = 0) out vec4 f_color;

void main() {
    f_color = vec4(u_color, 1.0);
}
