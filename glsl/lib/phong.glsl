// Phong: k_d N.L + k_s (V.R)^alpha per light, plus k_a; specular only on the lit side.
#ifdef MODEL_PHONG
#define AREA_CLIP_HORIZON  // diffuse max(0, N.L): an area light is cut to the horizon
void RE_Direct(Incident light, Surface s, inout Reflected r) {
    float NL = dot(s.normal, light.direction);
    if (NL <= TERMINATOR_EPS) return;
    vec3 R = 2.0 * NL * s.normal - light.direction;  // reflect(-L, N)
    r.diffuse += light.radiance * u_kd * s.albedo * NL;
    r.specular += light.radiance * u_ks * safe_pow(dot(R, s.view), u_shininess);
}

vec3 RE_Ambient(Surface s) { return u_ka * s.albedo; }
#endif
