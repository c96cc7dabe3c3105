// Wireframe outline, vertex stage: the object as it is (drawn as lines, back faces only).
layout(location = POSITION_LOC) in vec3 a_position;
uniform mat4 u_mvp;

void main() {
    gl_Position = u_mvp * vec4(a_position, 1.0);
}
