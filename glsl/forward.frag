// Forward pass, fragment stage: per-fragment lighting from the interpolated, renormalised normal,
// or (PRECISION_VERTEX) the interpolated shading value as it arrives.
#include "lib/common.glsl"
// Outside the precision's branches: the assembler includes each file once, wherever it stands.
#include "lib/surface.glsl"
#include "lib/alpha_mask.glsl"

#ifdef PRECISION_VERTEX
in vec3 v_color;
#ifdef USE_TWO_SIDED
in vec3 v_color_back;
#endif
#if (defined(USE_ALPHA_MASK) || defined(USE_ALPHA_BLEND)) && defined(USE_ALBEDO_MAP)
in vec2 v_uv;  // the alpha reads the map per fragment, as every precision does
#endif
#else
#include "lib/fragment_surface.glsl"
#include "lib/lights_pars.glsl"
#include "lib/models.glsl"
#include "lib/light_loop.glsl"
#endif

layout(location = 0) out vec4 f_color;
#ifdef USE_GBUFFER
#include "lib/gbuffer_codec.glsl"
in vec4 v_gbuffer;
layout(location = 1) out vec4 f_gbuffer;
#endif

void main() {
#ifdef USE_ALPHA_MASK
#ifdef USE_ALBEDO_MAP
    alpha_test(v_uv);
#else
    alpha_test(vec2(0.0));
#endif
#endif
#ifdef PRECISION_VERTEX
#ifdef USE_TWO_SIDED
    vec3 color = gl_FrontFacing ? v_color : v_color_back;
#else
    vec3 color = v_color;
#endif
#else
#ifdef USE_MATERIAL_MAPS
    read_material_maps(v_uv, V_UV2, false);
#endif
    vec3 color = shade(make_surface(v_position, fragment_normal(), fragment_albedo()));
#endif
#ifdef USE_ALPHA_BLEND
#ifdef USE_ALBEDO_MAP
    f_color = vec4(color, surface_alpha(v_uv));
#else
    f_color = vec4(color, surface_alpha(vec2(0.0)));
#endif
#else
    f_color = vec4(color, 1.0);
#endif
#ifdef USE_GBUFFER
    vec3 eye_normal = safe_normalize(v_gbuffer.xyz);
    f_gbuffer = gbuffer_encode(gl_FrontFacing ? eye_normal : -eye_normal, v_gbuffer.w);
#endif
}
