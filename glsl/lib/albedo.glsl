// The surface colour: material.color, times the albedo map where the object has one (USE_ALBEDO_MAP),
// times the mesh's vertex colour where it has them (USE_VERTEX_COLOR).
// The map is an sRGB texture, so what texture() returns is already linear; vertex colours arrive
// linear (lighthouse/scene/mesh_files.py decodes the formats that store them as sRGB).

// Outside the map's branch: the assembler includes a file once, where it first stands.
#include "wrap.glsl"
#ifdef USE_ALBEDO_MAP
uniform sampler2D u_albedo_map;

// The map's texel at uv (its alpha too: lib/alpha_mask.glsl); ALBEDO_TEXEL_LOD0 the vertex
// stage's, which has no derivatives to pick a mip level with: the full-resolution level.
#ifdef USE_ALBEDO_MAP_MIRROR
#define ALBEDO_TEXEL(uv) TEXEL_MIRRORED(u_albedo_map, uv, USE_ALBEDO_MAP_MIRROR)
#define ALBEDO_TEXEL_LOD0(uv) textureLod(u_albedo_map, mirror_uv(uv, USE_ALBEDO_MAP_MIRROR), 0.0)
#else
#define ALBEDO_TEXEL(uv) texture(u_albedo_map, uv)
#define ALBEDO_TEXEL_LOD0(uv) textureLod(u_albedo_map, uv, 0.0)
#endif

vec3 surface_albedo(vec2 uv) {
    return u_albedo * ALBEDO_TEXEL(uv).rgb;
}

vec3 surface_albedo_lod0(vec2 uv) {
    return u_albedo * ALBEDO_TEXEL_LOD0(uv).rgb;
}
#endif

#ifdef USE_VERTEX_COLOR
vec3 with_vertex_color(vec3 albedo, vec3 vertex_color) {
    return albedo * vertex_color;
}
#endif
