// The one light loop every model uses.
//
// Contract: a model chunk (models.glsl picks one by MODEL_*) defines
//   void RE_Direct(Incident light, Surface s, inout Reflected r)  -- adds one light's reflection
//   vec3 RE_Ambient(Surface s)                                   -- light not from any light
// and the loop sums RE_Direct over every light of the scene (in screen space, over the lights of
// the ranged types listed for the pixel's tile), then adds RE_Ambient. A light whose
// radiance is zero here (beyond its range, outside its cone) adds nothing and is skipped.
//
// An area light (a type whose table entry says area: NUM_AREA_LIGHTS) is not a direction and a radiance,
// so it has its own hook, as three.js's RE_Direct_RectArea:
//   void RE_Direct_Area(AreaLight light, Surface s, inout Reflected r)  -- adds one area light
// which integrates the light over its area itself. A model may define it (and #define
// RE_Direct_Area to its name); every model that does not gets area_lights.glsl's default: the
// exact clipped irradiance F handed to RE_Direct as one direction F/|F| with radiance L |F|
// (exact for the Lambert diffuse; the other models' meanings are in docs/conventions.md). Area
// lights are unbounded, so screen space's tiles do not list them: every pixel loops over all.
//
// A shadowed light (USE_SHADOWS: lights[].shadow) has its radiance multiplied by its visibility in
// [0, 1] (lib/shadows.glsl) before RE_Direct, so every model, the custom one too, and every
// precision gets it: per fragment, per face, and per vertex (Gouraud: the visibility at the vertex,
// interpolated with the colour).
//
// The statements over the light types are generated from their table (lighthouse/shaders/
// light_defines.py): <M>_LIGHT(i, s) is light i of type M at the surface, shadowed where it casts a
// shadow; ADD_TILED_LIGHTS, ADD_LISTED_LIGHT and ADD_OTHER_LIGHTS loop over them.

#ifdef USE_SHADOWS
#include "shadows.glsl"
#endif

void add_direct(Incident light, Surface s, inout Reflected r) {
    if (light.radiance != vec3(0.0)) RE_Direct(light, s, r);
}

#include "area_lights.glsl"

#if defined(USE_LIGHT_TILES) && NUM_TILED_LIGHTS > 0
#include "light_tiles.glsl"
#define LOOP_TILES
#endif

#ifdef LOOP_TILES
// Light k of the lists: each tiled type's lights numbered in turn, in the table's order.
void add_listed(int k, Surface s, inout Reflected r) { ADD_LISTED_LIGHT(k, s, r) }
#endif

vec3 shade(Surface s) {
    Reflected r = Reflected(vec3(0.0), vec3(0.0));
#ifdef LOOP_TILES
    // Screen space: the lights with no range, then those listed for this pixel's tile.
    int unbounded = tile_texel(0);
    for (int j = 1; j <= unbounded; ++j) add_listed(tile_texel(j), s, r);
    ivec2 listed = tile_lights(1 + unbounded);
    for (int j = listed.x; j < listed.y; ++j) add_listed(tile_texel(j), s, r);
#else
    ADD_TILED_LIGHTS(s, r)
#endif
    ADD_OTHER_LIGHTS(s, r)
#ifdef USE_OCCLUSION_MAP
    vec3 ambient = RE_Ambient(s) * map_occlusion;  // the file's occlusion: the ambient term alone
#else
    vec3 ambient = RE_Ambient(s);
#endif
#if defined(USE_EMISSIVE) && defined(USE_EMISSIVE_MAP)
    return r.diffuse + r.specular + ambient + u_emissive * map_emission;  // after lighting
#elif defined(USE_EMISSIVE)
    return r.diffuse + r.specular + ambient + u_emissive;  // material.emissive, after lighting
#else
    return r.diffuse + r.specular + ambient;
#endif
}
