// Shadow pass, fragment stage: depth only; the depth test and glPolygonOffset
// do all the work.
void main() {}
