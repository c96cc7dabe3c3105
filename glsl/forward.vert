// Forward pass, vertex stage: places the vertex, and either lights it here (PRECISION_VERTEX,
// Gouraud: the shading value is interpolated) or passes position and normal on to be interpolated.
// The stage, for what reads a map differently here (lib/wrap.glsl: no derivatives).
#define STAGE_VERTEX
#include "lib/common.glsl"
#include "lib/transform_pars.glsl"

layout(location = POSITION_LOC) in vec3 a_position;
layout(location = NORMAL_LOC) in vec3 a_normal;
#ifdef USE_UV
layout(location = UV_LOC) in vec2 a_uv;  // an albedo map's or the file's other maps'
#endif
#ifdef USE_UV2
layout(location = UV2_LOC) in vec2 a_uv2;  // the second set some of a file's maps read
#define A_UV2 a_uv2
#else
#define A_UV2 a_uv
#endif
#ifdef USE_VERTEX_COLOR
layout(location = COLOR_LOC) in vec3 a_color;
#endif
#ifdef USE_GBUFFER
#include "lib/gbuffer_pars.glsl"
out vec4 v_gbuffer;  // eye normal (renormalised per fragment), eye depth
#endif

#ifdef PRECISION_VERTEX
#include "lib/surface.glsl"
#include "lib/albedo.glsl"
#include "lib/lights_pars.glsl"
#include "lib/models.glsl"
#include "lib/light_loop.glsl"
out vec3 v_color;
#ifdef USE_TWO_SIDED
out vec3 v_color_back;
#endif
#if (defined(USE_ALPHA_MASK) || defined(USE_ALPHA_BLEND)) && defined(USE_ALBEDO_MAP)
out vec2 v_uv;
#endif
#else
out vec3 v_position;
#ifdef USE_UV
out vec2 v_uv;
#endif
#ifdef USE_UV2
out vec2 v_uv2;
#endif
#ifdef USE_VERTEX_COLOR
out vec3 v_vertex_color;
#endif
#ifdef PRECISION_FACE
flat out vec3 v_normal;  // one normal per face: the mesh was unwelded with face normals
#else
out vec3 v_normal;
#endif
#ifdef USE_NORMAL_MAP
layout(location = TANGENT_LOC) in vec4 a_tangent;
out vec3 v_object_normal;  // the map's frame, in object space (lib/fragment_surface.glsl)
out vec4 v_tangent;
#endif
#endif

void main() {
    gl_Position = u_mvp * vec4(a_position, 1.0);
#ifdef USE_GBUFFER
    v_gbuffer = vec4(u_normal_to_eye * a_normal, -(u_model_view * vec4(a_position, 1.0)).z);
#endif
    vec3 P, N;
    to_lighting_space(a_position, a_normal, P, N);
#ifdef PRECISION_VERTEX
#ifdef USE_ALBEDO_MAP
    vec3 albedo = surface_albedo_lod0(a_uv);
#else
    vec3 albedo = u_albedo;
#endif
#ifdef USE_VERTEX_COLOR
    albedo = with_vertex_color(albedo, a_color);
#endif
    Surface s = make_surface(P, safe_normalize(N), albedo);
#ifdef USE_MATERIAL_MAPS
    read_material_maps(a_uv, A_UV2, true);
#endif
#if (defined(USE_ALPHA_MASK) || defined(USE_ALPHA_BLEND)) && defined(USE_ALBEDO_MAP)
    v_uv = a_uv;
#endif
    v_color = shade(s);
#ifdef USE_TWO_SIDED
    s.normal = -s.normal;
    v_color_back = shade(s);
#endif
#else
    v_position = P;
#ifdef SKIP_RENORMALIZE
    // Unit length here, so that what the debug switch shows is interpolation's shortening alone.
    v_normal = safe_normalize(N);
#else
    // Not normalised: interpolating M^-T n as it is keeps the exact direction under non-uniform
    // scale (normalising first doubles the error there; tests/stability/test_object_space_scale.py).
    v_normal = N;
#endif
#ifdef USE_UV
    v_uv = a_uv;
#endif
#ifdef USE_UV2
    v_uv2 = a_uv2;
#endif
#ifdef USE_VERTEX_COLOR
    v_vertex_color = a_color;
#endif
#ifdef USE_NORMAL_MAP
    v_object_normal = a_normal;
    v_tangent = a_tangent;
#endif
#endif
}
