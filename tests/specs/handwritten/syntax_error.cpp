// A file the compiler refuses (a missing semicolon): `secular compare --handwritten` exits 2
// with the compiler's message, naming this file.
extern "C" void secular_full_rhs(double, const double* y, double* dydt, const double*) {
    dydt[0] = y[1]
    dydt[1] = -y[0];
}
