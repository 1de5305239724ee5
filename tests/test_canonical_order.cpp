// symbolic/algebra/canonical_order.h: the print methods format as GiNaC's do, and order by structure.
#include "symbolic/algebra/canonical_order.h"
#include "symbolic/algebra/ginac_util.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace {

using GiNaC::ex;

std::vector<ex> corpus() {
    const GiNaC::symbol A("A"), x("x"), y("y"), delta1("delta1");
    const GiNaC::realsymbol T0("T0"), eps("eps");
    const ex bar = A.conjugate();
    return {
        x + y,
        -x - y,
        1 + x,
        -2 - 3 * x + GiNaC::numeric(5, 7) * y,
        3 * GiNaC::I * pow(A, 2) * bar - delta1 * A + bar / 2,
        -(GiNaC::numeric(1, 16) * A + GiNaC::numeric(1, 8) * pow(A, 3)) * exp(3 * GiNaC::I * T0),
        x / y,
        -x / (2 * y),
        x * pow(y, -2) * pow(1 + x, -1),
        pow(x + y, -3) + pow(x, GiNaC::numeric(1, 2)) + sqrt(eps) * (x - 1),
        GiNaC::numeric(3, 2) + GiNaC::I * x,
        (2 + 3 * GiNaC::I) * x + (1 - GiNaC::I) * y,
        GiNaC::Pi * x - GiNaC::Pi * y / 4,
        1.5 * x - 0.25 * y * y + 2.0,
        cos(2 * T0) * (1 - eps * delta1) - pow(sin(x), 2) * 3,
        pow(eps, GiNaC::numeric(3, 2)) * (A * exp(GiNaC::I * T0) + bar * exp(-GiNaC::I * T0)),
        -x,
        -GiNaC::numeric(1, 3) * x * y,
        GiNaC::numeric(-7, 3) * pow(x, -1),
        pow(x, -1) * pow(y, -1) * 5,
        x * y * delta1 - x * y - x + 1,
        pow(x * y + 1, 2) * (x - y) / (x + 2 * y),
        GiNaC::I * x - GiNaC::I * y,
        -GiNaC::I * x * y,
        2.5 * GiNaC::I * x,
    };
}

template <class Context>
std::string printed(const ex& e) {
    std::ostringstream os;
    e.print(Context(os));
    return os.str();
}

std::vector<std::string> all_contexts(const ex& e) {
    return {printed<GiNaC::print_dflt>(e),        printed<GiNaC::print_latex>(e),       printed<GiNaC::print_python>(e),
            printed<GiNaC::print_csrc_double>(e), printed<GiNaC::print_csrc_float>(e), printed<GiNaC::print_csrc_cl_N>(e)};
}

TEST(CanonicalOrder, FormatsAsGinacDoesWhenTakingItsOrder) {
    // Taking GiNaC's own order of the operands, the canonical print methods write exactly what
    // GiNaC's write, in every context: signs, coefficients, denominators, parentheses.
    for (const ex& e : corpus()) {
        std::vector<std::string> ginac;
        {
            const secular::GinacOrderForTesting guard;
            ginac = all_contexts(e);
        }
        const secular::StoredOrderForTesting stored;
        EXPECT_EQ(all_contexts(e), ginac);
    }
}

TEST(CanonicalOrder, OrdersByDegreeThenName) {
    const GiNaC::symbol A("A"), x("x"), y("y"), delta1("delta1"), b("b");
    EXPECT_EQ(secular::to_string(y + x), "x+y");
    EXPECT_EQ(secular::to_string(pow(x, 2) + x + 1), "1+x+x^2");
    EXPECT_EQ(secular::to_string(y * x * 3), "3*x*y");
    EXPECT_EQ(secular::to_string(3 * GiNaC::I * pow(A, 2) * A.conjugate() - delta1 * A + A.conjugate() / 2),
              "1/2*conjugate(A)-A*delta1+(3*I)*A^2*conjugate(A)");  // GiNaC writes (3*I) in a sum
    EXPECT_EQ(secular::to_string(x - y), "x-y");
    EXPECT_EQ(secular::to_string(y - x), "-x+y");
    EXPECT_EQ(secular::to_string(b * pow(x + 1, -1)), "b*(1+x)^(-1)");
}

TEST(CanonicalOrder, TheOrderIsTotalAndConsistent) {
    const std::vector<ex> base = corpus();  // one set of symbols (equal names compare equal)
    std::vector<ex> all = base;
    for (const ex& a : base) {
        for (std::size_t i = 0; i < a.nops(); ++i) all.push_back(a.op(i));
    }
    for (const ex& a : all) {
        EXPECT_EQ(secular::canonical_compare(a, a), 0);
        for (const ex& b : all) {
            const int ab = secular::canonical_compare(a, b);
            EXPECT_EQ(ab, -secular::canonical_compare(b, a)) << a << " " << b;
            if (ab == 0) {
                EXPECT_TRUE(a.is_equal(b)) << a << " " << b;
            }
        }
    }
}

}  // namespace
