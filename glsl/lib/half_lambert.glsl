// Half-Lambert: the "serialized" coefficient 0.5 N.L + 0.5 keeps the whole [-1, 1] range of N.L.
#ifdef MODEL_HALF_LAMBERT
void RE_Direct(Incident light, Surface s, inout Reflected r) {
    float NL = dot(s.normal, light.direction);
    // A zero direction (light on the surface) is no light at all, not the 0.5 of a grazing one.
    float k = dot(light.direction, light.direction) > 0.0 ? 0.5 * NL + 0.5 : 0.0;
    r.diffuse += light.radiance * s.albedo * k;
}

vec3 RE_Ambient(Surface s) { return vec3(0.0); }
#endif
