// One triangle that covers the viewport (vertices at (-1,-1), (3,-1), (-1,3)),
// drawn with no vertex buffer: cheaper than a quad and without its diagonal seam.
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
