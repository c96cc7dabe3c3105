// The directional light (lighthouse/scene/lights/directional.py): its record, DIR_TEXELS fields a
// light, (direction the light travels, shadow views: its cascades), (radiance, shadow slot). It has
// no position: the surface's is not read.
Incident directional_light(int i, vec3 position) {
    int k = DIR_BASE + i;
    return Incident(-light_texel(k).xyz, light_texel(k + NUM_DIR_LIGHTS).rgb);
}
