// The surface colour: material.color, times the albedo map where the object has one (USE_ALBEDO_MAP),
// times the mesh's vertex colour where it has them (USE_VERTEX_COLOR).
// The map is an sRGB texture, so what texture() returns is already linear; vertex colours arrive
// linear (lighthouse/scene/mesh_files.py decodes the formats that store them as sRGB).

#ifdef USE_ALBEDO_MAP
uniform sampler2D u_albedo_map;

vec3 surface_albedo(vec2 uv) {
    return u_albedo * texture(u_albedo_map, uv).rgb;
}

// The vertex stage has no derivatives to pick a mip level with: it reads the full-resolution level.
vec3 surface_albedo_lod0(vec2 uv) {
    return u_albedo * textureLod(u_albedo_map, uv, 0.0).rgb;
}
#endif

#ifdef USE_VERTEX_COLOR
vec3 with_vertex_color(vec3 albedo, vec3 vertex_color) {
    return albedo * vertex_color;
}
#endif
