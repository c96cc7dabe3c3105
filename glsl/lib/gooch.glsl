// Gooch cool-to-warm shading (Gooch et al. 1998): colour stands in for light.
//   k_cool = b * cool + alpha * albedo,  k_warm = y * warm + beta * albedo,
//   each light adds radiance * mix(k_cool, k_warm, t), t from the serialized coefficient I':
//   gooch: t = I'; cel-gooch: t = ramp(I') (the blend quantised); GOOCH_RESERIALIZE then takes the
//   lecture's portion of the gradient, t = 0.5 t + 0.25. cel-gooch may add cel's specular band
//   (USE_CEL_SPECULAR, lib/cel.glsl), as Gooch et al. put highlights over the blend.
#if defined(MODEL_GOOCH) || defined(MODEL_CEL_GOOCH)
uniform vec3 u_gooch_cool;
uniform vec3 u_gooch_warm;
uniform vec4 u_gooch_bya;  // (b, y, alpha, beta)

void RE_Direct(Incident light, Surface s, inout Reflected r) {
    float t = serialized_lambert(s.normal, light.direction);
#ifdef MODEL_CEL_GOOCH
    t = ramp(t).r;
#endif
#ifdef GOOCH_RESERIALIZE
    t = 0.5 * t + 0.25;
#endif
    vec3 k_cool = u_gooch_bya.x * u_gooch_cool + u_gooch_bya.z * s.albedo;
    vec3 k_warm = u_gooch_bya.y * u_gooch_warm + u_gooch_bya.w * s.albedo;
    r.diffuse += light.radiance * mix(k_cool, k_warm, t);
#if defined(MODEL_CEL_GOOCH) && defined(USE_CEL_SPECULAR)
    r.specular += cel_specular_band(light, s);
#endif
}

vec3 RE_Ambient(Surface s) { return vec3(0.0); }
#endif
