// Per-pixel noise of the screen-space AO kernels (ssao_fs, gtao_fs):
// interleaved gradient noise (Jimenez 2014), a cheap pattern whose 3×3
// neighbourhoods are close to uniform, so a small blur averages the
// rotations and offsets it drives into a smooth estimate.
float duo_ao_noise(vec2 pixel) { return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715)))); }
