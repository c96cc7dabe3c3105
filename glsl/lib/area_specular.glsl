// The specular of an area light for the Phong family, by shading.area_method (one define of
// lighthouse/scene/area_methods.py's table). The exact answer is ks L times the integral of the lobe
// over the light's solid angle (on the lit side); neither method here is exact (docs/conventions.md,
// README "Area lights": the measured error and where each fails).
//   AREA_SPECULAR_REPRESENTATIVE: Karis 2013's representative point, the point of the light nearest
//     the reflection ray, lit as one direction, times the light's solid angle capped at the lobe's
//     own (2 pi / (e + 1) for (R.L)^e: the Phong form of Karis's energy normalisation).
//   AREA_SPECULAR_SAMPLED: AREA_SAMPLES point lights at the cells of a stratified grid on the area,
//     each of intensity L dA cos(light) / d^2.
//   AREA_SPECULAR_LTC: linearly transformed cosines (Heitz et al. 2016): the lobe as |f| times a
//     clamped cosine seen through a matrix M, whose integral over the polygon is the cosine's over
//     the polygon transformed by M^-1, cut at z = 0 (area_polygon_irradiance); M^-1 and |f| from
//     the table scripts/ltc/fit.py fitted to this model's lobe (lighthouse/data/ltc.npz).
#if defined(AREA_SPECULAR_REPRESENTATIVE) || defined(AREA_SPECULAR_SAMPLED) || defined(AREA_SPECULAR_LTC)
#define AREA_SPECULAR_METHOD

// The model's specular alone for one direction and radiance.
vec3 specular_of(vec3 direction, vec3 radiance, Surface s) {
    Reflected part = Reflected(vec3(0.0), vec3(0.0));
    RE_Direct(Incident(direction, radiance), s, part);
    return part.specular;
}

// The point of the light at local coordinates (u, v) in [-1, 1]^2 (a disk: the unit disk).
vec3 area_point(AreaLight l, vec2 uv) { return l.center + uv.x * l.axis_x + uv.y * l.axis_y; }

float area_of(AreaLight l) {
    float a = length(l.axis_x) * length(l.axis_y);
    return l.edges == 4 ? 4.0 * a : AREA_PI * a;
}
#endif

#ifdef AREA_SPECULAR_REPRESENTATIVE
// Solid angle of the triangle (P, a, b, c) (Van Oosterom and Strackee 1983).
float triangle_solid_angle(vec3 a, vec3 b, vec3 c) {
    float la = length(a), lb = length(b), lc = length(c);
    float num = abs(dot(a, cross(b, c)));
    float den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
    return 2.0 * atan(num, den);
}

// The light's solid angle at P: a fan of triangles from its centre over its polygon.
float area_solid_angle(AreaLight l, vec3 P) {
    vec3 c = l.center - P;
    float omega = 0.0;
    vec3 a = area_vertex(l, 0) - P;
    for (int k = 1; k <= l.edges; ++k) {
        vec3 b = area_vertex(l, k % l.edges) - P;
        omega += triangle_solid_angle(c, a, b);
        a = b;
    }
    return omega;
}

vec3 area_specular(AreaLight l, Surface s) {
    vec3 R = reflect(-s.view, s.normal);
    vec3 to_c = l.center - s.position;
    float along = dot(R, l.normal);
    float t = along < -1e-6 ? dot(to_c, l.normal) / along : -1.0;
    // Where the ray meets the light's plane; a ray that never does: its point as far as the centre,
    // pressed onto the plane (the plane's point nearest it).
    vec3 q = s.position + R * (t > 0.0 ? t : length(to_c));
    q -= dot(q - l.center, l.normal) * l.normal;
    vec2 uv = vec2(dot(q - l.center, l.axis_x) / dot(l.axis_x, l.axis_x),
                   dot(q - l.center, l.axis_y) / dot(l.axis_y, l.axis_y));
    uv = l.edges == 4 ? clamp(uv, -1.0, 1.0) : uv / max(1.0, length(uv));
    vec3 L = safe_normalize(area_point(l, uv) - s.position);
#ifdef MODEL_PHONG
    float e = u_shininess;
#else
    float e = 0.25 * u_blinn_exponent * u_shininess;  // (N.H)^(4e') is about (R.L)^e'
#endif
    float omega = min(area_solid_angle(l, s.position), 2.0 * AREA_PI / (e + 1.0));
    return specular_of(L, l.radiance * omega, s);
}
#endif

#ifdef AREA_SPECULAR_SAMPLED
vec3 area_specular(AreaLight l, Surface s) {
    const int n = AREA_SAMPLES_SIDE;
    float dA = area_of(l) / float(n * n);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            vec2 cell = (vec2(i, j) + 0.5) / float(n);
            // A disk's cells: equal-area polar cells (radius sqrt(a), angle 2 pi b).
            vec2 uv = l.edges == 4 ? 2.0 * cell - 1.0
                                   : sqrt(cell.x) * vec2(cos(2.0 * AREA_PI * cell.y), sin(2.0 * AREA_PI * cell.y));
            vec3 d = area_point(l, uv) - s.position;
            float d2 = dot(d, d);
            vec3 L = d * inversesqrt(d2);
            float cos_l = max(-dot(L, l.normal), 0.0);
            sum += specular_of(L, l.radiance * (dA * cos_l / d2), s);
        }
    }
    return sum;
}
#endif

#ifdef AREA_SPECULAR_LTC
// LTC_SIZE x 2 LTC_SIZE texels, linear: rows [0, LTC_SIZE) M^-1's entries (m00, m02, m20, m22)
// over m11, rows [LTC_SIZE, 2 LTC_SIZE) the amplitudes (|f|, |f| weighted by (1 - V.H)^5); a
// texel's column is t = sqrt(1 - N.V) and its row the lobe's width r, both on LTC_SIZE nodes
// from 0 (LTC_R_MIN) to 1 (lighthouse/shaders/ltc.py).
uniform sampler2D u_ltc;

// The lobe's width r: physical, the perceptual roughness; the Phong family, the exponent's
// (2 / (e + 2))^(1/4), the fit's own axis.
float ltc_width() {
#if defined(MODEL_PHYSICAL)
    return physical_roughness();
#elif defined(MODEL_PHONG)
    return pow(2.0 / (max(u_shininess, 0.0) + 2.0), 0.25);
#else
    return pow(2.0 / (max(u_blinn_exponent * u_shininess, 0.0) + 2.0), 0.25);
#endif
}

// The table's value at (r, t) in its block (0: the matrix, 1: the amplitudes), between nodes
// linearly, never across the two blocks' edge.
vec4 ltc_texel(float r, float t, int block) {
    float row = (clamp(r, LTC_R_MIN, 1.0) - LTC_R_MIN) / (1.0 - LTC_R_MIN);
    vec2 node = vec2(clamp(t, 0.0, 1.0), row) * float(LTC_SIZE - 1) + vec2(0.5, 0.5 + float(block * LTC_SIZE));
    return texture(u_ltc, node / vec2(float(LTC_SIZE), float(2 * LTC_SIZE)));
}

vec3 area_specular(AreaLight l, Surface s) {
    vec3 N = s.normal;
    float NV = clamp(dot(N, s.view), 0.0, 1.0);
    // The frame of the fit: the view in the x-z plane (T1 along its tangent part); seen along the
    // normal, any tangent (the lobe is symmetric about N there).
    vec3 T1 = s.view - N * dot(N, s.view);
    T1 = dot(T1, T1) > 1e-12 ? normalize(T1) : normalize(abs(N.x) < 0.9 ? cross(N, vec3(1.0, 0.0, 0.0))
                                                                         : cross(N, vec3(0.0, 1.0, 0.0)));
    vec3 T2 = cross(N, T1);
    float r = ltc_width();
    float t = sqrt(1.0 - NV);
    vec4 m = ltc_texel(r, t, 0);
    vec2 amplitude = ltc_texel(r, t, 1).xy;
    mat3 inverse_m = mat3(vec3(m.x, 0.0, m.z), vec3(0.0, 1.0, 0.0), vec3(m.y, 0.0, m.w)) *
                     transpose(mat3(T1, T2, N));
    float integral = area_polygon_irradiance(l, s.position, inverse_m, vec3(0.0, 0.0, 1.0), true).z / AREA_PI;
#ifdef MODEL_PHYSICAL
    vec3 f0 = physical_f0(s.albedo);  // F = f0 (1 - w) + w, w the Schlick weight
    return l.radiance * (f0 * (amplitude.x - amplitude.y) + amplitude.y) * max(integral, 0.0);
#else
    return l.radiance * u_ks * (amplitude.x * max(integral, 0.0));
#endif
}
#endif
