// Your own model (shading.model: custom): the file named by shading.glsl defines
//   vec3 custom_direct(vec3 N, vec3 L, vec3 V, vec3 radiance, vec3 albedo)  -- one light's contribution
//   vec3 custom_ambient(vec3 N, vec3 V, vec3 albedo)                        -- once per point shaded
// with N, L, V unit vectors in the lighting space (N the surface normal, L toward the light, V toward
// the eye; zero where undefined), radiance the light's colour x intensity x attenuation x cone and
// albedo the surface colour. It may read the material uniforms (u_albedo, u_ka, u_kd, u_ks,
// u_shininess, u_metallic, u_roughness, u_blinn_exponent: surface.glsl), the built-ins (u_time, u_frame, u_resolution,
// u_camera_position: common.glsl) and uniforms of its own (the scene's uniforms: key).
// "<shading.glsl>" is no file: the assembler puts the scene's file there, and nothing in
// a program without a custom model (lighthouse/shaders/assemble.py).
#ifdef MODEL_CUSTOM
#include "<shading.glsl>"

void RE_Direct(Incident light, Surface s, inout Reflected r) {
    r.diffuse += custom_direct(s.normal, light.direction, s.view, light.radiance, s.albedo);
}

vec3 RE_Ambient(Surface s) { return custom_ambient(s.normal, s.view, s.albedo); }
#endif
