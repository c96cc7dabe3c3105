// Canny hysteresis, one step: a weak pixel next to a strong one (8-connected) becomes strong.
// Run until nothing changes (post.py counts the changes with an occlusion query).
#include "image.glsl"

uniform sampler2D u_state;
layout(location = 0) out vec4 f_out;

void main() {
    ivec2 p = pixel();
    vec4 s = at(u_state, p);
    if (s.r == 0.5) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (at(u_state, p + ivec2(dx, dy)).r == 1.0) s.r = 1.0;
    }
    f_out = s;
}
