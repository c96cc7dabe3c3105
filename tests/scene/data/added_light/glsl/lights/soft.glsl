// A test-only light type (tests/scene/test_light_type_added.py): a point light whose radiance falls
// off as 1 / (1 + d), d the world distance. Its record, SOFT_TEXELS fields a light:
//   (position, 0), (radiance, 0)
Incident soft_light(int i, vec3 position) {
    int k = SOFT_BASE + i;
    vec3 to_light = light_texel(k).xyz - position;
    float d = length(to_light) * u_length_to_world;
    return Incident(safe_normalize(to_light), light_texel(k + NUM_SOFT_LIGHTS).rgb / (1.0 + d));
}
