// A rim light: Lambert's diffuse, plus a glow where the surface turns away from the eye (N.V
// near 0), the silhouette's light of a back-lit subject. Two uniforms with defaults: the scene's
// uniforms: may set them (custom_rim.yaml sets the power), and --set can too.
uniform vec3 u_rim_color = vec3(0.3, 0.6, 1.0);
uniform float u_rim_power = 3.0;

vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) {
    return radiance * u_kd * albedo * max(dot(N, L), 0.0);
}

vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) {
    float rim = pow(1.0 - clamp(dot(N, V), 0.0, 1.0), u_rim_power);
    return u_ka * albedo + rim * u_rim_color;
}
