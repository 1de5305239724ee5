// internal_resonance.cpp written in the generated code's own order (x, x', y, y') instead of
// design.md's (x, y, x', y'): right equations, wrong layout, and compare must say so.
extern "C" void secular_full_rhs(double, const double* s, double* ds, const double* p) {
    const double eps = p[0], a1 = p[1], a2 = p[2];
    const double x = s[0], y = s[2];
    ds[0] = s[1];
    ds[1] = -x + eps * a1 * x * y;
    ds[2] = s[3];
    ds[3] = -4 * y + eps * a2 * x * x;
}
