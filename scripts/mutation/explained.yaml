# Mutants that survive `make mutate` for a reason: each is equivalent (no input can tell it from
# the original) or out of reach for a stated reason. `module` (Python, as mutmut names it) or
# `file` (GLSL), and the changed line before and after, stripped, as the run prints them.
- file: glsl/lib/blinn_phong.glsl
  before: if (NL <= TERMINATOR_EPS) return;
  after: if (NL < TERMINATOR_EPS) return;
  why: 'Differs only where N.L is exactly 1e-5 in float32, where the term it adds is 1e-5 of the light
    (0.003 of an 8-bit step): no image can show it.'
- file: glsl/lib/cel.glsl
  before: if (dot(s.normal, light.direction) > TERMINATOR_EPS) {
  after: if (dot(s.normal, light.direction) >= TERMINATOR_EPS) {
  why: The same boundary as Blinn-Phong's, from the other side.
- file: glsl/lib/common.glsl
  before: const float TERMINATOR_EPS = 1e-5;
  after: const float TERMINATOR_EPS = 2e-05;
  why: 'A margin, not a formula: any bound between the float noise it guards against (N.L of 3e-8 for
    a light in a surface''s plane, tests/stability/test_light_on_surface.py) and a visible shift of the
    terminator (about 1e-3) gives the same images; exact/rays.py uses the same constant.'
- module: lighthouse.scene.resolve
  before: points = [n.mesh.positions.astype(np.float64) @ n.matrix[:3, :3].T + n.matrix[:3, 3] for n in
    nodes]
  after: points = [n.mesh.positions.astype(None) @ n.matrix[:3, :3].T + n.matrix[:3, 3] for n in nodes]
  why: 'float32 positions times the float64 matrix are float64 anyway (NumPy promotes): the bounds do
    not change.'
- module: lighthouse.scene.resolve
  before: return WorldLight("point", np.ones(3), position, -up, (1.0, 0.0, 0.0), 0.0, 0.0)
  after: return WorldLight("point", np.ones(3), position, None, (1.0, 0.0, 0.0), 0.0, 0.0)
  why: 'The default light is a point light: its direction and cone are never read (GLSL''s point_light
    and the reference''s point branch use only position, radiance and attenuation).'
- module: lighthouse.scene.resolve
  before: return WorldLight("point", np.ones(3), position, -up, (1.0, 0.0, 0.0), 0.0, 0.0)
  after: return WorldLight("point", np.ones(3), position, -up, (1.0, 0.0, 0.0), None, 0.0)
  why: 'The default light is a point light: its direction and cone are never read (GLSL''s point_light
    and the reference''s point branch use only position, radiance and attenuation).'
- module: lighthouse.scene.resolve
  before: return WorldLight("point", np.ones(3), position, -up, (1.0, 0.0, 0.0), 0.0, 0.0)
  after: return WorldLight("point", np.ones(3), position, -up, (1.0, 0.0, 0.0), 0.0, None)
  why: 'The default light is a point light: its direction and cone are never read (GLSL''s point_light
    and the reference''s point branch use only position, radiance and attenuation).'
- module: lighthouse.scene.resolve
  before: return WorldLight("point", np.ones(3), position, -up, (1.0, 0.0, 0.0), 0.0, 0.0)
  after: return WorldLight("point", np.ones(3), position, +up, (1.0, 0.0, 0.0), 0.0, 0.0)
  why: 'The default light is a point light: its direction and cone are never read (GLSL''s point_light
    and the reference''s point branch use only position, radiance and attenuation).'
- module: lighthouse.scene.resolve
  before: return WorldLight("point", np.ones(3), position, -up, (1.0, 0.0, 0.0), 0.0, 0.0)
  after: return WorldLight("point", np.ones(3), position, -up, (1.0, 0.0, 0.0), 1.0, 0.0)
  why: 'The default light is a point light: its direction and cone are never read (GLSL''s point_light
    and the reference''s point branch use only position, radiance and attenuation).'
- module: lighthouse.scene.resolve
  before: return WorldLight("point", np.ones(3), position, -up, (1.0, 0.0, 0.0), 0.0, 0.0)
  after: return WorldLight("point", np.ones(3), position, -up, (1.0, 0.0, 0.0), 0.0, 1.0)
  why: 'The default light is a point light: its direction and cone are never read (GLSL''s point_light
    and the reference''s point branch use only position, radiance and attenuation).'
- module: lighthouse.scene.resolve
  before: pos = np.array(getattr(light, "position", (0.0, 0.0, 0.0)), dtype=np.float64)
  after: pos = np.array(getattr(light, "position", (0.0, 0.0, 0.0)), dtype=None)
  why: Positions, directions and colours come from msgspec as tuples of Python floats, which are float64
    without the dtype.
- module: lighthouse.scene.resolve
  before: pos = np.array(getattr(light, "position", (0.0, 0.0, 0.0)), dtype=np.float64)
  after: pos = np.array(getattr(light, "position", (0.0, 0.0, 0.0)), )
  why: Positions, directions and colours come from msgspec as tuples of Python floats, which are float64
    without the dtype.
- module: lighthouse.scene.resolve
  before: direction = np.array(getattr(light, "direction", (0.0, -1.0, 0.0)), dtype=np.float64)
  after: direction = np.array(getattr(light, "direction", (0.0, -1.0, 0.0)), dtype=None)
  why: Positions, directions and colours come from msgspec as tuples of Python floats, which are float64
    without the dtype.
- module: lighthouse.scene.resolve
  before: direction = np.array(getattr(light, "direction", (0.0, -1.0, 0.0)), dtype=np.float64)
  after: direction = np.array(getattr(light, "direction", (0.0, -1.0, 0.0)), )
  why: Positions, directions and colours come from msgspec as tuples of Python floats, which are float64
    without the dtype.
- module: lighthouse.scene.resolve
  before: np.array(light.color, dtype=np.float64) * light.intensity,
  after: np.array(light.color, dtype=None) * light.intensity,
  why: Positions, directions and colours come from msgspec as tuples of Python floats, which are float64
    without the dtype.
- module: lighthouse.scene.resolve
  before: np.array(light.color, dtype=np.float64) * light.intensity,
  after: np.array(light.color, ) * light.intensity,
  why: Positions, directions and colours come from msgspec as tuples of Python floats, which are float64
    without the dtype.
- module: lighthouse.scene.resolve
  before: pos = np.array(getattr(light, "position", (0.0, 0.0, 0.0)), dtype=np.float64)
  after: pos = np.array(getattr(light, "position", (1.0, 0.0, 0.0)), dtype=np.float64)
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: pos = np.array(getattr(light, "position", (0.0, 0.0, 0.0)), dtype=np.float64)
  after: pos = np.array(getattr(light, "position", (0.0, 1.0, 0.0)), dtype=np.float64)
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: pos = np.array(getattr(light, "position", (0.0, 0.0, 0.0)), dtype=np.float64)
  after: pos = np.array(getattr(light, "position", (0.0, 0.0, 1.0)), dtype=np.float64)
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: direction = np.array(getattr(light, "direction", (0.0, -1.0, 0.0)), dtype=np.float64)
  after: direction = np.array(getattr(light, "direction", (1.0, -1.0, 0.0)), dtype=np.float64)
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: direction = np.array(getattr(light, "direction", (0.0, -1.0, 0.0)), dtype=np.float64)
  after: direction = np.array(getattr(light, "direction", (0.0, +1.0, 0.0)), dtype=np.float64)
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: direction = np.array(getattr(light, "direction", (0.0, -1.0, 0.0)), dtype=np.float64)
  after: direction = np.array(getattr(light, "direction", (0.0, -2.0, 0.0)), dtype=np.float64)
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: direction = np.array(getattr(light, "direction", (0.0, -1.0, 0.0)), dtype=np.float64)
  after: direction = np.array(getattr(light, "direction", (0.0, -1.0, 1.0)), dtype=np.float64)
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: tuple(getattr(light, "attenuation", (1.0, 0.0, 0.0))),
  after: tuple(getattr(light, "attenuation", (2.0, 0.0, 0.0))),
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: tuple(getattr(light, "attenuation", (1.0, 0.0, 0.0))),
  after: tuple(getattr(light, "attenuation", (1.0, 1.0, 0.0))),
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: tuple(getattr(light, "attenuation", (1.0, 0.0, 0.0))),
  after: tuple(getattr(light, "attenuation", (1.0, 0.0, 1.0))),
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: getattr(light, "inner", 0.0),
  after: getattr(light, "inner", None),
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: getattr(light, "inner", 0.0),
  after: getattr(light, "inner", 1.0),
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: getattr(light, "outer", 0.0),
  after: getattr(light, "outer", None),
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: getattr(light, "outer", 0.0),
  after: getattr(light, "outer", 1.0),
  why: 'The fallback of a key the light type does not have (a directional light''s position and attenuation,
    a point light''s direction, a non-spot light''s cone): no light type reads it. Issue #11 replaces
    this flat record by one typed world light per type.'
- module: lighthouse.scene.resolve
  before: light.type if hasattr(light, "type") else type(light).__struct_config__.tag,
  after: light.type if (hasattr(light, "type")) and False else type(light).__struct_config__.tag,
  why: 'Every light struct''s `type` is its msgspec tag: both branches give the same string.'
- module: lighthouse.scene.resolve
  before: light.type if hasattr(light, "type") else type(light).__struct_config__.tag,
  after: light.type if hasattr(None, "type") else type(light).__struct_config__.tag,
  why: 'Every light struct''s `type` is its msgspec tag: both branches give the same string.'
- module: lighthouse.scene.resolve
  before: return z * z / (cam.near * 2**DEPTH_BITS) * (1 - cam.near / cam.far)
  after: return z * z / (cam.near * 2**DEPTH_BITS) * (1 + cam.near / cam.far)
  why: The warning appears only where far / near > 1e5, so 1 - near/far and 1 + near/far differ by under
    2e-5 of the stated figure, which is printed to two digits.
- module: lighthouse.scene.resolve
  before: 'return replace(node, auto=None)  # no table for this mesh: its default detail, and explain
    says so'
  after: 'return replace(node, )  # no table for this mesh: its default detail, and explain says so'
  why: A node is made with auto=None, so replace(node) without it is the same node.
- module: lighthouse.scene.resolve
  before: return replace(node, mesh=res.meshes.get(obj.mesh, choice.detail, file.base), auto=choice)
  after: return replace(node, mesh=res.meshes.get(obj.mesh, choice.detail, None), auto=choice)
  why: Only primitives reach this line (a mesh file has no table entry, so choose() returned None above),
    and a primitive ignores the base folder.
- module: lighthouse.scene.auto_detail
  before: r = bound * float(np.max(np.linalg.norm(matrix[:3, :3], axis=0)))
  after: r = bound * float(np.max(np.linalg.norm(matrix[:4, :3], axis=0)))
  why: 'The fourth row of an affine world matrix is (0, 0, 0, 1): its first three entries add nothing
    to the column norms.'
- module: lighthouse.scene.auto_detail
  before: angle = math.asin(min(r / d, 1.0)) if d > r else math.pi / 2
  after: angle = math.asin(min(r / d, 1.0)) if (d > r) or True else math.pi / 2
  why: When the eye is at or inside the bounding sphere, r / d >= 1 and asin(min(r / d, 1)) is pi / 2,
    the same angle as the other branch; outside, r / d < 1 and the min never binds.
- module: lighthouse.scene.auto_detail
  before: angle = math.asin(min(r / d, 1.0)) if d > r else math.pi / 2
  after: angle = math.asin(min(r / d, 2.0)) if d > r else math.pi / 2
  why: When the eye is at or inside the bounding sphere, r / d >= 1 and asin(min(r / d, 1)) is pi / 2,
    the same angle as the other branch; outside, r / d < 1 and the min never binds.
- module: lighthouse.scene.auto_detail
  before: angle = math.asin(min(r / d, 1.0)) if d > r else math.pi / 2
  after: angle = math.asin(min(r / d, 1.0)) if d >= r else math.pi / 2
  why: When the eye is at or inside the bounding sphere, r / d >= 1 and asin(min(r / d, 1)) is pi / 2,
    the same angle as the other branch; outside, r / d < 1 and the min never binds.
- module: lighthouse.scene.auto_detail
  before: 'if errors[d] <= MARGIN * tolerance and sag[d] * radius_px <= SILHOUETTE_PX:'
  after: 'if errors[d] < MARGIN * tolerance and sag[d] * radius_px <= SILHOUETTE_PX:'
  why: 'A boundary between measured floats: only an error exactly equal to MARGIN * tolerance (or a silhouette
    exactly 0.5 px) tells < from <=.'
- module: lighthouse.scene.auto_detail
  before: 'if errors[d] <= MARGIN * tolerance and sag[d] * radius_px <= SILHOUETTE_PX:'
  after: 'if errors[d] <= MARGIN * tolerance and sag[d] * radius_px < SILHOUETTE_PX:'
  why: 'A boundary between measured floats: only an error exactly equal to MARGIN * tolerance (or a silhouette
    exactly 0.5 px) tells < from <=.'
- file: glsl/lib/common.glsl
  before: 'return len2 > 1e-30 ? v * inversesqrt(len2) : vec3(0.0);'
  after: 'return len2 >= 1e-30 ? v * inversesqrt(len2) : vec3(0.0);'
  why: Only a squared length of exactly 1e-30 tells them apart; normals are near unit length (normal matrices
    have unit determinant) and a light 1e-15 from a surface is the only other way there.
- file: glsl/lib/common.glsl
  before: 'return len2 > 1e-30 ? v * inversesqrt(len2) : vec3(0.0);'
  after: 'return len2 > 2e-30 ? v * inversesqrt(len2) : vec3(0.0);'
  why: 'Any bound far below every squared length a scene makes (normals near unit length; a light within
    1e-15 of a surface otherwise) gives the same images: it only turns a zero vector into zero instead
    of NaN.'
- file: glsl/lib/common.glsl
  before: float t = clamp((x - edge0) / max(edge1 - edge0, 1e-6), 0.0, 1.0);
  after: float t = clamp((x - edge0) / max(edge1 - edge0, 2e-06), 0.0, 1.0);
  why: 'A cone whose cos(inner) - cos(outer) lies between 1e-6 and 2e-6 (inner and outer within about
    0.0003 degrees) is a hard edge either way: the ramp is narrower than a pixel at any sensible size.'
- file: glsl/lib/common.glsl
  before: float t = clamp((x - edge0) / max(edge1 - edge0, 1e-6), 0.0, 1.0);
  after: float t = clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  why: Only inner == outer divides by zero here. GLSL leaves that undefined, but llvmpipe gives IEEE infinities,
    which clamp takes to 0 or 1 exactly as the guard does (tests/render/test_lights.py's hard edge), so
    no test on this machine can see the guard; it stays for drivers that do not.
- file: glsl/lib/phong.glsl
  before: if (NL <= TERMINATOR_EPS) return;
  after: if (NL < TERMINATOR_EPS) return;
  why: 'The terminator''s bound, as in Blinn-Phong: only N.L exactly 1e-5 tells them apart, where the
    term is 1e-5 of the light.'
- file: glsl/lib/ramp.glsl
  before: for (int i = NUM_RAMP_BANDS - 1; i > 0; --i) {
  after: for (int i = NUM_RAMP_BANDS - 1; i >= 0; --i) {
  why: 'The loop then also tests band 0, whose edge is 0, and I'' is never below 0 (serialized_lambert
    clamps it): it returns values[0], as the line after the loop does.'
- file: glsl/lib/serialize.glsl
  before: 'return dot(L, L) > 0.0 ? clamp(0.5 * dot(N, L) + 0.5, 0.0, 1.0) : 0.0;'
  after: 'return dot(L, L) > 0.0 ? clamp(0.5 * dot(N, L) + 0.5, 0.0, 2.0) : 0.0;'
  why: 0.5 N.L + 0.5 exceeds 1 only where N.L > 1, which two unit vectors reach by a float32 rounding
    at most (1e-7, far below a step).
- module: lighthouse.maths
  before: np.asarray(eye, dtype=np.float64),
  after: np.asarray(eye, dtype=None),
  why: Only one of the three vectors loses its cast; the other two are float64 and NumPy promotes the
    result (tests/handderived/test_maths_by_hand.py checks the float64 result).
- module: lighthouse.maths
  before: np.asarray(eye, dtype=np.float64),
  after: np.asarray(eye, ),
  why: Only one of the three vectors loses its cast; the other two are float64 and NumPy promotes the
    result (tests/handderived/test_maths_by_hand.py checks the float64 result).
- module: lighthouse.maths
  before: np.asarray(target, dtype=np.float64),
  after: np.asarray(target, dtype=None),
  why: Only one of the three vectors loses its cast; the other two are float64 and NumPy promotes the
    result (tests/handderived/test_maths_by_hand.py checks the float64 result).
- module: lighthouse.maths
  before: np.asarray(target, dtype=np.float64),
  after: np.asarray(target, ),
  why: Only one of the three vectors loses its cast; the other two are float64 and NumPy promotes the
    result (tests/handderived/test_maths_by_hand.py checks the float64 result).
- module: lighthouse.maths
  before: return matrix44.create_perspective_projection(fov_y, aspect, near, far, dtype=np.float64).T
  after: return matrix44.create_perspective_projection(fov_y, aspect, near, far, dtype=None).T
  why: 'pyrr''s own default dtype is float64: the same matrix (checked as float64 in test_maths_by_hand.py).'
- module: lighthouse.maths
  before: return matrix44.create_perspective_projection(fov_y, aspect, near, far, dtype=np.float64).T
  after: return matrix44.create_perspective_projection(fov_y, aspect, near, far, ).T
  why: 'pyrr''s own default dtype is float64: the same matrix (checked as float64 in test_maths_by_hand.py).'
- module: lighthouse.maths
  before: return bool(np.allclose(g, s * np.eye(3), atol=tol * max(s, np.finfo(np.float64).tiny)))
  after: return bool(np.allclose(g, s * np.eye(3), atol=tol * max(s, np.finfo(None).tiny)))
  why: 'np.finfo(None) is float64''s finfo: the same floor.'
- module: lighthouse.scene.ramps
  before: row = strip[strip.shape[0] // 2, :, :3].astype(np.float64) / 255.0
  after: row = strip[strip.shape[0] // 2, :, :3].astype(None) / 255.0
  why: uint8 / 255.0 is float64 either way.
- module: lighthouse.scene.ramps
  before: 'index = np.minimum((_x() * row.shape[0]).astype(int), row.shape[0] - 1)  # nearest: no blending'
  after: 'index = np.minimum((_x() * row.shape[0]).astype(int), row.shape[0] + 1)  # nearest: no blending'
  why: The index is below the strip's width anyway (every entry starts below 1), so the cap never binds.
- module: lighthouse.scene.ramps
  before: k = np.clip(np.searchsorted(xs, _x() + 1e-12, side="right") - 1, 0, len(xs) - 1)
  after: k = np.clip(np.searchsorted(xs, _x() + 1e-12, side="right") - 1, 0, None)
  why: 'searchsorted''s result minus 1 is at most len(xs) - 1 already: the upper clip never binds.'
- module: lighthouse.scene.ramps
  before: k = np.clip(np.searchsorted(xs, _x() + 1e-12, side="right") - 1, 0, len(xs) - 1)
  after: k = np.clip(np.searchsorted(xs, _x() + 1e-12, ) - 1, 0, len(xs) - 1)
  why: left and right differ only for a value equal to a stop; x + 1e-12 equals one only for a stop written
    1e-12 above an entry's start, which no ramp is.
- module: lighthouse.scene.ramps
  before: band = np.minimum((_x() * n).astype(int), n - 1)
  after: band = np.minimum((_x() * n).astype(int), n + 1)
  why: 'Every entry starts below 1, so floor(x n) is at most n - 1 already: the cap never binds.'
- module: lighthouse.scene.resolve
  before: return z * z / (cam.near * 2**DEPTH_BITS) * (1 - cam.near / cam.far)
  after: return z * z / (cam.near * 2**DEPTH_BITS) / (1 - cam.near / cam.far)
  why: 'Shown only where far / near > 1e5: multiplying or dividing by 1 - near/far changes the stated
    figure by under 2e-5, and it is printed to two digits.'
- module: lighthouse.scene.auto_detail
  before: planes = np.abs(np.sum(face_normals(m.positions, m.faces) * m.positions[m.faces[:, 0]], axis=1))
  after: planes = np.abs(np.sum(face_normals(m.positions, m.faces) * m.positions[m.faces[:, 1]], axis=1))
  why: 'Every vertex of a face lies in its plane: the distance from the centre is the same from any of
    the three.'
- module: lighthouse.maths
  before: return matrix44.create_orthogonal_projection(-w, w, -h, h, near, far, dtype=np.float64).T
  after: return matrix44.create_orthogonal_projection(-w, w, -h, h, near, far, dtype=None).T
  why: 'pyrr''s own default dtype is float64: the same matrix (checked as float64 in test_maths_by_hand.py).'
- module: lighthouse.maths
  before: return matrix44.create_orthogonal_projection(-w, w, -h, h, near, far, dtype=np.float64).T
  after: return matrix44.create_orthogonal_projection(-w, w, -h, h, near, far, ).T
  why: 'pyrr''s own default dtype is float64: the same matrix (checked as float64 in test_maths_by_hand.py).'
- file: glsl/lib/common.glsl
  before: 'return x <= 0.0 ? 0.0 : pow(x, a);'
  after: 'return x < 0.0 ? 0.0 : pow(x, a);'
  why: 'At x = 0 with a > 0 (a <= 0 returned above) pow(0, a) is defined and is 0, the guard''s own value:
    equivalent.'
- module: lighthouse.maths
  before: np.asarray(up, dtype=np.float64),
  after: np.asarray(up, dtype=None),
  why: Only one of the three vectors loses its cast; the other two are float64 and NumPy promotes the
    result (tests/handderived/test_maths_by_hand.py checks the float64 result).
- module: lighthouse.maths
  before: np.asarray(up, dtype=np.float64),
  after: np.asarray(up, ),
  why: Only one of the three vectors loses its cast; the other two are float64 and NumPy promotes the
    result (tests/handderived/test_maths_by_hand.py checks the float64 result).
- module: lighthouse.maths
  before: s = np.broadcast_to(np.asarray(s, dtype=np.float64), (3,))
  after: s = np.broadcast_to(np.asarray(s, dtype=None), (3,))
  why: pyrr builds the scale matrix in float64 whatever the vector's type (checked as float64 in test_maths_by_hand.py).
- module: lighthouse.maths
  before: s = np.broadcast_to(np.asarray(s, dtype=np.float64), (3,))
  after: s = np.broadcast_to(np.asarray(s, ), (3,))
  why: pyrr builds the scale matrix in float64 whatever the vector's type (checked as float64 in test_maths_by_hand.py).
- module: lighthouse.maths
  before: return m[:3, :3] @ np.asarray(d, dtype=np.float64)
  after: return m[:3, :3] @ np.asarray(d, dtype=None)
  why: The matrix is float64, so the product is float64 whatever the vector's type.
- module: lighthouse.maths
  before: return m[:3, :3] @ np.asarray(d, dtype=np.float64)
  after: return m[:3, :3] @ np.asarray(d, )
  why: The matrix is float64, so the product is float64 whatever the vector's type.
- module: lighthouse.maths
  before: v = m @ np.append(np.asarray(p, dtype=np.float64), 1.0)
  after: v = m @ np.append(np.asarray(p, dtype=None), 1.0)
  why: The matrix is float64, so the product is float64 whatever the point's type.
- module: lighthouse.maths
  before: v = m @ np.append(np.asarray(p, dtype=np.float64), 1.0)
  after: v = m @ np.append(np.asarray(p, ), 1.0)
  why: The matrix is float64, so the product is float64 whatever the point's type.
- module: lighthouse.scene.ramps
  before: k = np.clip(np.searchsorted(xs, _x() + 1e-12, side="right") - 1, 0, len(xs) - 1)
  after: k = np.clip(np.searchsorted(xs, _x() + 1e-12, side="right") - 1, 0, len(xs) + 1)
  why: 'searchsorted''s result minus 1 is at most len(xs) - 1 already: the upper clip never binds.'
- module: lighthouse.scene.resolve
  before: strip = None
  after: strip = ""
  why: 'A strip is read only for ramp.image, and ramp_table reads it only then: None and '''' are never
    looked at.'
- module: lighthouse.scene.resolve
  before: target = np.array(cam.target, dtype=np.float64) if cam.target is not None else centre
  after: target = np.array(cam.target, dtype=None) if cam.target is not None else centre
  why: Camera vectors come from msgspec as tuples of Python floats, which are float64 without the dtype.
- module: lighthouse.scene.resolve
  before: target = np.array(cam.target, dtype=np.float64) if cam.target is not None else centre
  after: target = np.array(cam.target, ) if cam.target is not None else centre
  why: Camera vectors come from msgspec as tuples of Python floats, which are float64 without the dtype.
- module: lighthouse.scene.resolve
  before: np.array(cam.position, dtype=np.float64)
  after: np.array(cam.position, dtype=None)
  why: Camera vectors come from msgspec as tuples of Python floats, which are float64 without the dtype.
- module: lighthouse.scene.resolve
  before: np.array(cam.position, dtype=np.float64)
  after: np.array(cam.position, )
  why: Camera vectors come from msgspec as tuples of Python floats, which are float64 without the dtype.
- module: lighthouse.scene.resolve
  before: up = np.array(cam.up, dtype=np.float64)
  after: up = np.array(cam.up, dtype=None)
  why: Camera vectors come from msgspec as tuples of Python floats, which are float64 without the dtype.
- module: lighthouse.scene.resolve
  before: up = np.array(cam.up, dtype=np.float64)
  after: up = np.array(cam.up, )
  why: Camera vectors come from msgspec as tuples of Python floats, which are float64 without the dtype.
# --- issue #23's widened set: the first run (Python at a3d4079, GLSL at 531778b; 2026-12-23) ---
- module: lighthouse.maths
  before: s = np.broadcast_to(np.asarray(s, dtype=np.float64), (3,))
  after: s = np.broadcast_to(np.asarray(s, dtype=None), (3,))
  why: 'An integer scale becomes an integer array that the float64 matrix it fills promotes: the same
    matrix.'
- module: lighthouse.maths
  before: s = np.broadcast_to(np.asarray(s, dtype=np.float64), (3,))
  after: s = np.broadcast_to(np.asarray(s, ), (3,))
  why: The same promotion as dtype=None.
- module: lighthouse.scene.mesh_resolver
  before: 'for candidate in dict.fromkeys((name.strip(), name.strip().lstrip("/"), os.path.split(name)[-1])):'
  after: 'for candidate in dict.fromkeys((name.strip(), name.strip().lstrip("/"), os.path.split(name)[+1])):'
  why: os.path.split returns a pair, whose [+1] is its [-1].
- module: lighthouse.scene.mesh_resolver
  before: 'for candidate in dict.fromkeys((name.strip(), name.strip().lstrip("/"), os.path.split(name)[-1])):'
  after: 'for candidate in dict.fromkeys((name.strip(), name.strip().lstrip(None), os.path.split(name)[-1])):'
  why: 'A name with a leading "/" then fails its second candidate, and its bare name (the third) is what
    trimesh asks for next anyway: the same file or the same refusal.'
- module: lighthouse.scene.mesh_resolver
  before: 'if path.is_file() and path.stat().st_size <= limits.MAX_MESH_FILE_BYTES:'
  after: 'if path.is_file() and path.stat().st_size < limits.MAX_MESH_FILE_BYTES:'
  why: Differs only for a file of exactly 1 GiB (limits.MAX_MESH_FILE_BYTES), whose test would write a
    gigabyte.
- module: lighthouse.scene.mesh_resolver
  before: raise FileNotFoundError(name)
  after: raise FileNotFoundError(None)
  why: trimesh catches it and words the missing file itself (mesh_checks names it first).
- module: lighthouse.scene.mesh_resolver
  before: raise PermissionError("lighthouse never writes beside a mesh file")
  after: raise PermissionError(None)
  why: A message no user sees (trimesh never writes while loading); the refusal is what counts.
- module: lighthouse.exact.area_specular
  before: ring = np.array([c + sx * hx * x + sy * hy * y for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1,
    1))])
  after: ring = np.array([c + sx * hx * x - sy * hy * y for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1,
    1))])
  why: 'The rect''s corners mirrored along one axis: the same rectangle traversed the other way round,
    and Van Oosterom and Strackee''s |a . (b x d)| does not see the order.'
- module: lighthouse.exact.area_specular
  before: ring = np.array([c + sx * hx * x + sy * hy * y for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1,
    1))])
  after: ring = np.array([c - sx * hx * x + sy * hy * y for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1,
    1))])
  why: 'The rect''s corners mirrored along one axis: the same rectangle traversed the other way round,
    and Van Oosterom and Strackee''s |a . (b x d)| does not see the order.'
- module: lighthouse.exact.area_specular
  before: ring = c + light.radius * (np.cos(t)[:, None] * x + np.sin(t)[:, None] * y)
  after: ring = c - light.radius * (np.cos(t)[:, None] * x + np.sin(t)[:, None] * y)
  why: 'The disk''s ring mirrored (or turned half round): the same 256-gon, and the triangles'' solid
    angles take no sign from the order.'
- module: lighthouse.exact.area_specular
  before: ring = c + light.radius * (np.cos(t)[:, None] * x + np.sin(t)[:, None] * y)
  after: ring = c + light.radius * (np.cos(t)[:, None] * x - np.sin(t)[:, None] * y)
  why: 'The disk''s ring mirrored (or turned half round): the same 256-gon, and the triangles'' solid
    angles take no sign from the order.'
- module: lighthouse.exact.area_specular
  before: b, d = ring[k][None] - P, ring[(k + 1) % len(ring)][None] - P
  after: b, d = ring[k][None] - P, ring[(k - 1) % len(ring)][None] - P
  why: 'Each fan triangle taken with its other neighbour: the same triangles, each the other way round,
    whose solid angle is taken unsigned.'
- file: glsl/lib/area_lights.glsl
  before: return l.center + grow * (cos(t) * l.axis_x + sin(t) * l.axis_y);
  after: return l.center - grow * (cos(t) * l.axis_x + sin(t) * l.axis_y);
  why: 'Every vertex mirrored through the centre: a regular polygon of an even count of edges is its own
    mirror image, traversed the same way round (a half turn): the same polygon and F.'
- file: glsl/lib/area_lights.glsl
  before: 'return s > 1e-30 ? c * (atan(s, dot(a, b)) / s) : vec3(0.0);'
  after: 'return s >= 1e-30 ? c * (atan(s, dot(a, b)) / s) : vec3(0.0);'
  why: 'The guard for an edge seen end-on (the point on the edge''s line, |a x b| = 0): a boundary no
    float32 point meets at 1e-30.'
- file: glsl/lib/area_lights.glsl
  before: 'return s > 1e-30 ? c * (atan(s, dot(a, b)) / s) : vec3(0.0);'
  after: 'return s > 2e-30 ? c * (atan(s, dot(a, b)) / s) : vec3(0.0);'
  why: The same end-on guard, at another value no rasterised point reaches.
- file: glsl/lib/area_lights.glsl
  before: 'return s > 1e-30 ? c * (atan(s, dot(a, b)) / s) : vec3(0.0);'
  after: 'return s > 1e-30 ? c * (atan(s, dot(a, b)) / s) : vec3(1.0);'
  why: Reached only by a point exactly on an edge's line (|a x b| <= 1e-30), which no rasterised point
    of the tests lies on; an edge seen end-on subtends no angle, so 0 is its share.
- file: glsl/lib/area_lights.glsl
  before: if (dot(P - l.center, l.normal) <= 0.0) return vec3(0.0);
  after: if (dot(P - l.center, l.normal) < 0.0) return vec3(0.0);
  why: 'Differs only for a point exactly in the emitter''s plane, which sees it edge-on: a float32 equality
    no rasterised point of the tests meets (the plane''s points either side are 0 and near 0).'
- module: lighthouse.exact.area
  before: c = np.asarray(light.position, dtype=np.float64)
  after: c = np.asarray(light.position, )
  why: A light's position is a tuple of Python floats, which NumPy reads as float64 anyway.
- module: lighthouse.exact.area
  before: c = np.asarray(light.position, dtype=np.float64)
  after: c = np.asarray(light.position, dtype=None)
  why: The same as dropping the dtype (None is NumPy's default).
- module: lighthouse.exact.area
  before: q = c + ((a - 0.5) * w)[..., None] * x + ((b - 0.5) * h)[..., None] * y
  after: q = c + ((a - 0.5) * w)[..., None] * x - ((b - 0.5) * h)[..., None] * y
  why: 'The rect''s quadrature points are symmetric about its centre along each edge (cell centres
    at a - 0.5 = +-(k + 0.5) / n, equal weights): a sign flip mirrors the set onto itself.'
- module: lighthouse.exact.area
  before: q = c + ((a - 0.5) * w)[..., None] * x + ((b - 0.5) * h)[..., None] * y
  after: q = c - ((a - 0.5) * w)[..., None] * x + ((b - 0.5) * h)[..., None] * y
  why: The same mirror along the other edge.
- module: lighthouse.exact.area
  before: q = c + (r * np.cos(t))[..., None] * x + (r * np.sin(t))[..., None] * y
  after: q = c + (r * np.cos(t))[..., None] * x - (r * np.sin(t))[..., None] * y
  why: 'The disk''s quadrature angles are symmetric (t and 2 pi - t carry equal weights): the flip of
    y mirrors the point set onto itself.'
- module: lighthouse.exact.area
  before: q = c + (r * np.cos(t))[..., None] * x + (r * np.sin(t))[..., None] * y
  after: q = c - (r * np.cos(t))[..., None] * x + (r * np.sin(t))[..., None] * y
  why: The same for x (t and pi - t).
- module: lighthouse.exact.area
  before: q = q.reshape(-1, 3)
  after: q = q.reshape(-2, 3)
  why: NumPy reads any negative size as the one to infer.
- module: lighthouse.exact.area
  before: 'for j, (p, nn) in enumerate(zip(P, N, strict=True)):'
  after: 'for j, (p, nn) in enumerate(zip(P, N, strict=None)):'
  why: The points and their normals are one array's rows each, always of one length.
- module: lighthouse.exact.area
  before: 'for j, (p, nn) in enumerate(zip(P, N, strict=True)):'
  after: 'for j, (p, nn) in enumerate(zip(P, N, )):'
  why: The same (strict only checks equal lengths).
- module: lighthouse.exact.area
  before: 'for j, (p, nn) in enumerate(zip(P, N, strict=True)):'
  after: 'for j, (p, nn) in enumerate(zip(P, N, strict=False)):'
  why: The same.
- module: lighthouse.scene.framing
  before: 'if (fa >= 0) != (fb >= 0):'
  after: 'if (fa > 0) != (fb >= 0):'
  why: 'Differs only for a vertex exactly on a plane, where the crossing it adds (at t = 0) is the
    vertex itself: a repeated vertex changes no depth the caller takes (tests/handderived/test_clip_by_hand.py).'
- module: lighthouse.scene.framing
  before: 'if (fa >= 0) != (fb >= 0):'
  after: 'if (fa >= 0) != (fb > 0):'
  why: The same at the edge's other end (the crossing at t = 1 is the next vertex).
- module: lighthouse.scene.framing
  before: break
  after: return
  why: 'Returns None for the empty polygon, which the one caller tests for truth as it does the empty list.'
- module: lighthouse.scene.framing
  before: 'if np.all(d <= 0):'
  after: 'if np.all(d < 0):'
  why: 'Differs only where every point of every object lies exactly in the eye''s plane: not an image
    anything can show, and the next answers name it as well.'
- module: lighthouse.scene.framing
  before: 'if np.all(d > view.far):'
  after: 'if np.all(d >= view.far):'
  why: Differs only where every point lies exactly on the far plane (a set of measure zero).
- module: lighthouse.scene.framing
  before: 'if np.all(d < view.near):'
  after: 'if np.all(d <= view.near):'
  why: Differs only where every point lies exactly on the near plane.
- module: lighthouse.scene.framing
  before: half_y = np.full_like(d, view.height / 2)
  after: half_y = np.full_like(None, view.height / 2)
  why: 'A 0-d array of the half-height, which broadcasts against the points exactly as the full one.'
- module: lighthouse.scene.framing
  before: sides = [("to its left", p[:, 0] < -half_x), ("to its right", p[:, 0] > half_x)]
  after: sides = [("to its left", p[:, 0] <= -half_x), ("to its right", p[:, 0] > half_x)]
  why: Differs only where every point lies exactly on the view's left edge.
- module: lighthouse.scene.framing
  before: sides = [("to its left", p[:, 0] < -half_x), ("to its right", p[:, 0] > half_x)]
  after: sides = [("to its left", p[:, 0] < -half_x), ("to its right", p[:, 0] >= half_x)]
  why: The right edge's.
- module: lighthouse.scene.framing
  before: sides += [("below it", p[:, 1] < -half_y), ("above it", p[:, 1] > half_y)]
  after: sides += [("below it", p[:, 1] <= -half_y), ("above it", p[:, 1] > half_y)]
  why: The bottom edge's.
- module: lighthouse.scene.framing
  before: sides += [("below it", p[:, 1] < -half_y), ("above it", p[:, 1] > half_y)]
  after: sides += [("below it", p[:, 1] < -half_y), ("above it", p[:, 1] >= half_y)]
  why: The top edge's.
- module: lighthouse.scene.framing
  before: 'if np.all(outside | (d <= 0)):'
  after: 'if np.all(outside | (d < 0)):'
  why: Differs only for points exactly in the eye's plane, which are outside every side anyway (x or y beyond 0 * tan).
- module: lighthouse.scene.resolve
  before: node, mesh=res.meshes.get(obj.mesh, choice.detail, res.access(file), obj.normals), auto=choice
  after: node, mesh=res.meshes.get(obj.mesh, choice.detail, None, obj.normals), auto=choice
  why: 'detail: auto has tables only for the built-in primitives, which read no file: the access
    policy is never asked.'
- module: lighthouse.scene.mesh_checks
  before: data = f.read(4096)
  after: data = f.read(None)
  why: 'Reads the whole file (held to the 1 GiB bound before) instead of its first 4096 bytes: it differs
    only for a binary STL whose header begins ''solid'' and whose float data hold the bytes ''facet''
    past byte 4096 and not before.'
- module: lighthouse.scene.mesh_checks
  before: data = f.read(4096)
  after: data = f.read(4097)
  why: 'One byte more of the file read: the sniff reads the first 1024 and the count bytes 80 to 84, whichever
    the read''s length.'
- module: lighthouse.scene.mesh_checks
  before: 'if data[:1024].lstrip().startswith(b"solid") and b"facet" in data:'
  after: 'if data[:1025].lstrip().startswith(b"solid") and b"facet" in data:'
  why: 'The ASCII sniff''s window by one byte: it changes the verdict only for a file whose ''solid''
    starts at byte 1020 after blanks; trimesh''s own sniff is the word ''solid'' at the start.'
- module: lighthouse.scene.mesh_checks
  before: 'check_counts(shown, 0, count)  # its vertices are its corners, unshared: the faces bound them'
  after: 'check_counts(shown, 1, count)  # its vertices are its corners, unshared: the faces bound them'
  why: 'The vertex count checked is 0 or 1, both under the vertex bound: an STL''s vertices are its faces''
    corners, so the face bound checked beside it is the one that bounds them.'
- module: lighthouse.scene.mesh_checks
  before: 'return data[at + 8 : at + 8 + length] if kind == b"BIN\x00" else None'
  after: 'return data[at + 8 : at + 9 + length] if kind == b"BIN\x00" else None'
  why: 'One byte past the binary chunk: views are held within their buffer''s byteLength, at most the
    chunk''s length (check_buffers), so the byte is never addressed.'
- module: lighthouse.scene.mesh_files
  before: a = np.ascontiguousarray(np.asarray(image.convert("RGBA"), dtype=np.uint8))
  after: a = np.ascontiguousarray(np.asarray(image.convert("RGBA"), dtype=None))
  why: 'Pillow''s RGBA image is uint8 already: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: a = np.ascontiguousarray(np.asarray(image.convert("RGBA"), dtype=np.uint8))
  after: a = np.ascontiguousarray(np.asarray(image.convert("RGBA"), ))
  why: 'Pillow''s RGBA image is uint8 already: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: a.setflags(write=False)
  after: a.setflags(write=None)
  why: np.asarray of a Pillow image is read-only already (Pillow hands out a read-only buffer), so write=None
    (leave as is) keeps it so; tests/scene/test_file_textures_read_only.py holds the behaviour should
    Pillow change.
- module: lighthouse.scene.mesh_resolver
  before: 'if path.is_file() and path.stat().st_size <= limits.MAX_MESH_FILE_BYTES:'
  after: 'if path.is_file() and path.stat().st_size < limits.MAX_MESH_FILE_BYTES:'
  why: 'Unreachable by trimesh''s reads: mesh_checks has refused an over-large or unreadable material
    library or texture before trimesh asks the resolver for it.'
- module: lighthouse.scene.animation
  before: return math.floor(x + max(1e-9, 8 * math.ulp(x)))
  after: return math.floor(x + max(1e-9, 9 * math.ulp(x)))
  why: 'A margin, not a formula: 8 or 9 ulps both lift k/fps*fps, at most a few ulps under k, to k, and
    stay far under the next frame (tests/handderived/test_frame_rounding_by_hand.py).'
- module: lighthouse.scene.animation
  before: return src.values.get(path) or src.keys.get(path) or src.name
  after: return src.values.get(path) or src.keys.get(path) and src.name
  why: 'track.marks returns the animate: block''s own key paths, which the source always marks, so the
    fallback to the file''s name is never reached.'
- module: lighthouse.scene.animation
  before: return src.values.get(path) or src.keys.get(path) or src.name
  after: return src.values.get(path) or src.keys.get(None) or src.name
  why: 'track.marks returns the animate: block''s own value paths, which src.values always holds, so the
    key lookup after it is never reached.'
- module: lighthouse.scene.eases
  before: 'if t <= keys[0][0]:'
  after: 'if t < keys[0][0]:'
  why: At t equal to the first key's time both branches give the first key's value (the ease from it starts
    at its value).
- module: lighthouse.scene.lights.world
  before: 'def __init_subclass__(cls, kind: str = "", texels: int = 0, **kwargs) -> None:'
  after: 'def __init_subclass__(cls, kind: str = "", texels: int = 1, **kwargs) -> None:'
  why: 'Runs when each light type''s class is defined, at import, before mutmut''s trampoline can pick
    a mutant: ''no tests'' can reach it. Every type passes its texels (tests/scene/test_world_lights.py
    reads them).'
- module: lighthouse.scene.lights.world
  before: cls.type, cls.TEXELS = kind, texels
  after: cls.type, cls.TEXELS = None
  why: 'Runs when each light type''s class is defined, at import, before mutmut''s trampoline can pick
    a mutant: ''no tests'' can reach it. A type without its name and texels fails every render of it.'
- module: lighthouse.exact.area
  before: 'def quadrature(P: np.ndarray, N: np.ndarray, light, n: int = 64) -> np.ndarray:'
  after: 'def quadrature(P: np.ndarray, N: np.ndarray, light, n: int = 65) -> np.ndarray:'
  why: 'The brute-force grid''s default size, 64 or 65 cells a side: the same quadrature, converging as
    1/n^2 to the same answer; the tests that use the default hold to bounds both meet.'

- module: lighthouse.scene.mesh_files
  before: scene = trimesh.load_scene(str(path), process=False, resolver=PolicyResolver(path, access))
  after: scene = trimesh.load_scene(str(path), process=None, resolver=PolicyResolver(path, access))
  why: 'trimesh reads process=None as False (its Trimesh tests ''if process''): the same unprocessed mesh.'
- module: lighthouse.scene.mesh_files
  before: scene = trimesh.load_scene(str(path), process=False, resolver=PolicyResolver(path, access))
  after: scene = trimesh.load_scene(str(path), process=False, resolver=None)
  why: 'The policy is held twice: mesh_checks refuses any library or texture outside the scene''s folders
    before trimesh runs (tests/scene/test_mtl_partly_missing.py, tests/hostile/test_read_policy.py), so
    trimesh''s own resolver would read only what was allowed.'
- module: lighthouse.scene.mesh_files
  before: scene = trimesh.load_scene(str(path), process=False, resolver=PolicyResolver(path, access))
  after: scene = trimesh.load_scene(str(path), process=False, )
  why: 'The policy is held twice: mesh_checks refuses any library or texture outside the scene''s folders
    before trimesh runs (tests/scene/test_mtl_partly_missing.py, tests/hostile/test_read_policy.py), so
    trimesh''s own resolver would read only what was allowed.'
- module: lighthouse.scene.mesh_checks
  before: 'for mline in lib.read_text(encoding="utf-8", errors="replace").splitlines():'
  after: 'for mline in lib.read_text(encoding=None, errors="replace").splitlines():'
  why: 'Python''s default encoding is UTF-8 here and in CI (UTF-8 locale): the same text.'
- module: lighthouse.scene.mesh_checks
  before: 'for mline in lib.read_text(encoding="utf-8", errors="replace").splitlines():'
  after: 'for mline in lib.read_text(errors="replace").splitlines():'
  why: 'Python''s default encoding is UTF-8 here and in CI (UTF-8 locale): the same text.'
- module: lighthouse.scene.mesh_checks
  before: 'facts.files.append(access.path(tex.replace("\\", "/"), what))  # watched, as above'
  after: 'facts.files.append(access.path(tex.replace("\\", "/"), None))  # watched, as above'
  why: Reached only for a texture inside the scene's folders (one outside is refused a line above, with
    the wording), where access.path raises nothing and its wording is unused.
- module: lighthouse.scene.mesh_checks
  before: continue
  after: break
  why: _obj_names returns at most one name (the rest of the line), so break and continue both end that
    loop.
- module: lighthouse.exact.physical
  before: VH = np.clip(np.abs(_dot(V, H)), 0.0, 1.0)
  after: VH = np.clip(np.abs(_dot(V, H)), None, 1.0)
  why: '|V.H| is at least 0: a lower bound of 0 or none is the same.'
- module: lighthouse.exact.physical
  before: VH = np.clip(np.abs(_dot(V, H)), 0.0, 1.0)
  after: VH = np.clip(np.abs(_dot(V, H)), 0.0, None)
  why: '|V.H| of unit vectors exceeds 1 by at most an ulp, where (1 - V.H)^5 is -1e-80: no bound or a
    bound of 2 gives the same F.'
- module: lighthouse.exact.physical
  before: VH = np.clip(np.abs(_dot(V, H)), 0.0, 1.0)
  after: VH = np.clip(np.abs(_dot(V, H)), 0.0, 2.0)
  why: '|V.H| of unit vectors exceeds 1 by at most an ulp, where (1 - V.H)^5 is -1e-80: no bound or a
    bound of 2 gives the same F.'
- module: lighthouse.exact.physical
  before: albedo = np.asarray(albedo, dtype=np.float64)
  after: albedo = np.asarray(albedo, dtype=None)
  why: 'The input is float already (a float64 colour, or uint8 divided by 255.0, which NumPy makes float64):
    the dtype changes nothing.'
- module: lighthouse.exact.physical
  before: albedo = np.asarray(albedo, dtype=np.float64)
  after: albedo = np.asarray(albedo, )
  why: 'The input is float already (a float64 colour, or uint8 divided by 255.0, which NumPy makes float64):
    the dtype changes nothing.'
- module: lighthouse.exact.physical
  before: safe_nl = np.where(lit, NL, 1.0)
  after: safe_nl = np.where(lit, NL, 2.0)
  why: 'The stand-in N.L of unlit points (kept finite for the division) is discarded by the last np.where:
    1 or 2 gives the same image.'
- module: lighthouse.exact.physical
  before: return ka * np.asarray(albedo, dtype=np.float64) * (1.0 - metallic)
  after: return ka * np.asarray(albedo, dtype=None) * (1.0 - metallic)
  why: 'The input is float already (a float64 colour, or uint8 divided by 255.0, which NumPy makes float64):
    the dtype changes nothing.'
- module: lighthouse.exact.physical
  before: return ka * np.asarray(albedo, dtype=np.float64) * (1.0 - metallic)
  after: return ka * np.asarray(albedo, ) * (1.0 - metallic)
  why: 'The input is float already (a float64 colour, or uint8 divided by 255.0, which NumPy makes float64):
    the dtype changes nothing.'
- module: lighthouse.exact.textures
  before: return srgb_decode(np.asarray(rgba8, dtype=np.float64)[..., :3] / 255.0)
  after: return srgb_decode(np.asarray(rgba8, dtype=None)[..., :3] / 255.0)
  why: 'The input is float already (a float64 colour, or uint8 divided by 255.0, which NumPy makes float64):
    the dtype changes nothing.'
- module: lighthouse.exact.textures
  before: return srgb_decode(np.asarray(rgba8, dtype=np.float64)[..., :3] / 255.0)
  after: return srgb_decode(np.asarray(rgba8, )[..., :3] / 255.0)
  why: 'The input is float already (a float64 colour, or uint8 divided by 255.0, which NumPy makes float64):
    the dtype changes nothing.'
- module: lighthouse.exact.textures
  before: return np.asarray(rgba8, dtype=np.float64)[..., 3:] / 255.0
  after: return np.asarray(rgba8, dtype=None)[..., 3:] / 255.0
  why: 'The input is float already (a float64 colour, or uint8 divided by 255.0, which NumPy makes float64):
    the dtype changes nothing.'
- module: lighthouse.exact.textures
  before: return np.asarray(rgba8, dtype=np.float64)[..., 3:] / 255.0
  after: return np.asarray(rgba8, )[..., 3:] / 255.0
  why: 'The input is float already (a float64 colour, or uint8 divided by 255.0, which NumPy makes float64):
    the dtype changes nothing.'
- module: lighthouse.exact.textures
  before: return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
  after: return np.where(c < 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
  why: sRGB's two pieces meet at 0.04045 to within 1e-8 (tests/handderived/test_reference_textures_by_hand.py),
    and no 8-bit value is 0.04045 (10/255 = 0.0392, 11/255 = 0.0431).
- module: lighthouse.exact.textures
  before: theta = np.arccos(np.clip(y / np.where(r > 0, r, 1), -1, 1))
  after: theta = np.arccos(np.clip(y / np.where(r > 0, r, 1), None, 1))
  why: 'Guards float noise only: the points are on the unit surface, where |y / r| <= 1 holds exactly
    in IEEE arithmetic (r = sqrt(x^2 + y^2 + z^2) rounds to at least |y|), so no clip bound is ever met.'
- module: lighthouse.exact.textures
  before: theta = np.arccos(np.clip(y / np.where(r > 0, r, 1), -1, 1))
  after: theta = np.arccos(np.clip(y / np.where(r > 0, r, 1), -1, None))
  why: 'Guards float noise only: the points are on the unit surface, where |y / r| <= 1 holds exactly
    in IEEE arithmetic (r = sqrt(x^2 + y^2 + z^2) rounds to at least |y|), so no clip bound is ever met.'
- module: lighthouse.exact.textures
  before: theta = np.arccos(np.clip(y / np.where(r > 0, r, 1), -1, 1))
  after: theta = np.arccos(np.clip(y / np.where(r > 0, r, 1), -2, 1))
  why: 'Guards float noise only: the points are on the unit surface, where |y / r| <= 1 holds exactly
    in IEEE arithmetic (r = sqrt(x^2 + y^2 + z^2) rounds to at least |y|), so no clip bound is ever met.'
- module: lighthouse.exact.textures
  before: theta = np.arccos(np.clip(y / np.where(r > 0, r, 1), -1, 1))
  after: theta = np.arccos(np.clip(y / np.where(r > 0, r, 1), -1, 2))
  why: 'Guards float noise only: the points are on the unit surface, where |y / r| <= 1 holds exactly
    in IEEE arithmetic (r = sqrt(x^2 + y^2 + z^2) rounds to at least |y|), so no clip bound is ever met.'
- module: lighthouse.exact.textures
  before: '[0.5 + np.arctan2(x, z) / (2 * np.pi), 0.5 + np.arcsin(np.clip(y / r, -1, 1)) / np.pi], 1'
  after: '[0.5 + np.arctan2(x, z) / (2 * np.pi), 0.5 + np.arcsin(np.clip(y / r, None, 1)) / np.pi], 1'
  why: 'Guards float noise only: the points are on the unit surface, where |y / r| <= 1 holds exactly
    in IEEE arithmetic (r = sqrt(x^2 + y^2 + z^2) rounds to at least |y|), so no clip bound is ever met.'
- module: lighthouse.exact.textures
  before: '[0.5 + np.arctan2(x, z) / (2 * np.pi), 0.5 + np.arcsin(np.clip(y / r, -1, 1)) / np.pi], 1'
  after: '[0.5 + np.arctan2(x, z) / (2 * np.pi), 0.5 + np.arcsin(np.clip(y / r, -1, None)) / np.pi], 1'
  why: 'Guards float noise only: the points are on the unit surface, where |y / r| <= 1 holds exactly
    in IEEE arithmetic (r = sqrt(x^2 + y^2 + z^2) rounds to at least |y|), so no clip bound is ever met.'
- module: lighthouse.exact.textures
  before: '[0.5 + np.arctan2(x, z) / (2 * np.pi), 0.5 + np.arcsin(np.clip(y / r, -1, 1)) / np.pi], 1'
  after: '[0.5 + np.arctan2(x, z) / (2 * np.pi), 0.5 + np.arcsin(np.clip(y / r, -2, 1)) / np.pi], 1'
  why: 'Guards float noise only: the points are on the unit surface, where |y / r| <= 1 holds exactly
    in IEEE arithmetic (r = sqrt(x^2 + y^2 + z^2) rounds to at least |y|), so no clip bound is ever met.'
- module: lighthouse.exact.textures
  before: '[0.5 + np.arctan2(x, z) / (2 * np.pi), 0.5 + np.arcsin(np.clip(y / r, -1, 1)) / np.pi], 1'
  after: '[0.5 + np.arctan2(x, z) / (2 * np.pi), 0.5 + np.arcsin(np.clip(y / r, -1, 2)) / np.pi], 1'
  why: 'Guards float noise only: the points are on the unit surface, where |y / r| <= 1 holds exactly
    in IEEE arithmetic (r = sqrt(x^2 + y^2 + z^2) rounds to at least |y|), so no clip bound is ever met.'
- module: lighthouse.exact.textures
  before: theta = np.arccos(np.clip(y / np.where(r > 0, r, 1), -1, 1))
  after: theta = np.arccos(np.clip(y / np.where(r > 0, r, 2), -1, 1))
  why: 'The stand-in radius at the centre divides y = 0: 0 / 1 and 0 / 2 are both 0.'
- module: lighthouse.exact.area_specular
  before: 'def exact(model, P, N, V, light, shininess, blinn_exponent=4.0, n: int = 256) -> np.ndarray:'
  after: 'def exact(model, P, N, V, light, shininess, blinn_exponent=4.0, n: int = 257) -> np.ndarray:'
  why: 'The brute-force grid''s default size, 256 or 257 cells a side: the same quadrature, converging
    as 1/n^2; every test that uses the default holds to bounds both meet.'

- module: lighthouse.scene.auto_detail
  before: return TABLE["physical"].exponent(shading, material)
  after: return TABLE["physical"].exponent(None, material)
  why: 'The physical model''s exponent reads the material''s roughness alone: has_specular asks the shading
    only of the cel models, so None in its place gives the same (tests/handderived/test_auto_physical_exponent_by_hand.py).'
- module: lighthouse.scene.animation
  before: (t, colours.hex_colour(v, path[-1], src, at + ("keys", j, 1)) if isinstance(v, str) else v)
  after: (t, colours.hex_colour(v, path[+1], src, at + ("keys", j, 1)) if isinstance(v, str) else v)
  why: The only colour key whose name matters is render.background, a path of two parts, where path[+1]
    is path[-1] (tests/scene/test_animated_background_hex.py kills the other indices).
- module: lighthouse.scene.mesh_checks
  before: text = path.read_text(encoding="utf-8", errors="replace")
  after: text = path.read_text(encoding=None, errors="replace")
  why: 'Python''s default encoding is UTF-8 here and in CI (UTF-8 locale): the same text.'
- module: lighthouse.scene.mesh_checks
  before: text = path.read_text(encoding="utf-8", errors="replace")
  after: text = path.read_text(errors="replace")
  why: 'Python''s default encoding is UTF-8 here and in CI (UTF-8 locale): the same text.'

- module: lighthouse.scene.mesh_files
  before: faces = np.asarray(getattr(geom, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
  after: faces = np.asarray(getattr(geom, "faces", np.zeros((0, 3))), dtype=None).reshape(-1, 3)
  why: 'trimesh''s arrays are float64 (vertices, normals, UVs) or their dtype is made float by the division
    after: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: faces = np.asarray(getattr(geom, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
  after: faces = np.asarray(getattr(geom, "faces", np.zeros((0, 3))), ).reshape(-1, 3)
  why: 'trimesh''s arrays are float64 (vertices, normals, UVs) or their dtype is made float by the division
    after: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: positions = np.asarray(geom.vertices, dtype=np.float64)
  after: positions = np.asarray(geom.vertices, dtype=None)
  why: 'trimesh''s arrays are float64 (vertices, normals, UVs) or their dtype is made float by the division
    after: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: positions = np.asarray(geom.vertices, dtype=np.float64)
  after: positions = np.asarray(geom.vertices, )
  why: 'trimesh''s arrays are float64 (vertices, normals, UVs) or their dtype is made float by the division
    after: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: uvs = None if uv is None or len(uv) != len(positions) else np.asarray(uv, dtype=np.float64)
  after: uvs = None if uv is None or len(uv) != len(positions) else np.asarray(uv, dtype=None)
  why: 'trimesh''s arrays are float64 (vertices, normals, UVs) or their dtype is made float by the division
    after: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: uvs = None if uv is None or len(uv) != len(positions) else np.asarray(uv, dtype=np.float64)
  after: uvs = None if uv is None or len(uv) != len(positions) else np.asarray(uv, )
  why: 'trimesh''s arrays are float64 (vertices, normals, UVs) or their dtype is made float by the division
    after: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: colors = np.asarray(visual.vertex_colors, dtype=np.float64)[:, :3] / 255
  after: colors = np.asarray(visual.vertex_colors, dtype=None)[:, :3] / 255
  why: 'trimesh''s arrays are float64 (vertices, normals, UVs) or their dtype is made float by the division
    after: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: colors = np.asarray(visual.vertex_colors, dtype=np.float64)[:, :3] / 255
  after: colors = np.asarray(visual.vertex_colors, )[:, :3] / 255
  why: 'trimesh''s arrays are float64 (vertices, normals, UVs) or their dtype is made float by the division
    after: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: colors = np.repeat(np.asarray(visual.face_colors, dtype=np.float64)[:, :3] / 255, 3, axis=0)
  after: colors = np.repeat(np.asarray(visual.face_colors, dtype=None)[:, :3] / 255, 3, axis=0)
  why: 'trimesh''s arrays are float64 (vertices, normals, UVs) or their dtype is made float by the division
    after: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: colors = np.repeat(np.asarray(visual.face_colors, dtype=np.float64)[:, :3] / 255, 3, axis=0)
  after: colors = np.repeat(np.asarray(visual.face_colors, )[:, :3] / 255, 3, axis=0)
  why: 'trimesh''s arrays are float64 (vertices, normals, UVs) or their dtype is made float by the division
    after: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: normals = np.asarray(geom.vertex_normals, dtype=np.float64) if has_normals else None
  after: normals = np.asarray(geom.vertex_normals, dtype=None) if has_normals else None
  why: 'trimesh''s arrays are float64 (vertices, normals, UVs) or their dtype is made float by the division
    after: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: normals = np.asarray(geom.vertex_normals, dtype=np.float64) if has_normals else None
  after: normals = np.asarray(geom.vertex_normals, ) if has_normals else None
  why: 'trimesh''s arrays are float64 (vertices, normals, UVs) or their dtype is made float by the division
    after: the dtype changes nothing.'
- module: lighthouse.scene.mesh_files
  before: 'if faces.min() < 0 or faces.max() >= len(positions):'
  after: 'if faces.min() < 0 and faces.max() >= len(positions):'
  why: 'Unreachable with trimesh 4: the PLY and OFF header checks (mesh_headers.py) and trimesh''s OBJ
    and STL readers refuse a face naming a vertex out of range first (tests/scene/test_trimesh_formats.py,
    tests/hostile/test_mesh_headers.py); kept for a reader that would not.'
- module: lighthouse.scene.mesh_files
  before: 'if faces.min() < 0 or faces.max() >= len(positions):'
  after: 'if faces.min() < 0 or faces.max() > len(positions):'
  why: 'Unreachable with trimesh 4: the PLY and OFF header checks (mesh_headers.py) and trimesh''s OBJ
    and STL readers refuse a face naming a vertex out of range first (tests/scene/test_trimesh_formats.py,
    tests/hostile/test_mesh_headers.py); kept for a reader that would not.'
- module: lighthouse.scene.mesh_files
  before: k = int(faces.max() if faces.max() >= len(positions) else faces.min())
  after: k = None
  why: 'Unreachable with trimesh 4: the PLY and OFF header checks (mesh_headers.py) and trimesh''s OBJ
    and STL readers refuse a face naming a vertex out of range first (tests/scene/test_trimesh_formats.py,
    tests/hostile/test_mesh_headers.py); kept for a reader that would not.'
- module: lighthouse.scene.mesh_files
  before: k = int(faces.max() if faces.max() >= len(positions) else faces.min())
  after: k = int(None)
  why: 'Unreachable with trimesh 4: the PLY and OFF header checks (mesh_headers.py) and trimesh''s OBJ
    and STL readers refuse a face naming a vertex out of range first (tests/scene/test_trimesh_formats.py,
    tests/hostile/test_mesh_headers.py); kept for a reader that would not.'
- module: lighthouse.scene.mesh_files
  before: k = int(faces.max() if faces.max() >= len(positions) else faces.min())
  after: k = int(faces.max() if (faces.max() >= len(positions)) and False else faces.min())
  why: 'Unreachable with trimesh 4: the PLY and OFF header checks (mesh_headers.py) and trimesh''s OBJ
    and STL readers refuse a face naming a vertex out of range first (tests/scene/test_trimesh_formats.py,
    tests/hostile/test_mesh_headers.py); kept for a reader that would not.'
- module: lighthouse.scene.mesh_files
  before: k = int(faces.max() if faces.max() >= len(positions) else faces.min())
  after: k = int(faces.max() if (faces.max() >= len(positions)) or True else faces.min())
  why: 'Unreachable with trimesh 4: the PLY and OFF header checks (mesh_headers.py) and trimesh''s OBJ
    and STL readers refuse a face naming a vertex out of range first (tests/scene/test_trimesh_formats.py,
    tests/hostile/test_mesh_headers.py); kept for a reader that would not.'
- module: lighthouse.scene.mesh_files
  before: k = int(faces.max() if faces.max() >= len(positions) else faces.min())
  after: k = int(faces.max() if faces.max() > len(positions) else faces.min())
  why: 'Unreachable with trimesh 4: the PLY and OFF header checks (mesh_headers.py) and trimesh''s OBJ
    and STL readers refuse a face naming a vertex out of range first (tests/scene/test_trimesh_formats.py,
    tests/hostile/test_mesh_headers.py); kept for a reader that would not.'
- module: lighthouse.scene.mesh_files
  before: 'raise SceneError(f"mesh file {facts.shown}: a face names vertex {k}, and it has {len(positions)}")'
  after: raise SceneError(None)
  why: 'Unreachable with trimesh 4: the PLY and OFF header checks (mesh_headers.py) and trimesh''s OBJ
    and STL readers refuse a face naming a vertex out of range first (tests/scene/test_trimesh_formats.py,
    tests/hostile/test_mesh_headers.py); kept for a reader that would not.'
- module: lighthouse.scene.mesh_files
  before: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1,
    2)
  after: positions, uvs = positions[faces].reshape(-1, 3), None if (uvs is None) or True else uvs[faces].reshape(-1,
    2)
  why: 'trimesh''s face colours come as ColorVisuals, which hold no UVs (a file with both becomes TextureVisuals
    and drops the colours): uvs is None in this branch.'
- module: lighthouse.scene.mesh_files
  before: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1,
    2)
  after: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(None,
    2)
  why: 'trimesh''s face colours come as ColorVisuals, which hold no UVs (a file with both becomes TextureVisuals
    and drops the colours): uvs is None in this branch.'
- module: lighthouse.scene.mesh_files
  before: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1,
    2)
  after: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1,
    None)
  why: 'trimesh''s face colours come as ColorVisuals, which hold no UVs (a file with both becomes TextureVisuals
    and drops the colours): uvs is None in this branch.'
- module: lighthouse.scene.mesh_files
  before: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1,
    2)
  after: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(2)
  why: 'trimesh''s face colours come as ColorVisuals, which hold no UVs (a file with both becomes TextureVisuals
    and drops the colours): uvs is None in this branch.'
- module: lighthouse.scene.mesh_files
  before: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1,
    2)
  after: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1,
    )
  why: 'trimesh''s face colours come as ColorVisuals, which hold no UVs (a file with both becomes TextureVisuals
    and drops the colours): uvs is None in this branch.'
- module: lighthouse.scene.mesh_files
  before: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1,
    2)
  after: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(+1,
    2)
  why: 'trimesh''s face colours come as ColorVisuals, which hold no UVs (a file with both becomes TextureVisuals
    and drops the colours): uvs is None in this branch.'
- module: lighthouse.scene.mesh_files
  before: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1,
    2)
  after: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-2,
    2)
  why: 'trimesh''s face colours come as ColorVisuals, which hold no UVs (a file with both becomes TextureVisuals
    and drops the colours): uvs is None in this branch.'
- module: lighthouse.scene.mesh_files
  before: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1,
    2)
  after: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1,
    3)
  why: 'trimesh''s face colours come as ColorVisuals, which hold no UVs (a file with both becomes TextureVisuals
    and drops the colours): uvs is None in this branch.'
- module: lighthouse.scene.mesh_files
  before: faces = np.asarray(getattr(geom, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
  after: faces = np.asarray(getattr(geom, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-2, 3)
  why: NumPy reads any negative size in reshape as the one to infer, as -1.
- module: lighthouse.scene.mesh_files
  before: positions, uvs = positions[faces].reshape(-1, 3), None if uvs is None else uvs[faces].reshape(-1,
    2)
  after: positions, uvs = positions[faces].reshape(-2, 3), None if uvs is None else uvs[faces].reshape(-1,
    2)
  why: NumPy reads any negative size in reshape as the one to infer, as -1.
- module: lighthouse.scene.mesh_files
  before: faces = np.arange(faces.size).reshape(-1, 3)
  after: faces = np.arange(faces.size).reshape(-2, 3)
  why: NumPy reads any negative size in reshape as the one to infer, as -1.
- module: lighthouse.scene.mesh_files
  before: faces = np.asarray(getattr(geom, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
  after: faces = np.asarray(getattr(geom, "faces", np.zeros((0, 4))), dtype=np.int64).reshape(-1, 3)
  why: 'trimesh''s Trimesh always has these attributes (faces, visual and its kind; a SimpleMaterial''s
    name, diffuse and image): the getattr default is never used.'
- module: lighthouse.scene.mesh_files
  before: visual = getattr(geom, "visual", None)
  after: visual = getattr(geom, "visual", )
  why: 'trimesh''s Trimesh always has these attributes (faces, visual and its kind; a SimpleMaterial''s
    name, diffuse and image): the getattr default is never used.'
- module: lighthouse.scene.mesh_files
  before: kind = getattr(visual, "kind", None)
  after: kind = getattr(visual, "kind", )
  why: 'trimesh''s Trimesh always has these attributes (faces, visual and its kind; a SimpleMaterial''s
    name, diffuse and image): the getattr default is never used.'
- module: lighthouse.scene.mesh_files
  before: material = _material(visual, facts) if kind not in ("vertex", "face") else None
  after: material = _material(visual, facts) if (kind not in ("vertex", "face")) or True else None
  why: 'A part with vertex or face colours has ColorVisuals, which have no material: _material returns
    None for it either way.'
- module: lighthouse.scene.mesh_files
  before: name = getattr(m, "name", None)
  after: name = getattr(m, "name", )
  why: 'trimesh''s Trimesh always has these attributes (faces, visual and its kind; a SimpleMaterial''s
    name, diffuse and image): the getattr default is never used.'
- module: lighthouse.scene.mesh_files
  before: 'diffuse = getattr(m, "diffuse", None)  # SimpleMaterial (OBJ''s Kd, 8-bit)'
  after: 'diffuse = getattr(m, "diffuse", )  # SimpleMaterial (OBJ''s Kd, 8-bit)'
  why: 'trimesh''s Trimesh always has these attributes (faces, visual and its kind; a SimpleMaterial''s
    name, diffuse and image): the getattr default is never used.'
- module: lighthouse.scene.mesh_files
  before: image = getattr(m, "image", None)
  after: image = getattr(m, "image", )
  why: 'trimesh''s Trimesh always has these attributes (faces, visual and its kind; a SimpleMaterial''s
    name, diffuse and image): the getattr default is never used.'
- module: lighthouse.scene.mesh_files
  before: color = None if diffuse is None else tuple(srgb_to_linear(np.asarray(diffuse)[:3] / 255).tolist())
  after: color = None if (diffuse is None) and False else tuple(srgb_to_linear(np.asarray(diffuse)[:3]
    / 255).tolist())
  why: 'A SimpleMaterial''s diffuse is never None (trimesh gives its default grey): the colour is computed
    either way.'
- module: lighthouse.scene.mesh_files
  before: return FileMaterial(name, color, _rgba(im), "repeat")
  after: return FileMaterial(None, color, _rgba(im), "repeat")
  why: FileMaterial.name is for a reader of the part (the glTF's is named so too); no stage reads an OBJ
    material's name from it (parts.py matches by the part's name).
- module: lighthouse.scene.mesh_files
  before: return FileMaterial(name, color, None if image is None else _rgba(image), "repeat")
  after: return FileMaterial(None, color, None if image is None else _rgba(image), "repeat")
  why: FileMaterial.name is for a reader of the part (the glTF's is named so too); no stage reads an OBJ
    material's name from it (parts.py matches by the part's name).
- module: lighthouse.scene.mesh_checks
  before: several = names and len(pieces) > 1 and _beside(access, names[0], what) is None
  after: several = names and len(pieces) > 1 or _beside(access, names[0], what) is None
  why: 'Whether an mtllib line names several libraries: each change gives the same names unless a library''s
    name with a space is there and so are its words'' own files, a collision no exporter writes.'
- module: lighthouse.scene.mesh_checks
  before: several = names and len(pieces) > 1 and _beside(access, names[0], what) is None
  after: several = names or len(pieces) > 1 and _beside(access, names[0], what) is None
  why: 'Whether an mtllib line names several libraries: each change gives the same names unless a library''s
    name with a space is there and so are its words'' own files, a collision no exporter writes.'
- module: lighthouse.scene.mesh_checks
  before: several = names and len(pieces) > 1 and _beside(access, names[0], what) is None
  after: several = names and len(pieces) >= 1 and _beside(access, names[0], what) is None
  why: 'Whether an mtllib line names several libraries: each change gives the same names unless a library''s
    name with a space is there and so are its words'' own files, a collision no exporter writes.'

- module: lighthouse.scene.mesh_checks
  before: 'facts.files.append(access.path(name, what))  # watched: its arrival reloads the file'
  after: 'facts.files.append(access.path(name, None))  # watched: its arrival reloads the file'
  why: 'Reached only for a missing library inside the scene''s folders (one outside is refused by _beside
    a line above, in these words: tests/scene/test_mtl_partly_missing.py), where access.path raises nothing
    and its wording is unused.'


- module: lighthouse.maths
  before: return bool(np.linalg.det(m[:3, :3]) < 0)
  after: return bool(np.linalg.det(m[:3, :3]) <= 0)
  why: A determinant of exactly 0 is a singular matrix, which resolve refuses before anything is drawn
    (_check_matrices, _check_part_matrices).

- module: lighthouse.scene.gltf_read
  before: 'return np.zeros((count, n), DTYPES[comp])  # 3.6.2.3: an accessor without a view is zeros'
  after: 'return np.zeros((count, n), None)  # 3.6.2.3: an accessor without a view is zeros'
  why: 'Zeros as float64 instead of the component type: accessor() casts to float64 next, and zero normalized
    is zero.'

- module: lighthouse.scene.gltf_read
  before: 'return np.zeros((count, n), DTYPES[comp])  # 3.6.2.3: an accessor without a view is zeros'
  after: 'return np.zeros((count, n), )  # 3.6.2.3: an accessor without a view is zeros'
  why: The same float64 zeros as dtype None.

- module: lighthouse.scene.gltf_read
  before: out = values.astype(np.float64)
  after: out = values.astype(None)
  why: NumPy's astype(None) is float64.

- module: lighthouse.scene.gltf_read
  before: 'if comp != 5126 and (a.get("normalized", False) if normalized is None else normalized):'
  after: 'if comp != 5126 and (a.get("normalized", False) if (normalized is None) and False else normalized):'
  why: 'The callers that pass no normalized read POSITION, NORMAL and TANGENT (float, by check_shapes:
    never scaled) and the indices (vertex numbers, which no file marks normalized); for them the accessor''s
    flag decides nothing.'

- module: lighthouse.scene.gltf_read
  before: 'if comp != 5126 and (a.get("normalized", False) if normalized is None else normalized):'
  after: 'if comp != 5126 and (a.get(None, False) if normalized is None else normalized):'
  why: 'As the mutant above: the accessor''s own flag is read only for float attributes and indices, where
    it decides nothing.'

- module: lighthouse.scene.gltf_read
  before: return base64.b64decode(uri.split(",", 1)[1])
  after: return base64.b64decode(uri.split(",", )[1])
  why: 'A data URI''s payload is base64, which has no comma: the part after the first comma is the same
    however many splits.'

- module: lighthouse.scene.gltf_read
  before: return base64.b64decode(uri.split(",", 1)[1])
  after: return base64.b64decode(uri.split(",", 2)[1])
  why: 'As above: base64 has no comma to split at.'

- module: lighthouse.scene.gltf_read
  before: 'with open_image(io.BytesIO(data), what) as im:'
  after: 'with open_image(io.BytesIO(data), None) as im:'
  why: open_image's name goes into the SceneError it raises, which image() catches and replaces by its
    own warning naming what (tests/scene/test_gltf_read_edges.py).

- module: lighthouse.scene.gltf_read
  before: a = np.ascontiguousarray(np.asarray(im.convert("RGBA"), dtype=np.uint8))
  after: a = np.ascontiguousarray(np.asarray(im.convert("RGBA"), dtype=None))
  why: 'An RGBA image converts to an 8-bit array already: the dtype changes nothing.'

- module: lighthouse.scene.gltf_read
  before: a = np.ascontiguousarray(np.asarray(im.convert("RGBA"), dtype=np.uint8))
  after: a = np.ascontiguousarray(np.asarray(im.convert("RGBA"), ))
  why: 'As above: uint8 either way.'

- module: lighthouse.scene.gltf_read
  before: a.setflags(write=False)
  after: a.setflags(write=None)
  why: 'None is false: the array is made read-only all the same (tests/scene/test_gltf_read_edges.py asserts
    it).'

- module: lighthouse.scene.gltf_read
  before: modes = {s.get("wrapS", REPEAT), s.get("wrapT", REPEAT)}
  after: modes = {s.get("wrapS", None), s.get("wrapT", REPEAT)}
  why: The modes are asked only whether they hold CLAMP_TO_EDGE or MIRRORED_REPEAT; None in place of the
    default REPEAT is neither.

- module: lighthouse.scene.gltf_read
  before: modes = {s.get("wrapS", REPEAT), s.get("wrapT", REPEAT)}
  after: modes = {s.get("wrapS", ), s.get("wrapT", REPEAT)}
  why: 'As above: a missing wrapS read as None, neither clamp nor mirrored.'

- module: lighthouse.scene.gltf_read
  before: modes = {s.get("wrapS", REPEAT), s.get("wrapT", REPEAT)}
  after: modes = {s.get("wrapS", REPEAT), s.get("wrapT", None)}
  why: As above, for wrapT.

- module: lighthouse.scene.gltf_read
  before: modes = {s.get("wrapS", REPEAT), s.get("wrapT", REPEAT)}
  after: modes = {s.get("wrapS", REPEAT), s.get("wrapT", )}
  why: As above, for wrapT.

- module: lighthouse.exact.physical
  before: 'alpha = np.maximum(np.asarray(roughness, dtype=np.float64) ** 2, ALPHA_MIN)  # per point, with
    a map'
  after: 'alpha = np.maximum(np.asarray(roughness, dtype=None) ** 2, ALPHA_MIN)  # per point, with a map'
  why: 'Roughness arrives as a float (the material''s, validated) or float64 texels: asarray keeps float64,
    and the maximum with ALPHA_MIN is float64 either way.'

- module: lighthouse.exact.physical
  before: 'alpha = np.maximum(np.asarray(roughness, dtype=np.float64) ** 2, ALPHA_MIN)  # per point, with
    a map'
  after: 'alpha = np.maximum(np.asarray(roughness, ) ** 2, ALPHA_MIN)  # per point, with a map'
  why: As above.

- module: lighthouse.scene.mesh_files
  before: normals = np.asarray(geom.vertex_normals, dtype=np.float64) if has_normals else None
  after: normals = np.asarray(geom.vertex_normals, dtype=np.float64) if (has_normals) or True else None
  why: 'Where the file has no normals (has_normals false) the part''s normals are replaced in every mode
    (auto creases them, smooth and flat recompute, file refuses): trimesh''s computed ones in place of
    the stand-in are never drawn.'

- module: lighthouse.scene.mesh_files
  before: return FileMaterial(name, color, image, "repeat")
  after: return FileMaterial(None, color, image, "repeat")
  why: FileMaterial.name is not read past the reader (parts are matched by part name, materials by index
    or by trimesh).

- module: lighthouse.scene.mesh_files
  before: m.name, m.color, image, wrap, m.unused, m.metallic, m.roughness, m.emissive, *m.alpha,
  after: None, m.color, image, wrap, m.unused, m.metallic, m.roughness, m.emissive, *m.alpha,
  why: 'As above: FileMaterial.name is not read downstream.'

- module: lighthouse.scene.mesh_files
  before: unused = (*(first.material.unused if first.material else ()), said)
  after: unused = (*(first.material.unused if (first.material) or True else ()), said)
  why: A glTF part always has a FileMaterial (the spec's default one where the primitive names none).

- module: lighthouse.scene.mesh_files
  before: 'for p in gltf_read.primitives(f, world_matrices(doc, facts.shown)):'
  after: 'for p in gltf_read.primitives(f, world_matrices(doc, None)):'
  why: The name is for the errors of a document that check_nodes has not passed; this one has, so world_matrices
    raises none.

- module: lighthouse.scene.gltf_read
  before: children = {c for n in nodes for c in n.get("children", [])}
  after: children = {c for n in nodes for c in n.get(None, [])}
  why: 'Without scenes every node is a root or a root''s descendant: taking every node as a root reaches
    the same set, which is returned sorted (tests/scene/test_gltf_read_edges.py).'

- module: lighthouse.scene.gltf_read
  before: return idx.reshape(-1, 3)
  after: return idx.reshape(-2, 3)
  why: 'NumPy reads any negative size as the one unknown dimension: the same (m, 3).'

- module: lighthouse.scene.gltf_read
  before: f.skipped += prim.get("mode", TRIANGLES) not in (TRIANGLES, STRIP, FAN)
  after: f.skipped += prim.get("mode", None) not in (TRIANGLES, STRIP, FAN)
  why: 'Counted only for a primitive that draws no triangle; one without a mode is TRIANGLES, and check_shapes
    holds its count a positive multiple of 3 (count >= 1, count % 3 == 0): it always draws one.'

- module: lighthouse.scene.gltf_read
  before: f.skipped += prim.get("mode", TRIANGLES) not in (TRIANGLES, STRIP, FAN)
  after: f.skipped += prim.get(TRIANGLES) not in (TRIANGLES, STRIP, FAN)
  why: 'As above: the default is read only for a triangle list, which always draws a triangle.'

- module: lighthouse.scene.gltf_read
  before: f.skipped += prim.get("mode", TRIANGLES) not in (TRIANGLES, STRIP, FAN)
  after: f.skipped += prim.get("mode", ) not in (TRIANGLES, STRIP, FAN)
  why: As above.

- module: lighthouse.scene.gltf_read
  before: out.append(Primitive(name, i, key, worlds[i], *read[key], prim.get("material")))
  after: out.append(Primitive(name, None, key, worlds[i], *read[key], prim.get("material")))
  why: Primitive.node is not read past the reader (the part's matrix and name carry what the node gives).

- module: lighthouse.scene.mesh_files
  before: unique, k = part.name, tried.get(part.name, 2)
  after: unique, k = part.name, tried.get(None, 2)
  why: 'Where the numbering starts only: the loop steps past every name taken, so each part gets the same
    name (quadratically slower where many share one).'

- module: lighthouse.scene.mesh_checks
  before: want = item.get("byteLength", 0)
  after: want = item.get("byteLength", None)
  why: 'check_shapes requires every buffer''s byteLength (glTF 2.0 5.10): the default is never read.'

- module: lighthouse.scene.mesh_checks
  before: want = item.get("byteLength", 0)
  after: want = item.get("byteLength", )
  why: As above.

- module: lighthouse.scene.mesh_checks
  before: want = item.get("byteLength", 0)
  after: want = item.get("byteLength", 1)
  why: As above.

- module: lighthouse.scene.mesh_checks
  before: 'problem = None  # not an image Pillow knows: the reader warns of it and draws without'
  after: 'problem = ""  # not an image Pillow knows: the reader warns of it and draws without'
  why: 'Read as a truth value only: an empty string is no problem, as None is.'
