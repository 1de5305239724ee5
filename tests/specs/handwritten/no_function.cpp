// A file that compiles but defines neither secular_full_rhs nor secular_slow_rhs (a typo in the
// name): `secular compare --handwritten` exits 2 saying so.
extern "C" void secular_ful_rhs(double, const double* y, double* dydt, const double*) {
    dydt[0] = y[1];
    dydt[1] = -y[0];
}
