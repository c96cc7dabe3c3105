// The spot light (lighthouse/scene/lights/spot.py): its record, SPOT_TEXELS fields a light,
//   (position, 1/range), (radiance, cos inner), (attenuation, cos outer), (axis, shadow slot)
// Only the surface inside the cone is lit, smoothly from the inner to the outer angle.
Incident spot_light(int i, vec3 position) {
    const int n = NUM_SPOT_LIGHTS;
    int k = SPOT_BASE + i;
    vec4 p = light_texel(k);
    vec3 to_light;
    float d;
    if (!within_range(p, position, to_light, d)) return NO_LIGHT;
    vec4 radiance_inner = light_texel(k + n);
    vec4 att_outer = light_texel(k + 2 * n);
    vec3 L = safe_normalize(to_light);
    float cone = safe_smoothstep(att_outer.w, radiance_inner.w, dot(-L, light_texel(k + 3 * n).xyz));
    return Incident(L, radiance_inner.rgb * cone * attenuate(att_outer.xyz, d, p.w));
}
