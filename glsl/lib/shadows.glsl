// Shadow-map lookups (USE_SHADOWS): a shadowed light's visibility in [0, 1] at a surface point,
// from its views in the shadow atlas (frame/shadows.py writes it in the shadow pass). A view is
//   u_shadow_matrix: world to its clip space
//   u_shadow_origin: (light position, 1 / far) for a spot or point face (radial depth); for the
//                    directional map (direction the light travels, -1 / (far - near))
//   u_shadow_rect:   (x0, y0, size, kernel) in atlas texels: its tile, and the PCF kernel's width
//   u_shadow_bias:   (bias, slope bias, normal offset, texel): biases in texels of the map at the
//                    receiver; texel = world units a texel (directional), per unit distance (radial)
// The lookup needs the world position and normal, whatever the lighting space: u_space_to_world
// carries them back (the identity in world space). A directional light's cascades are its views
// in turn (frame/cascades.py), their number in its record: shadowed_cascades picks one.
uniform sampler2D u_shadow_atlas;
uniform mat4 u_shadow_matrix[NUM_SHADOW_VIEWS];
uniform vec4 u_shadow_origin[NUM_SHADOW_VIEWS];
uniform vec4 u_shadow_rect[NUM_SHADOW_VIEWS];
uniform vec4 u_shadow_bias[NUM_SHADOW_VIEWS];
uniform mat4 u_space_to_world;
uniform mat3 u_normal_space_to_world;

const float SHADOW_SLOPE_CLAMP = 10.0;  // scene/shadow_filters.py SLOPE_CLAMP

// The fraction of the kernel's texels that see the light from the world point P (unit normal N).
float shadow_view(int v, vec3 P, vec3 N) {
    vec4 o = u_shadow_origin[v];
    vec4 b = u_shadow_bias[v];
    vec4 rect = u_shadow_rect[v];
    bool radial = o.w > 0.0;
    vec3 L = radial ? safe_normalize(o.xyz - P) : -o.xyz;
    // A surface's side facing away from the light is exactly in its own shadow, a closed mesh's
    // (the ray toward the light enters it) and an open one's (the plane stands between) alike
    // (docs/conventions.md); the map cannot say so near the terminator, where the slope bias is
    // largest: a plane 1 degree past it came out lit (tests/property/test_random_lights.py).
    if (dot(N, L) < 0.0) return 0.0;
    float texel = radial ? b.w * length(o.xyz - P) : b.w;  // world units a texel, here
    float c = abs(dot(N, L));
    float tan_t = min(sqrt(max(1.0 - c * c, 0.0)) / max(c, 1e-6), SHADOW_SLOPE_CLAMP);
    vec3 Q = P + N * (b.z * texel);  // normal offset: off the surface, out of its own texels
    vec4 clip = u_shadow_matrix[v] * vec4(Q, 1.0);
    if (clip.w <= 0.0) return 1.0;
    vec3 ndc = clip.xyz / clip.w;
    if (any(greaterThan(abs(ndc.xy), vec2(1.0)))) return 1.0;  // outside the map: nothing casts there
    float depth = radial ? length(Q - o.xyz) * o.w : ndc.z * 0.5 + 0.5;
    int reach = int(rect.w) / 2;
    // The kernel's far texels see a sloped receiver deeper by their distance times tan: the slope
    // term grows with the reach (tests/stability/test_shadow_acne.py).
    depth -= (b.x + b.y * tan_t * (0.5 + float(reach))) * texel * abs(o.w);
    vec2 t = rect.xy + (ndc.xy * 0.5 + 0.5) * rect.z;
    ivec2 centre = ivec2(floor(t));
    ivec2 lo = ivec2(rect.xy), hi = ivec2(rect.xy + rect.z) - 1;
    float lit = 0.0;
    for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
            float stored = texelFetch(u_shadow_atlas, clamp(centre + ivec2(dx, dy), lo, hi), 0).r;
            lit += depth <= stored ? 1.0 : 0.0;
        }
    }
    float n = float(2 * reach + 1);
    return lit / (n * n);
}

// A point light's cube: the face its major axis picks, faces +X, -X, +Y, -Y, +Z, -Z from base.
float shadow_cube(int base, vec3 P, vec3 N) {
    vec3 d = P - u_shadow_origin[base].xyz;
    vec3 a = abs(d);
    int face = a.x >= a.y && a.x >= a.z ? (d.x > 0.0 ? 0 : 1) : (a.y >= a.z ? (d.y > 0.0 ? 2 : 3) : (d.z > 0.0 ? 4 : 5));
    return shadow_view(base + face, P, N);
}

// Whether view v's map holds the world point P with its kernel and the normal offset around it.
bool shadow_holds(int v, vec3 P) {
    vec4 clip = u_shadow_matrix[v] * vec4(P, 1.0);
    vec4 rect = u_shadow_rect[v];
    float reach = float(int(rect.w) / 2) + u_shadow_bias[v].z + 1.0;  // texels
    vec3 ndc = clip.xyz / clip.w;
    return all(lessThan(abs(ndc.xy), vec2(1.0 - 2.0 * reach / rect.z))) && abs(ndc.z) <= 1.0;
}

// A directional light's cascades (frame/cascades.py): ``views_texel``'s w their number, their
// views from the light's slot, finest (nearest the eye) first; the first whose map holds the point
// decides, the last one past them all (it reaches the farthest receiver in view).
Incident shadowed_cascades(Incident light, int slot_texel, int views_texel, Surface s) {
    int slot = int(light_texel(slot_texel).w) - 1;
    if (slot < 0 || light.radiance == vec3(0.0)) return light;
    int n = int(light_texel(views_texel).w + 0.5);
    vec3 P = (u_space_to_world * vec4(s.position, 1.0)).xyz;
    vec3 N = safe_normalize(u_normal_space_to_world * s.normal);
    int v = slot + n - 1;
    for (int c = 0; c < n - 1; ++c) {
        if (shadow_holds(slot + c, P)) {
            v = slot + c;
            break;
        }
    }
    return Incident(light.direction, light.radiance * shadow_view(v, P, N));
}

// The light whose record holds ``slot_texel`` (its w: first view + 1, 0 for an unshadowed light),
// its radiance times the visibility at the surface.
Incident shadowed(Incident light, int slot_texel, bool cube, Surface s) {
    int slot = int(light_texel(slot_texel).w) - 1;
    if (slot < 0 || light.radiance == vec3(0.0)) return light;
    vec3 P = (u_space_to_world * vec4(s.position, 1.0)).xyz;
    vec3 N = safe_normalize(u_normal_space_to_world * s.normal);
    float seen = cube ? shadow_cube(slot, P, N) : shadow_view(slot, P, N);
    return Incident(light.direction, light.radiance * seen);
}
