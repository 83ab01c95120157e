in vec3 world_position;
in vec3 world_normal;
uniform int flat_normals;
void main() {
  // The ray from the eye (or the orthographic image plane) through this fragment.
  vec3 d = F.projection.x > 0.5 ? -F.back.xyz : normalize(world_position - F.eye.xyz);
  float t = F.projection.x > 0.5 ? dot(world_position - F.eye.xyz, d) : length(world_position - F.eye.xyz);
  vec3 n = flat_normals == 1 ? cross(dFdx(world_position), dFdy(world_position)) : world_normal;
  n = normalize(n);
  write_hit(n, d, world_position, t, aa_levels(n, d, world_position, true));
}
