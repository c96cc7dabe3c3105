// Edges over the shaded image: the outline colour where the mask is set.
#include "image.glsl"

uniform sampler2D u_color;
uniform sampler2D u_mask;
uniform vec3 u_outline_color;
layout(location = 0) out vec4 f_out;

void main() {
    ivec2 p = pixel();
    vec4 c = at(u_color, p);
    float m = at(u_mask, p).r;
    f_out = vec4(mix(c.rgb, u_outline_color, m), max(c.a, m));
}
