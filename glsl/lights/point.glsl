// The point light (lighthouse/scene/lights/point.py): its record, POINT_TEXELS fields a light,
//   (position, 1/range), (radiance, shadow slot), (attenuation, 0)
Incident point_light(int i, vec3 position) {
    const int n = NUM_POINT_LIGHTS;
    int k = POINT_BASE + i;
    vec4 p = light_texel(k);
    vec3 to_light;
    float d;
    if (!within_range(p, position, to_light, d)) return NO_LIGHT;
    vec3 radiance = light_texel(k + n).rgb;
    return Incident(safe_normalize(to_light), radiance * attenuate(light_texel(k + 2 * n).xyz, d, p.w));
}
