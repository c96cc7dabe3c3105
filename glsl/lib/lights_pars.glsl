// Light parameters, in lighting space, read from one RGBA32F texture (u_lights) with texelFetch, so
// the count is bounded by the texture's size, not by the default uniform block (1815 point lights
// overflowed it on llvmpipe). Each light type is a block of *_TEXELS fields, each field a run of one
// texel per light (field f of light i at base + f * count + i): the point lights first, then the
// directional, then the spot lights; texel k sits at (k % LIGHT_TEXTURE_WIDTH, k / WIDTH). Field 0
// (position and 1/range) of every light lies together, read by the range test that skips most
// lights (measured on llvmpipe as fast as one record a light: 4.0 s against 3.9 s for 4096 lights).
// The layout is written by lighthouse/gpu/lights.py (pack_lights), each type's texels by its class in
// lighthouse/scene/world_lights.py, which mirror these constants.
//   point:       (position, 1/range), (radiance, 0), (attenuation, 0)
//   directional: (direction the light travels, 0), (radiance, 0)
//   spot:        (position, 1/range), (radiance, cos inner), (attenuation, cos outer), (axis, 0)
//   rect, disk:  (centre, edges), (radiance, 0), (normal of the emitting side, 0),
//                (width half-axis, 0), (height half-axis, 0); a disk's half-axes are its radius
//                along the two axes, edges the polygon it is integrated as (lib/area_lights.glsl)
// radiance = colour * intensity; attenuation = (constant, linear, quadratic) over world distances;
// 1/range is 0 for an unbounded light.

uniform float u_length_to_world;  // lighting-space length to world length (object space: the scale)

struct Incident {
    vec3 direction;  // unit, from the surface toward the light; zero when undefined
    vec3 radiance;   // already attenuated, windowed by the range and cone-limited
};

const int POINT_TEXELS = 3;
const int DIR_TEXELS = 2;
const int SPOT_TEXELS = 4;
const int DIR_BASE = NUM_POINT_LIGHTS * POINT_TEXELS;
const int SPOT_BASE = DIR_BASE + NUM_DIR_LIGHTS * DIR_TEXELS;
const int RECT_TEXELS = 5;
const int DISK_TEXELS = 5;  // the rect's fields: area_light reads both
const int RECT_BASE = SPOT_BASE + NUM_SPOT_LIGHTS * SPOT_TEXELS;
const int DISK_BASE = RECT_BASE + NUM_RECT_LIGHTS * RECT_TEXELS;

#if NUM_POINT_LIGHTS + NUM_DIR_LIGHTS + NUM_SPOT_LIGHTS + NUM_RECT_LIGHTS + NUM_DISK_LIGHTS > 0
uniform sampler2D u_lights;

vec4 light_texel(int k) {
    return texelFetch(u_lights, ivec2(k % LIGHT_TEXTURE_WIDTH, k / LIGHT_TEXTURE_WIDTH), 0);
}
#endif

// 1 / (c + l d + q d^2), times the range window clamp(1 - (d/range)^4, 0, 1)^2 (docs/conventions.md).
float attenuate(vec3 att, float d_world, float inv_range) {
    float x = d_world * inv_range;
    float x2 = x * x;
    float w = clamp(1.0 - x2 * x2, 0.0, 1.0);
    return w * w / max(att.x + att.y * d_world + att.z * d_world * d_world, 1e-6);
}

const Incident NO_LIGHT = Incident(vec3(0.0), vec3(0.0));

#if NUM_POINT_LIGHTS > 0
Incident point_light(int i, vec3 position) {
    const int n = NUM_POINT_LIGHTS;
    vec4 p = light_texel(i);
    vec3 to_light = p.xyz - position;
    float d = length(to_light) * u_length_to_world;
    if (d * p.w >= 1.0) return NO_LIGHT;  // beyond its range: skip the other fetches
    vec3 radiance = light_texel(n + i).rgb;
    return Incident(safe_normalize(to_light), radiance * attenuate(light_texel(2 * n + i).xyz, d, p.w));
}
#endif

#if NUM_DIR_LIGHTS > 0
Incident directional_light(int i) {
    int k = DIR_BASE + i;
    return Incident(-light_texel(k).xyz, light_texel(k + NUM_DIR_LIGHTS).rgb);
}
#endif

#if NUM_SPOT_LIGHTS > 0
// An area light: only the surface inside the cone is lit, smoothly from the inner to the outer angle.
Incident spot_light(int i, vec3 position) {
    const int n = NUM_SPOT_LIGHTS;
    int k = SPOT_BASE + i;
    vec4 p = light_texel(k);
    vec3 to_light = p.xyz - position;
    float d = length(to_light) * u_length_to_world;
    if (d * p.w >= 1.0) return NO_LIGHT;
    vec4 radiance_inner = light_texel(k + n);
    vec4 att_outer = light_texel(k + 2 * n);
    vec3 L = safe_normalize(to_light);
    float cone = safe_smoothstep(att_outer.w, radiance_inner.w, dot(-L, light_texel(k + 3 * n).xyz));
    return Incident(L, radiance_inner.rgb * cone * attenuate(att_outer.xyz, d, p.w));
}
#endif

#if NUM_RECT_LIGHTS + NUM_DISK_LIGHTS > 0
// An emitter with an area is not a direction and a radiance: the loop hands it whole to the model's
// RE_Direct_Area (lib/light_loop.glsl), which integrates over it (lib/area_lights.glsl).
struct AreaLight {
    vec3 center;
    vec3 normal;    // unit: the side that emits (the other emits nothing)
    vec3 axis_x;    // width half-axis (disk: radius along x)
    vec3 axis_y;    // height half-axis (disk: radius along up)
    vec3 radiance;  // colour * intensity, uniform over the area
    int edges;      // 4: a rectangle; more: the disk's polygon
};

AreaLight area_light(int k, int n) {
    vec4 c = light_texel(k);
    return AreaLight(c.xyz, light_texel(k + 2 * n).xyz, light_texel(k + 3 * n).xyz,
                     light_texel(k + 4 * n).xyz, light_texel(k + n).rgb, int(c.w + 0.5));
}
#endif

#if NUM_RECT_LIGHTS > 0
AreaLight rect_light(int i) { return area_light(RECT_BASE + i, NUM_RECT_LIGHTS); }
#endif

#if NUM_DISK_LIGHTS > 0
AreaLight disk_light(int i) { return area_light(DISK_BASE + i, NUM_DISK_LIGHTS); }
#endif
