// Canny: Sobel gradient of the blurred image, non-maximum suppression along the gradient
// direction, then the double threshold. Out: (1 strong, 0.5 weak, 0 none; magnitude; 0; 0).
// The magnitudes either side are interpolated between the axis neighbour and the diagonal one
// by the gradient's slope (as scikit-image's bilinear suppression): quantising the direction to
// 45-degree sectors instead compares a line near a sector's border with the wrong neighbours,
// and breaks it where lines meet. Ties keep the pixel behind the gradient, so a step exactly
// between two pixels gives one line, not two.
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
    vec2 g = vec2(gx.r, gy.r);
    float m = length(g);
    vec2 a = abs(g);
    ivec2 diagonal = ivec2(sign(g));
    bool steep = a.y > a.x;
    ivec2 axis = steep ? ivec2(0, diagonal.y) : ivec2(diagonal.x, 0);
    float w = steep ? a.x / a.y : (a.x > 0.0 ? a.y / a.x : 0.0);
    float ahead = mix(magnitude(p + axis), magnitude(p + diagonal), w);
    float behind = mix(magnitude(p - axis), magnitude(p - diagonal), w);
    bool peak = m > ahead && m >= behind;
    float state = !peak || m < u_low ? 0.0 : (m >= u_high ? 1.0 : 0.5);
    f_out = vec4(state, m, 0.0, 0.0);
}
