// Passes (is counted by an occlusion query) only where two images differ in the red channel.
#include "image.glsl"

uniform sampler2D u_a;
uniform sampler2D u_b;
layout(location = 0) out vec4 f_out;

void main() {
    ivec2 p = pixel();
    if (at(u_a, p).r == at(u_b, p).r) discard;
    f_out = vec4(1.0);
}
