// Half-Lambert: the serialized coefficient 0.5 N.L + 0.5 times the surface colour.
#ifdef MODEL_HALF_LAMBERT
void RE_Direct(Incident light, Surface s, inout Reflected r) {
    r.diffuse += light.radiance * s.albedo * serialized_lambert(s.normal, light.direction);
}

vec3 RE_Ambient(Surface s) { return vec3(0.0); }
#endif
