// Light parameters, in lighting space, read from one RGBA32F texture (u_lights) with texelFetch, so
// the count is bounded by the texture's size, not by the default uniform block (1815 point lights
// overflowed it on llvmpipe). Each light type is a block of <M>_TEXELS fields starting at texel
// <M>_BASE, each field a run of one texel per light (field f of light i at <M>_BASE + f * count + i),
// the types' blocks in the order of their table (lighthouse/scene/lights/); texel k sits at
// (k % LIGHT_TEXTURE_WIDTH, k / WIDTH). Field 0 (position and 1/range) of every light lies together,
// read by the range test that skips most lights (measured on llvmpipe as fast as one record a light:
// 4.0 s against 3.9 s for 4096 lights). The counts, sizes and bases are generated from the table
// (lighthouse/shaders/light_defines.py); each type's record and its reading are its chunk's
// (glsl/lights/), included below for the types the scene has.
// radiance = colour * intensity; attenuation = (constant, linear, quadratic) over world distances;
// 1/range is 0 for an unbounded light.

uniform float u_length_to_world;  // lighting-space length to world length (object space: the scale)

struct Incident {
    vec3 direction;  // unit, from the surface toward the light; zero when undefined
    vec3 radiance;   // already attenuated, windowed by the range and cone-limited
};

#if NUM_LIGHTS > 0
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

// A ranged light's first test, on its field 0 (position, 1/range): the vector to it from
// ``position`` and its world distance; false beyond its range (the other fetches are then skipped).
bool within_range(vec4 p, vec3 position, out vec3 to_light, out float d) {
    to_light = p.xyz - position;
    d = length(to_light) * u_length_to_world;
    return d * p.w < 1.0;
}

#if NUM_AREA_LIGHTS > 0
// An emitter with an area is not a direction and a radiance: the loop hands it whole to the model's
// RE_Direct_Area (lib/light_loop.glsl), which integrates over it (lib/area_lights.glsl). Its
// record: (centre, edges), (radiance, 0), (normal of the emitting side, 0), (width half-axis, 0),
// (height half-axis, 0), edges the polygon it is integrated as (4: a rectangle).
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

// Each light type the scene has: its chunk (glsl/lights/<type>.glsl), defining <type>_light.
#include "<lights>"
