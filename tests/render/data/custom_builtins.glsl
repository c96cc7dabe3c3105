// A custom model reading every built-in of user GLSL (the uniform handshake test's variant).
vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo) {
    return radiance * albedo * max(dot(N, L), 0.0) * (1.0 + u_time);
}

vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo) {
    return vec3(float(u_frame) * 0.01, u_resolution.x * 1e-4, u_camera_position.z * 1e-3);
}
