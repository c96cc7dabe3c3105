// The surface a fragment shows, from what the vertex stage interpolated: its normal (renormalised,
// or a normal map's (USE_NORMAL_MAP), flipped on a two-sided back face) and its albedo (the map, the vertex colour). Shared by the
// forward pass, which lights it at once, and screen space's geometry pass, which stores it.
#include "albedo.glsl"

in vec3 v_position;
#ifdef USE_UV
in vec2 v_uv;
#endif
#ifdef USE_UV2
in vec2 v_uv2;  // the second set some of a file's maps read (lib/material_maps.glsl)
#define V_UV2 v_uv2
#else
#define V_UV2 v_uv
#endif
#ifdef USE_VERTEX_COLOR
in vec3 v_vertex_color;
#endif
#ifdef PRECISION_FACE
flat in vec3 v_normal;
#else
in vec3 v_normal;
#endif

#ifdef USE_NORMAL_MAP
in vec3 v_object_normal;
in vec4 v_tangent;
uniform sampler2D u_normal_map;
uniform float u_normal_scale;
#ifndef SPACE_OBJECT
uniform mat3 u_normal_to_space;
#endif

// glTF 3.9.3: the map's texel, 2 RGB - 1 with x and y times the scale, is the normal in the frame
// (tangent, bitangent, normal) of the surface, the bitangent w cross(normal, tangent) (3.7.2.1).
// The frame is the object's: the mapped normal is moved to the lighting space as any normal is, by
// the inverse transpose, so a non-uniform scale or a mirror bends it as it bends the surface. The
// interpolated tangent is made perpendicular to the renormalised normal (Gram-Schmidt); its w is
// +-1 at every corner of a triangle (vertices split where it changes), its sign taken all the same.
vec3 mapped_normal() {
    vec3 n = safe_normalize(v_object_normal);
    vec3 t = safe_normalize(v_tangent.xyz - n * dot(n, v_tangent.xyz));
    vec3 b = (v_tangent.w < 0.0 ? -1.0 : 1.0) * cross(n, t);
#ifdef USE_NORMAL_MAP_MIRROR
    vec3 texel = TEXEL_MIRRORED(u_normal_map, v_uv, USE_NORMAL_MAP_MIRROR).rgb;
#else
    vec3 texel = texture(u_normal_map, v_uv).rgb;
#endif
    vec3 m = (texel * 2.0 - 1.0) * vec3(u_normal_scale, u_normal_scale, 1.0);
    vec3 o = m.x * t + m.y * b + m.z * n;
#ifdef SPACE_OBJECT
    return safe_normalize(o);
#else
    return safe_normalize(u_normal_to_space * o);
#endif
}
#endif

vec3 fragment_normal() {
#ifdef USE_NORMAL_MAP
    vec3 N = mapped_normal();
#elif defined(SKIP_RENORMALIZE)
    vec3 N = v_normal;  // debug: shows what interpolation does to the normal's length
#else
    vec3 N = safe_normalize(v_normal);  // interpolation shortens the normal: renormalise
#endif
#ifdef USE_TWO_SIDED
    if (!gl_FrontFacing) N = -N;
#endif
    return N;
}

vec3 fragment_albedo() {
#ifdef USE_ALBEDO_MAP
    vec3 albedo = surface_albedo(v_uv);
#else
    vec3 albedo = u_albedo;
#endif
#ifdef USE_VERTEX_COLOR
    albedo = with_vertex_color(albedo, v_vertex_color);
#endif
    return albedo;
}
