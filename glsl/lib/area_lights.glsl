// Area lights (rect, disk): the exact irradiance of a uniform, one-sided polygon by Lambert's closed
// form, cut to the surface's horizon, and the default RE_Direct_Area every model gets.
//
// F = 1/2 sum_edges theta_i g_i is the polygon's vector irradiance per unit radiance at the point
// (theta_i the angle edge i subtends, g_i the unit normal of the plane through the point and the
// edge, pointing at the light); N.F is its projected solid angle, so the Lambert diffuse of a light
// of radiance L is albedo * L * N.F (docs/conventions.md, "Area lights": the small-light limit is
// a point light's albedo * L * A cos(light) cos(surface) / d^2). The reference computes the same
// in NumPy and checks it by quadrature (lighthouse/exact/area.py).
#if NUM_AREA_LIGHTS > 0
const float AREA_PI = 3.14159265358979;

// Vertex k of the light's polygon, counter-clockwise about its normal: a rectangle's corners, or a
// disk's regular polygon of the disk's area (vertices at r sqrt(2 pi / (n sin(2 pi / n))), so a far
// disk is exact; near one, the measured error is in docs/conventions.md).
vec3 area_vertex(AreaLight l, int k) {
    if (l.edges == 4) {
        float sx = (k == 1 || k == 2) ? 1.0 : -1.0;
        float sy = k >= 2 ? 1.0 : -1.0;
        return l.center + sx * l.axis_x + sy * l.axis_y;
    }
    float n = float(l.edges);
    float t = 2.0 * AREA_PI * float(k) / n;
    float grow = sqrt(2.0 * AREA_PI / (n * sin(2.0 * AREA_PI / n)));
    return l.center + grow * (cos(t) * l.axis_x + sin(t) * l.axis_y);
}

// One edge's share of F (before the 1/2): the angle from a to b about the point, as atan of the cross
// and dot products (acos of the dot loses float32's precision at the small angles of a far light),
// along the unit normal of their plane that points at a counter-clockwise polygon's light.
vec3 edge_irradiance(vec3 a, vec3 b) {
    vec3 c = cross(b, a);
    float s = length(c);
    return s > 1e-30 ? c * (atan(s, dot(a, b)) / s) : vec3(0.0);
}

// F of the polygon's vertices T (v - P), cut to axis.a >= 0 where clip is true (a convex polygon
// crosses the horizon at most twice: the part below is replaced by the edge along the horizon from
// where it leaves to where it comes back). Zero behind the emitting side. T is the identity for
// the light's own irradiance; the linearly transformed cosines' M^-1 for their specular
// (lib/area_specular.glsl), whose cut is at the transformed cosine's horizon, z = 0.
vec3 area_polygon_irradiance(AreaLight l, vec3 P, mat3 T, vec3 axis, bool clip) {
    if (dot(P - l.center, l.normal) <= 0.0) return vec3(0.0);
    vec3 F = vec3(0.0);
    vec3 leaves = vec3(0.0);
    vec3 returns = vec3(0.0);
    bool crossed = false;
    vec3 a = T * (area_vertex(l, 0) - P);
    float ha = clip ? dot(axis, a) : 1.0;
    for (int k = 1; k <= l.edges; ++k) {
        vec3 b = T * (area_vertex(l, k % l.edges) - P);
        float hb = clip ? dot(axis, b) : 1.0;
        if (ha >= 0.0 && hb >= 0.0) {
            F += edge_irradiance(a, b);
        } else if (ha >= 0.0) {
            leaves = a + (b - a) * (ha / (ha - hb));
            F += edge_irradiance(a, leaves);
            crossed = true;
        } else if (hb >= 0.0) {
            returns = a + (b - a) * (ha / (ha - hb));
            F += edge_irradiance(returns, b);
        }
        a = b;
        ha = hb;
    }
    if (crossed) F += edge_irradiance(leaves, returns);
    return 0.5 * F;
}

// F at P, of the polygon cut to N.v >= 0 where clip is true.
vec3 area_vector_irradiance(AreaLight l, vec3 P, vec3 N, bool clip) {
    return area_polygon_irradiance(l, P, mat3(1.0), N, clip);
}

#include "area_specular.glsl"

// The default hook: the light as a directional one along F with radiance L |F|. For the models
// whose diffuse is max(0, N.L) (they define AREA_CLIP_HORIZON) F is the clipped polygon's, so their
// diffuse, L |F| max(0, N.F/|F|) = L N.F, is exact; the others (half-Lambert, cel, Gooch, custom:
// coefficients defined below the horizon too) see the whole polygon, which is their point-light
// formula in the small-light limit. The Phong family's specular is shading.area_method's
// (lib/area_specular.glsl); other lobes (cel's band) see F's direction.
#ifndef RE_Direct_Area
#ifdef AREA_CLIP_HORIZON
const bool AREA_CLIP = true;
#else
const bool AREA_CLIP = false;
#endif
void RE_Direct_Area_default(AreaLight light, Surface s, inout Reflected r) {
    vec3 F = area_vector_irradiance(light, s.position, s.normal, AREA_CLIP);
    float f = length(F);
    if (f <= 0.0) return;  // behind the emitter, or all of it below the horizon
#ifdef AREA_SPECULAR_METHOD
    Reflected part = Reflected(vec3(0.0), vec3(0.0));
    RE_Direct(Incident(F / f, light.radiance * f), s, part);
    r.diffuse += part.diffuse;
    r.specular += area_specular(light, s);
#else
    RE_Direct(Incident(F / f, light.radiance * f), s, r);
#endif
}
#define RE_Direct_Area RE_Direct_Area_default
#endif
#endif
