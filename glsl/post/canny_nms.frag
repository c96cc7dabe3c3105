// Canny: Sobel gradient of the blurred image, non-maximum suppression along the gradient
// direction (quantised to 0, 45, 90, 135 degrees), then the double threshold.
// Out: (1 strong, 0.5 weak, 0 none; magnitude; 0; 0).
#include "image.glsl"
#include "sobel.glsl"

uniform sampler2D u_image;
uniform float u_low;
uniform float u_high;
layout(location = 0) out vec4 f_out;

float magnitude(ivec2 p) {
    vec4 gx, gy;
    sobel(u_image, p, gx, gy);
    return length(vec2(gx.r, gy.r));
}

void main() {
    ivec2 p = pixel();
    vec4 gx, gy;
    sobel(u_image, p, gx, gy);
    float m = length(vec2(gx.r, gy.r));
    // The neighbour pair across the edge: along the gradient, in 45-degree sectors.
    float angle = degrees(atan(gy.r, gx.r));
    angle = angle < 0.0 ? angle + 180.0 : angle;
    ivec2 d = angle < 22.5 || angle >= 157.5 ? ivec2(1, 0)
            : angle < 67.5 ? ivec2(1, 1)
            : angle < 112.5 ? ivec2(0, 1)
            : ivec2(-1, 1);
    bool peak = m > magnitude(p + d) && m >= magnitude(p - d);
    float state = !peak || m < u_low ? 0.0 : (m >= u_high ? 1.0 : 0.5);
    f_out = vec4(state, m, 0.0, 0.0);
}
