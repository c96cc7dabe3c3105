// The final image as the 8-bit PNG holds it, encoded on the GPU (lighthouse/frame/encode.py):
// linear values clamped to [0, 1], sRGB-encoded (ENCODE_SRGB) or not, alpha never encoded. The
// unorm conversion of the target rounds: writing (k + 0.25) / 255 for code k gives k whether a
// driver rounds to nearest or truncates, so the bytes are the CPU's (lighthouse/output/encode.py,
// np.rint) wherever both compute the same k. A pixel holding NaN or Inf is discarded: the
// occlusion query counting the samples written tells the frame the image is not finite (nothing
// is written then, as on the CPU path).
#include "image.glsl"

uniform sampler2D u_color;
layout(location = 0) out vec4 f_out;

vec3 srgb(vec3 x) {
    return mix(1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055, 12.92 * x, lessThanEqual(x, vec3(0.0031308)));
}

void main() {
    ivec2 p = pixel();
    vec4 c = at(u_color, ivec2(p.x, textureSize(u_color, 0).y - 1 - p.y));  // rows top-down, as PNG
    if (any(isnan(c)) || any(isinf(c))) discard;
    vec4 v = clamp(c, 0.0, 1.0);
#ifdef ENCODE_SRGB
    v.rgb = srgb(v.rgb);
#endif
    f_out = (floor(v * 255.0 + 0.5) + 0.25) / 255.0;
}
