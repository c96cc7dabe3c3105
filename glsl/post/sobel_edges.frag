// Sobel edges in the geometry buffer: depth and normals.
// Out: (depth gradient magnitude, normal gradient magnitude, edge 0/1, 0).
// A depth edge is a step large relative to the depth itself, weighed by how squarely the surface
// faces the eye (|n.z|): a plane seen at a grazing angle has a steep but smooth depth ramp, and is
// not an edge; a silhouette shows in the normals (the background has none).
#define GBUFFER_READ
#include "image.glsl"
#include "lib/common.glsl"
// (eye normal, eye depth) in any layout:
#include "lib/gbuffer_codec.glsl"
#define SOBEL_AT(image, q) gbuffer_normal_depth(q)
#include "sobel.glsl"

uniform float u_depth_threshold;
uniform float u_normal_threshold;
layout(location = 0) out vec4 f_out;

void main() {
    ivec2 p = pixel();
    vec4 gx, gy;
    sobel(u_gbuffer, p, gx, gy);
    vec4 here = gbuffer_normal_depth(p);
    float depth_mag = length(vec2(gx.w, gy.w));
    float normal_mag = sqrt(dot(gx.xyz, gx.xyz) + dot(gy.xyz, gy.xyz));
    float relative = depth_mag / max(here.w, 1e-6) * abs(here.z);
    float edge = (relative > u_depth_threshold || normal_mag > u_normal_threshold) ? 1.0 : 0.0;
    f_out = vec4(depth_mag, normal_mag, edge, 0.0);
}
