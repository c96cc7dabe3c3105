// The surface a fragment shows, from what the vertex stage interpolated: its normal (renormalised,
// flipped on a two-sided back face) and its albedo (the map, the vertex colour). Shared by the
// forward pass, which lights it at once, and screen space's geometry pass, which stores it.
#include "albedo.glsl"

in vec3 v_position;
#ifdef USE_UV
in vec2 v_uv;
#endif
#ifdef USE_VERTEX_COLOR
in vec3 v_vertex_color;
#endif
#ifdef PRECISION_FACE
flat in vec3 v_normal;
#else
in vec3 v_normal;
#endif

vec3 fragment_normal() {
#ifdef SKIP_RENORMALIZE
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
