// Cel shading: the serialized coefficient I' re-mapped by the ramp (blocky bands, not a gradient),
// times the surface colour; plus k_a, and an optional hard-edged specular band (USE_CEL_SPECULAR).

#ifdef USE_CEL_SPECULAR
// The band, for cel and cel-gooch: k_s times the light where (N.H)^(b alpha) reaches the threshold,
// on the lit side only.
uniform float u_cel_specular;

vec3 cel_specular_band(Incident light, Surface s) {
    vec3 band = vec3(0.0);
    if (dot(s.normal, light.direction) > TERMINATOR_EPS) {
        float spec = safe_pow(dot(s.normal, safe_normalize(light.direction + s.view)), u_blinn_exponent * u_shininess);
        band = light.radiance * u_ks * step(u_cel_specular, spec);
    }
    return band;
}
#endif

#ifdef MODEL_CEL
void RE_Direct(Incident light, Surface s, inout Reflected r) {
    r.diffuse += light.radiance * s.albedo * ramp(serialized_lambert(s.normal, light.direction));
#ifdef USE_CEL_SPECULAR
    r.specular += cel_specular_band(light, s);
#endif
}

vec3 RE_Ambient(Surface s) { return u_ka * s.albedo; }
#endif
