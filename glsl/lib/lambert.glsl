// Lambert: the diffuse coefficient N.L, clamped to [0, 1], times the surface colour.
#ifdef MODEL_LAMBERT
#define AREA_CLIP_HORIZON  // diffuse max(0, N.L): an area light is cut to the horizon
void RE_Direct(Incident light, Surface s, inout Reflected r) {
    r.diffuse += light.radiance * s.albedo * max(dot(s.normal, light.direction), 0.0);
}

vec3 RE_Ambient(Surface s) { return vec3(0.0); }
#endif
