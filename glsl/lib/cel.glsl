// Cel shading: the serialized coefficient I' re-mapped by the ramp (blocky bands, not a gradient),
// times the surface colour; plus k_a, and an optional hard-edged specular band (USE_CEL_SPECULAR).
#ifdef MODEL_CEL
uniform float u_cel_specular;  // the band's threshold on (N.H)^(b alpha)

void RE_Direct(Incident light, Surface s, inout Reflected r) {
    r.diffuse += light.radiance * s.albedo * ramp(serialized_lambert(s.normal, light.direction));
#ifdef USE_CEL_SPECULAR
    if (dot(s.normal, light.direction) > TERMINATOR_EPS) {
        float spec = safe_pow(dot(s.normal, safe_normalize(light.direction + s.view)), u_blinn_exponent * u_shininess);
        r.specular += light.radiance * u_ks * step(u_cel_specular, spec);
    }
#endif
}

vec3 RE_Ambient(Surface s) { return u_ka * s.albedo; }
#endif
