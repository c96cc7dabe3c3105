// glTF 2.0's metallic-roughness BRDF (the specification's Appendix B), with the height-correlated
// Smith visibility (the glTF Sample Viewer's; Appendix B writes the separable form: the two differ
// by the measured figures in docs/models.md):
//   c_diff = lerp(albedo, 0, metallic), F0 = lerp(0.04, albedo, metallic), alpha = roughness^2
//   F = F0 + (1 - F0) (1 - |V.H|)^5
//   D = alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2)
//   Vis = 1/2 / (N.L sqrt((N.V)^2 (1 - alpha^2) + alpha^2) + |N.V| sqrt((N.L)^2 (1 - alpha^2) + alpha^2))
//   f = (1 - F) c_diff / pi + F D Vis, and each light adds f * radiance * N.L
// The ambient term is k_a * c_diff, as the Phong family's k_a * albedo. The reference evaluates
// the same in NumPy from its own code (lighthouse/exact/physical.py).
#ifdef MODEL_PHYSICAL
#define AREA_CLIP_HORIZON  // diffuse max(0, N.L): an area light is cut to the horizon
const float PHYSICAL_PI = 3.14159265358979;
const float PHYSICAL_ALPHA_MIN = 1e-3;  // shading_models.ALPHA_MIN: alpha 0 is a delta lobe

// The material's factors, times the file's metallic-roughness map where it has one.
#ifdef USE_METAL_ROUGH_MAP
float physical_metallic() { return u_metallic * map_metallic; }
float physical_roughness() { return u_roughness * map_roughness; }
#else
float physical_metallic() { return u_metallic; }
float physical_roughness() { return u_roughness; }
#endif

vec3 physical_c_diff(vec3 albedo) { return mix(albedo, vec3(0.0), physical_metallic()); }
vec3 physical_f0(vec3 albedo) { return mix(vec3(0.04), albedo, physical_metallic()); }

void RE_Direct(Incident light, Surface s, inout Reflected r) {
    float NL = dot(s.normal, light.direction);
    if (NL <= TERMINATOR_EPS) return;
    float NV = abs(dot(s.normal, s.view));
    vec3 H = safe_normalize(light.direction + s.view);
    float NH = max(dot(s.normal, H), 0.0);
    float VH = clamp(abs(dot(s.view, H)), 0.0, 1.0);
    float rough = physical_roughness();
    float alpha = max(rough * rough, PHYSICAL_ALPHA_MIN);
    float a2 = alpha * alpha;
    vec3 f0 = physical_f0(s.albedo);
    float m = 1.0 - VH;
    vec3 F = f0 + (1.0 - f0) * (m * m * m * m * m);
    float d = NH * NH * (a2 - 1.0) + 1.0;
    float D = a2 / (PHYSICAL_PI * d * d);
    float vis = 0.5 / (NL * sqrt(NV * NV * (1.0 - a2) + a2) + NV * sqrt(NL * NL * (1.0 - a2) + a2));
    r.diffuse += light.radiance * (1.0 - F) * physical_c_diff(s.albedo) * (NL / PHYSICAL_PI);
    r.specular += light.radiance * F * (D * vis * NL);
}

vec3 RE_Ambient(Surface s) { return u_ka * physical_c_diff(s.albedo); }
#endif
