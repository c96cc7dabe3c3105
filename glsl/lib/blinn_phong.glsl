// Blinn-Phong: Phong with the half vector H = (L + V) / |L + V| and (N.H)^(b alpha), b = 4 by
// default so that its highlight is about as wide as Phong's.
#ifdef MODEL_BLINN_PHONG
#define AREA_CLIP_HORIZON  // diffuse max(0, N.L): an area light is cut to the horizon
void RE_Direct(Incident light, Surface s, inout Reflected r) {
    float NL = dot(s.normal, light.direction);
    if (NL <= TERMINATOR_EPS) return;
    vec3 H = safe_normalize(light.direction + s.view);
    r.diffuse += light.radiance * u_kd * s.albedo * NL;
    r.specular += light.radiance * u_ks * safe_pow(dot(s.normal, H), u_blinn_exponent * u_shininess);
}

vec3 RE_Ambient(Surface s) { return u_ka * s.albedo; }
#endif
