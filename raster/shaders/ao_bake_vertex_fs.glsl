// Baked AO, vertex storage: writes the point's sum (b = 1 marks a batch done).
flat in vec2 v_sum;
layout(location = 0) out vec4 o_sum;
void main() { o_sum = vec4(v_sum, 1.0, 0.0); }
