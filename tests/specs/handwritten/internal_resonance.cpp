// Two coordinates (tests/specs/textbook/internal_resonance.yaml, Nayfeh & Mook 1979, sec. 6.5):
//   x'' = -x + eps a1 x y,  y'' = -4 y + eps a2 x^2.
// design.md's layout: the coordinates first, then their derivatives: y = (x, y, x', y');
// p = (eps, a1, a2).
extern "C" void secular_full_rhs(double, const double* s, double* ds, const double* p) {
    const double eps = p[0], a1 = p[1], a2 = p[2];
    const double x = s[0], y = s[1];
    ds[0] = s[2];
    ds[1] = s[3];
    ds[2] = -x + eps * a1 * x * y;
    ds[3] = -4 * y + eps * a2 * x * x;
}
