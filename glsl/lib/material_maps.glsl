// A mesh file's occlusion, emissive and metallic-roughness maps (lighthouse/scene/material_maps.py,
// the one table), each compiled only where a part has one (USE_OCCLUSION_MAP, USE_EMISSIVE_MAP,
// USE_METAL_ROUGH_MAP). They are read into values at the surface before the light loop, which
// (and the physical model) apply them:
//   map_occlusion  the ambient term's factor: 1 + strength (R - 1), R the map's red (linear data)
//   map_emission   the emissive factor's: the map's RGB (an sRGB texture: linear when sampled)
//   map_metallic, map_roughness  the physical model's factors': the map's B and G (linear data)
// Globals, not Surface fields: a custom model's contract (lib/custom.glsl) is unchanged.

float map_occlusion = 1.0;
vec3 map_emission = vec3(1.0);
float map_metallic = 1.0;
float map_roughness = 1.0;

#ifdef USE_OCCLUSION_MAP
uniform sampler2D u_occlusion_map;
uniform float u_occlusion_strength;
#endif
#ifdef USE_EMISSIVE_MAP
uniform sampler2D u_emissive_map;
#endif
#ifdef USE_METAL_ROUGH_MAP
uniform sampler2D u_metal_rough_map;
#endif

// Each map reads at uv, the part's first set of texture coordinates, or (<ITS MACRO>_UV2) at uv2,
// the second set a file's maps name (a baked occlusion map's TEXCOORD_1).
#ifdef USE_OCCLUSION_MAP_UV2
#define OCCLUSION_UV uv2
#else
#define OCCLUSION_UV uv
#endif
#ifdef USE_EMISSIVE_MAP_UV2
#define EMISSIVE_UV uv2
#else
#define EMISSIVE_UV uv
#endif
#ifdef USE_METAL_ROUGH_MAP_UV2
#define METAL_ROUGH_UV uv2
#else
#define METAL_ROUGH_UV uv
#endif

// lod0: the vertex stage has no derivatives to pick a mip level with (as surface_albedo_lod0).
void read_material_maps(vec2 uv, vec2 uv2, bool lod0) {
#ifdef USE_OCCLUSION_MAP
    vec2 at = OCCLUSION_UV;
#ifdef USE_OCCLUSION_MAP_MIRROR
    float r = TEXEL_MIRRORED(u_occlusion_map, at, USE_OCCLUSION_MAP_MIRROR).r;
#else
    float r = lod0 ? textureLod(u_occlusion_map, at, 0.0).r : texture(u_occlusion_map, at).r;
#endif
    map_occlusion = 1.0 + u_occlusion_strength * (r - 1.0);
#endif
#ifdef USE_EMISSIVE_MAP
    vec2 ate = EMISSIVE_UV;
#ifdef USE_EMISSIVE_MAP_MIRROR
    map_emission = TEXEL_MIRRORED(u_emissive_map, ate, USE_EMISSIVE_MAP_MIRROR).rgb;
#else
    map_emission = lod0 ? textureLod(u_emissive_map, ate, 0.0).rgb : texture(u_emissive_map, ate).rgb;
#endif
#endif
#ifdef USE_METAL_ROUGH_MAP
    vec2 atm = METAL_ROUGH_UV;
#ifdef USE_METAL_ROUGH_MAP_MIRROR
    vec4 mr = TEXEL_MIRRORED(u_metal_rough_map, atm, USE_METAL_ROUGH_MAP_MIRROR);
#else
    vec4 mr = lod0 ? textureLod(u_metal_rough_map, atm, 0.0) : texture(u_metal_rough_map, atm);
#endif
    map_metallic = mr.b;
    map_roughness = mr.g;
#endif
}
