// The one light loop every model uses.
//
// Contract: a model chunk (models.glsl picks one by MODEL_*) defines
//   void RE_Direct(Incident light, Surface s, inout Reflected r)  -- adds one light's reflection
//   vec3 RE_Ambient(Surface s)                                   -- light not from any light
// and the loop sums RE_Direct over every light of the scene, then adds RE_Ambient. A light whose
// radiance is zero here (beyond its range, outside its cone) adds nothing and is skipped.

void add_direct(Incident light, Surface s, inout Reflected r) {
    if (light.radiance != vec3(0.0)) RE_Direct(light, s, r);
}

vec3 shade(Surface s) {
    Reflected r = Reflected(vec3(0.0), vec3(0.0));
#if NUM_POINT_LIGHTS > 0
    for (int i = 0; i < NUM_POINT_LIGHTS; ++i) add_direct(point_light(i, s.position), s, r);
#endif
#if NUM_DIR_LIGHTS > 0
    for (int i = 0; i < NUM_DIR_LIGHTS; ++i) RE_Direct(directional_light(i), s, r);
#endif
#if NUM_SPOT_LIGHTS > 0
    for (int i = 0; i < NUM_SPOT_LIGHTS; ++i) add_direct(spot_light(i, s.position), s, r);
#endif
    return r.diffuse + r.specular + RE_Ambient(s);
}
