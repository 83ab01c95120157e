// Triangle meshes: world-space position and normal to the fragment, which shades per pixel.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 tensor_diagonal;  // the curvature tensor (core::CurvatureTensor)
layout(location = 3) in vec3 tensor_off_diagonal;
uniform mat4 view_projection;
out vec3 world_position;
out vec3 world_normal;
out vec3 curvature_diagonal, curvature_off_diagonal;
void main() {
  world_position = position;
  world_normal = normal;
  curvature_diagonal = tensor_diagonal;
  curvature_off_diagonal = tensor_off_diagonal;
  gl_Position = view_projection * vec4(position, 1.0);
}
