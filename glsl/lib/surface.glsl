// The shading inputs at one point, all in the lighting space (SPACE_*), and the material uniforms.

uniform vec3 u_albedo;       // material.color, linear
uniform float u_ka;
uniform float u_kd;
uniform float u_ks;
uniform float u_shininess;
uniform float u_blinn_exponent;
uniform float u_metallic;     // physical: material.metallic and roughness
uniform float u_roughness;
uniform vec3 u_emissive;     // material.emissive, linear (USE_EMISSIVE)

uniform vec3 u_eye;          // eye position in lighting space
uniform vec3 u_view_dir;     // toward the viewer, for PROJECTION_ORTHOGRAPHIC

struct Surface {
    vec3 position;
    vec3 normal;   // unit (or zero where undefined)
    vec3 view;     // unit, toward the eye
    vec3 albedo;
};

// Light reflected toward the eye, split so that models can weight the parts.
struct Reflected {
    vec3 diffuse;
    vec3 specular;
};

vec3 view_direction(vec3 position) {
#ifdef PROJECTION_ORTHOGRAPHIC
    return u_view_dir;
#else
    return safe_normalize(u_eye - position);
#endif
}

Surface make_surface(vec3 position, vec3 normal, vec3 albedo) {
    return Surface(position, normal, view_direction(position), albedo);
}

// Every map's mirrored repeat (outside the branches: an include is made once, where it first stands).
#include "wrap.glsl"

// Here, before the models, which read its values (the physical model its metallic-roughness).
#ifdef USE_MATERIAL_MAPS
#include "material_maps.glsl"
#endif
