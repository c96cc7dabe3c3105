// The scalar image Canny works on (CANNY_SOURCE_*): luminance or the mean of the linear colour
// (clamped to [0, 1]), the eye depth, or the normal mapped to [0, 1] and weighed like luminance.
#define GBUFFER_READ
#include "image.glsl"
#include "lib/common.glsl"
// (eye normal, eye depth) in any layout:
#include "lib/gbuffer_codec.glsl"

uniform sampler2D u_color;
layout(location = 0) out vec4 f_out;

const vec3 LUMA = vec3(0.2126, 0.7152, 0.0722);

void main() {
    ivec2 p = pixel();
#if defined(CANNY_SOURCE_LUMINANCE)
    float v = dot(clamp(at(u_color, p).rgb, 0.0, 1.0), LUMA);
#elif defined(CANNY_SOURCE_COLOR)
    float v = dot(clamp(at(u_color, p).rgb, 0.0, 1.0), vec3(1.0 / 3.0));
#elif defined(CANNY_SOURCE_DEPTH)
    float v = gbuffer_normal_depth(p).w;
#else
    float v = dot(0.5 * gbuffer_normal_depth(p).xyz + 0.5, LUMA);
#endif
    f_out = vec4(v);
}
