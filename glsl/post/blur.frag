// One direction of a separable Gaussian blur, KERNEL_RADIUS taps each side, edge clamped.
#include "image.glsl"

uniform sampler2D u_image;
uniform float u_weights[KERNEL_RADIUS + 1];  // w[0] at the centre; normalised
uniform ivec2 u_step;                        // (1, 0) or (0, 1)
layout(location = 0) out vec4 f_out;

void main() {
    ivec2 p = pixel();
    vec4 sum = u_weights[0] * at(u_image, p);
    for (int k = 1; k <= KERNEL_RADIUS; ++k) {
        sum += u_weights[k] * (at(u_image, p + k * u_step) + at(u_image, p - k * u_step));
    }
    f_out = sum;
}
