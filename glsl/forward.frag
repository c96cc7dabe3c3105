// Forward pass, fragment stage: per-fragment lighting from the interpolated, renormalised normal,
// or (PRECISION_VERTEX) the interpolated shading value as it arrives.
#include "lib/common.glsl"

#ifdef PRECISION_VERTEX
in vec3 v_color;
#ifdef USE_TWO_SIDED
in vec3 v_color_back;
#endif
#else
#include "lib/surface.glsl"
#include "lib/albedo.glsl"
#include "lib/lights_pars.glsl"
#include "lib/models.glsl"
#include "lib/light_loop.glsl"
in vec3 v_position;
#ifdef USE_ALBEDO_MAP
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
#endif

layout(location = 0) out vec4 f_color;
#ifdef USE_GBUFFER
in vec4 v_gbuffer;
layout(location = 1) out vec4 f_gbuffer;
#endif

void main() {
#ifdef PRECISION_VERTEX
#ifdef USE_TWO_SIDED
    vec3 color = gl_FrontFacing ? v_color : v_color_back;
#else
    vec3 color = v_color;
#endif
#else
#ifdef SKIP_RENORMALIZE
    vec3 N = v_normal;  // debug: shows what interpolation does to the normal's length
#else
    vec3 N = safe_normalize(v_normal);  // interpolation shortens the normal: renormalise
#endif
#ifdef USE_TWO_SIDED
    if (!gl_FrontFacing) N = -N;
#endif
#ifdef USE_ALBEDO_MAP
    vec3 albedo = surface_albedo(v_uv);
#else
    vec3 albedo = u_albedo;
#endif
#ifdef USE_VERTEX_COLOR
    albedo = with_vertex_color(albedo, v_vertex_color);
#endif
    vec3 color = shade(make_surface(v_position, N, albedo));
#endif
    f_color = vec4(color, 1.0);
#ifdef USE_GBUFFER
    vec3 eye_normal = safe_normalize(v_gbuffer.xyz);
    f_gbuffer = vec4(gl_FrontFacing ? eye_normal : -eye_normal, v_gbuffer.w);
#endif
}
