in vec3 world_position;
in vec3 world_normal;
in vec3 curvature_diagonal, curvature_off_diagonal;
uniform int has_tensors;  // the mesh carries curvature tensors (a NaN component: none at a vertex)
void main() {
  // The ray from the eye (or the orthographic image plane) through this fragment.
  vec3 d = CS_ORTHOGRAPHIC == 1 ? -F.back : normalize(world_position - F.eye);
  float t = CS_ORTHOGRAPHIC == 1 ? dot(world_position - F.eye, d) : length(world_position - F.eye);
  vec3 n = CS_FLAT_NORMALS == 1 ? cross(dFdx(world_position), dFdy(world_position)) : world_normal;
  n = normalize(n);
  write_hit(n, d, world_position, t, aa_levels(n, d, world_position, true));
#if CS_ANALYSIS
  vec2 k = vec2(0.0);
  vec3 d1 = vec3(0.0);
  bool known = has_tensors == 1 && !any(isnan(curvature_diagonal)) && !any(isnan(curvature_off_diagonal));
  // The outward normal: the winding's (counter-clockwise from outside, GL's front faces).
  // A flat normal from the derivatives faces the viewer; an interpolated one is outward.
  vec3 outward = CS_FLAT_NORMALS == 1 ? (gl_FrontFacing ? facing(n, d) : -facing(n, d)) : n;
  if (known) curvature_from_tensor(curvature_diagonal, curvature_off_diagonal, outward, k, d1);
  write_analysis(outward, d, known, k, d1);
#endif
}
