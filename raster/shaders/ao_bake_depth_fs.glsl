// Baked AO, depth maps: depth only, no colour.
void main() {}
