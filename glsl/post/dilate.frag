// Dilation of an edge mask (channel EDGE_CHANNEL) by a disk of DILATE_RADIUS pixels: line width.
#include "image.glsl"

uniform sampler2D u_edges;
layout(location = 0) out vec4 f_out;

void main() {
    ivec2 p = pixel();
    float m = 0.0;
    for (int dy = -DILATE_RADIUS; dy <= DILATE_RADIUS; ++dy) {
        for (int dx = -DILATE_RADIUS; dx <= DILATE_RADIUS; ++dx) {
            if (dx * dx + dy * dy <= DILATE_RADIUS * DILATE_RADIUS) {
                m = max(m, at(u_edges, p + ivec2(dx, dy))[EDGE_CHANNEL] >= 1.0 ? 1.0 : 0.0);
            }
        }
    }
    f_out = vec4(m);
}
