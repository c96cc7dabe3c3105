// The one light loop every model uses.
//
// Contract: a model chunk (models.glsl picks one by MODEL_*) defines
//   void RE_Direct(Incident light, Surface s, inout Reflected r)  -- adds one light's reflection
//   vec3 RE_Ambient(Surface s)                                   -- light not from any light
// and the loop sums RE_Direct over every light of the scene (in screen space, over the point and
// spot lights listed for the pixel's tile), then adds RE_Ambient. A light whose
// radiance is zero here (beyond its range, outside its cone) adds nothing and is skipped.
//
// An area light (rect, disk: NUM_RECT_LIGHTS, NUM_DISK_LIGHTS) is not a direction and a radiance,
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

#ifdef USE_SHADOWS
#include "shadows.glsl"
// The texel of each type's record whose w holds the shadow slot (gpu/lights.py SLOT_FIELD).
#define POINT_SLOT(i) (NUM_POINT_LIGHTS + (i))
#define DIR_SLOT(i) (DIR_BASE + NUM_DIR_LIGHTS + (i))
#define SPOT_SLOT(i) (SPOT_BASE + 3 * NUM_SPOT_LIGHTS + (i))
#define POINT_LIGHT(i, s) shadowed(point_light(i, s.position), POINT_SLOT(i), true, s)
#define DIR_LIGHT(i, s) shadowed(directional_light(i), DIR_SLOT(i), false, s)
#define SPOT_LIGHT(i, s) shadowed(spot_light(i, s.position), SPOT_SLOT(i), false, s)
#else
#define POINT_LIGHT(i, s) point_light(i, s.position)
#define DIR_LIGHT(i, s) directional_light(i)
#define SPOT_LIGHT(i, s) spot_light(i, s.position)
#endif

void add_direct(Incident light, Surface s, inout Reflected r) {
    if (light.radiance != vec3(0.0)) RE_Direct(light, s, r);
}

#include "area_lights.glsl"

#if defined(USE_LIGHT_TILES) && NUM_POINT_LIGHTS + NUM_SPOT_LIGHTS > 0
#include "light_tiles.glsl"
#define LOOP_TILES
#endif

#ifdef LOOP_TILES
// Light k of the lists: the point lights' indices first, then the spot lights'.
void add_listed(int k, Surface s, inout Reflected r) {
#if NUM_POINT_LIGHTS > 0 && NUM_SPOT_LIGHTS > 0
    if (k < NUM_POINT_LIGHTS) add_direct(POINT_LIGHT(k, s), s, r);
    else add_direct(SPOT_LIGHT(k - NUM_POINT_LIGHTS, s), s, r);
#elif NUM_POINT_LIGHTS > 0
    add_direct(POINT_LIGHT(k, s), s, r);
#else
    add_direct(SPOT_LIGHT(k, s), s, r);
#endif
}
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
#if NUM_POINT_LIGHTS > 0
    for (int i = 0; i < NUM_POINT_LIGHTS; ++i) add_direct(POINT_LIGHT(i, s), s, r);
#endif
#if NUM_SPOT_LIGHTS > 0
    for (int i = 0; i < NUM_SPOT_LIGHTS; ++i) add_direct(SPOT_LIGHT(i, s), s, r);
#endif
#endif
#if NUM_DIR_LIGHTS > 0
    for (int i = 0; i < NUM_DIR_LIGHTS; ++i) RE_Direct(DIR_LIGHT(i, s), s, r);
#endif
#if NUM_RECT_LIGHTS > 0
    for (int i = 0; i < NUM_RECT_LIGHTS; ++i) RE_Direct_Area(rect_light(i), s, r);
#endif
#if NUM_DISK_LIGHTS > 0
    for (int i = 0; i < NUM_DISK_LIGHTS; ++i) RE_Direct_Area(disk_light(i), s, r);
#endif
    return r.diffuse + r.specular + RE_Ambient(s);
}
