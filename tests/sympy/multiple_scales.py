#!/usr/bin/python3
"""An independent implementation of the method of multiple scales, in SymPy.

It shares no code and no algorithm with the C++ engine (symbolic/): it composes d/dt as
one operator on truncated power series, where the engine reduces derivative placeholders
("jets"). For one coordinate

    u'' + w^2 u = f(u, u', t, eps)        (f polynomial in u and u', cos(n t) allowed; sinh,
                                            log, quotients... replaced by SymPy's Taylor series)

with the expansion and the time scales

    u   = mu^a * (u_0 + mu^d u_1 + mu^(2d) u_2 + ... + mu^(Nd) u_N),   eps = mu^d,
    dA/dt = sum_k eps^k g_k(A, Abar)   (g_k = dA/dT_k),

and the leading solution u_0 = A exp(i w T0) + c.c., every u_j a function of A, Abar and
E = exp(i w T0), the time derivative of such a function is

    d/dt F = D_0 F + sum_k mu^(d k) (g_k dF/dA + conj(g_k) dF/dAbar),   D_0 = i w E d/dE,

and u'' is that operator applied twice: the slow derivatives compose in the order the
chain rule gives them (D_j D_k A = D_j g_k, not D_k g_j), as the reconstituted flow
requires once g_1 and g_2 do not commute (Krylov-Bogoliubov-Mitropolsky; Nayfeh,
Introduction to Perturbation Techniques, 1981, ch. 5-6). Order by order:

  1. substitute the expansion (u_j, j >= n, set to zero while order n is processed: the
     unknown u_n only enters through D_0^2 u_n + w^2 u_n), with g_n an unknown symbol,
  2. collect the coefficient of mu^(a + n d): D_0^2 u_n + w^2 u_n = R_n,
  3. remove the secular terms: the coefficient of exp(i w T_0) in R_n vanishes; it holds
     g_n linearly,
  4. solve for the particular solution, homogeneous part zero:
     u_n = sum_{m != +-1} R_{n,m} exp(i m w T_0) / (w^2 - m^2 w^2).

Output: JSON with the amplitude equations dA/dT_k = rhs and the corrections u_n (fast
harmonics written exp(k*I*T0)), expressions in A, Abar, the parameters, '^' for powers
(GiNaC's parser syntax).

With --hard, a forcing of order one (cos(n t), n a multiple of w other than +-w) joins the
leading solution with its particular solution: u_0 = A E + c.c. + sum_m F_m E^m / (w^2 - m^2 w^2),
F_m the harmonics of the order-one residual (hard forcing; no detuning).

Usage:
  multiple_scales.py --rhs "-u - eps*u^3" [--omega 1] [--a 0] [--d 1] --orders 2
                     [--timescales 0,1,2] [--parameters mu,alpha] [--hard]
(--rhs is f + (-w^2 u), i.e. the whole right-hand side of u'' = rhs; `ud` or diff(u,t)
stands for u'; eps and t may appear.)
"""

import argparse
import json
import sys
import time

import sympy as sp


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--rhs", required=True, help="right-hand side of u'' = rhs")
    p.add_argument("--omega", default="1", help="the leading frequency w (rational)")
    p.add_argument("--a", type=int, default=0, help="u = mu^a (u0 + ...)")
    p.add_argument("--d", type=int, default=1, help="eps = mu^d")
    p.add_argument("--orders", type=int, required=True, help="N: corrections u_1..u_N")
    p.add_argument("--timescales", default=None, help="k of each T_k, default 0..N")
    p.add_argument("--parameters", default="", help="comma-separated real parameters")
    p.add_argument("--hard", action="store_true", help="an order-one forcing joins u_0")
    return p.parse_args(argv)


class MultipleScales:
    def __init__(self, args):
        self.w = sp.Rational(args.omega)
        self.a = args.a
        self.d = args.d
        self.N = args.orders
        ks = range(self.N + 1) if args.timescales is None else [int(k) for k in args.timescales.split(",")]
        self.ks = sorted(ks)
        if self.ks[0] != 0:
            raise SystemExit("the time scales must start with T0")
        self.mu = sp.Symbol("mu", positive=True)
        self.E = sp.Symbol("E")  # exp(i w T0)
        self.T = {k: sp.Symbol("T%d" % k, real=True) for k in self.ks if k > 0}
        self.A, self.Abar = sp.symbols("A Abar")
        self.g, self.gbar = sp.symbols("g gbar")  # the unknown g_n and its conjugate
        self.params = {n: sp.Symbol(n, real=True) for n in args.parameters.split(",") if n}
        self.u, self.ud, self.t, self.eps = sp.symbols("u ud t eps")
        local = dict(self.params)
        local.update({"u": self.u, "ud": self.ud, "t": self.t, "eps": self.eps})
        text = args.rhs.replace("diff(u,t)", "ud").replace("^", "**")
        self.rhs = sp.sympify(text, locals=local)
        if not self.rhs.is_polynomial(self.u, self.ud):
            # sinh, log, 1/(1 + u), ...: SymPy's own Taylor series in u and u', to the degree that
            # still reaches mu^(a + N d) (a term of degree k starts at mu^(a k)).
            if self.a == 0:
                raise SystemExit("a right-hand side that is not a polynomial needs a small coordinate (--a > 0)")
            s = sp.Symbol("s")
            degree = 1 + (self.N * self.d) // self.a
            scaled = self.rhs.subs({self.u: s * self.u, self.ud: s * self.ud}, simultaneous=True)
            self.rhs = sp.expand(sp.series(scaled, s, 0, degree + 1).removeO().subs(s, 1))
        self.equations = {}   # k -> rhs of dA/dT_k (in A, Abar)
        self.conjugates = {}  # k -> its conjugate, the rhs of dAbar/dT_k
        self.corrections = {}  # n -> u_n (in E, A, Abar)
        self.hard = args.hard
        self.forced = 0        # the forced part of u_0 (--hard)

    def D0(self, f):
        """d/dT0 of a Laurent polynomial in E = exp(i w T0)."""
        return sp.expand(sp.I * self.w * self.E * sp.diff(f, self.E))

    def flow(self, k, n):
        """g_k and its conjugate while order n is solved (g_n unknown)."""
        if k in self.equations:
            return self.equations[k], self.conjugates[k]
        return (self.g, self.gbar) if k == n else (0, 0)

    # Truncated power series in mu are dicts {power: coefficient}, powers <= top.
    def Dt(self, series, top, n):
        """d/dt = D_0 + sum_k mu^(d k) (g_k d/dA + conj(g_k) d/dAbar), truncated at mu^top."""
        out = {}
        for p, c in series.items():
            out[p] = out.get(p, 0) + self.D0(c)
            for k in self.T:
                if p + self.d * k <= top:
                    g, gbar = self.flow(k, n)
                    slow = sp.expand(g * sp.diff(c, self.A) + gbar * sp.diff(c, self.Abar))
                    out[p + self.d * k] = out.get(p + self.d * k, 0) + slow
        return out

    def times(self, s1, s2, top):
        out = {}
        for p1, c1 in s1.items():
            for p2, c2 in s2.items():
                if p1 + p2 <= top:
                    out[p1 + p2] = out.get(p1 + p2, 0) + sp.expand(c1 * c2)
        return out

    def power(self, series, n, top, cache):
        if n not in cache:
            cache[n] = {0: sp.Integer(1)} if n == 0 else self.times(self.power(series, n - 1, top, cache), series, top)
        return cache[n]

    # Explicit forcing cos(n t), sin(n t): harmonics of E (n a multiple of w).
    def fast_forcing(self, f):
        def harmonic(arg):
            n = sp.simplify(arg / self.t)
            if n.has(self.t) or not n.is_Rational or not (n / self.w).is_integer:
                raise SystemExit("forcing %s: only cos(n*t), sin(n*t) with n a multiple of w" % arg)
            return self.E ** int(n / self.w)
        f = f.replace(sp.cos, lambda x: (harmonic(x) + 1 / harmonic(x)) / 2 if x.has(self.t) else sp.cos(x))
        f = f.replace(sp.sin, lambda x: (harmonic(x) - 1 / harmonic(x)) / (2 * sp.I) if x.has(self.t) else sp.sin(x))
        if f.has(self.t):
            raise SystemExit("the time t appears outside cos/sin")
        return f

    def conjugate(self, f):
        """A <-> Abar, g <-> gbar, E -> 1/E, I -> -I (parameters are real)."""
        f = f.xreplace({self.A: self.Abar, self.Abar: self.A, self.g: self.gbar, self.gbar: self.g})
        return sp.expand(f.subs(self.E, 1 / self.E).subs(sp.I, -sp.I))

    def solution(self, upto):
        """u = mu^a sum_{j<upto} mu^(d j) u_j, u_0 the leading solution, as a series in mu."""
        u = {self.a: self.A * self.E + self.Abar / self.E + self.forced}
        for j in range(1, upto):
            u[self.a + self.d * j] = self.corrections[j]
        return u

    def residual_at(self, n):
        """R_n: minus the coefficient of mu^(a + n d) in u'' - rhs, with u_n, u_(n+1)... = 0."""
        top = self.a + self.d * n
        u = self.solution(n)
        ud = self.Dt(u, top, n)
        udd = self.Dt(ud, top, n)
        f = self.fast_forcing(self.rhs)
        try:
            poly = sp.Poly(sp.expand(f), self.u, self.ud, self.eps)
        except sp.PolynomialError:
            raise SystemExit("the right-hand side must be a polynomial in u, u' and eps: %s" % self.rhs)
        cache_u, cache_ud = {}, {}
        rhs = {}
        for (i, j, k), c in poly.terms():
            shift = self.d * k
            if shift > top:
                continue
            # (the powers are cached truncated at mu^top, whatever the shift)
            term = self.times(self.power(u, i, top, cache_u), self.power(ud, j, top, cache_ud), top - shift)
            for p, value in term.items():
                rhs[p + shift] = rhs.get(p + shift, 0) + c * value
        # Between two orders of the expansion nothing may be left over (an inconsistent
        # expansion); the leading order is checked by check_order_one.
        for p in range(max(0, top - self.d + 1), top):
            left = sp.expand(rhs.get(p, 0) - udd.get(p, 0))
            if n > 0 and left != 0:
                raise SystemExit("terms at mu^%d, between two orders of the expansion: %s" % (p, left))
        # The unknown u_n enters only through D0^2 u_n + w^2 u_n, the left-hand side.
        return sp.expand(rhs.get(top, 0) - udd.get(top, 0))

    def harmonics(self, f):
        """f = sum_m c_m E^m as {m: c_m}."""
        f = sp.expand(f)
        out = {}
        for term in sp.Add.make_args(f):
            c, m = term.as_coeff_exponent(self.E)
            if c.has(self.E) or not m.is_integer:
                raise SystemExit("not a Laurent polynomial in E: %s" % term)
            out[int(m)] = out.get(int(m), 0) + c
        return {m: sp.expand(c) for m, c in out.items() if sp.expand(c) != 0}

    def check_order_one(self):
        r0 = self.residual_at(0)
        if r0 != 0 and self.hard:
            h = self.harmonics(r0)
            if any(abs(m) <= 1 for m in h):
                raise SystemExit("the order-one forcing %s is resonant or constant" % r0)
            self.forced = sp.expand(sum(c * self.E ** m / (self.w ** 2 - (m * self.w) ** 2) for m, c in h.items()))
            r0 = self.residual_at(0)
        if r0 != 0:
            raise SystemExit("u0 = A exp(i w T0) + c.c. does not solve the order-one equation: %s" % r0)

    def solve_order(self, n):
        R = self.residual_at(n)
        h = self.harmonics(R)
        secular = h.get(1, 0)
        if n in self.T:
            sol = sp.solve(sp.Eq(secular, 0), self.g, dict=True)
            if len(sol) != 1:
                raise SystemExit("cannot solve the secular condition at order %d: %s" % (n, secular))
            self.equations[n] = sp.expand(sol[0][self.g])
            if self.equations[n].has(self.g, self.gbar):
                raise SystemExit("the unknown left in dA/dT%d = %s" % (n, self.equations[n]))
            self.conjugates[n] = self.conjugate(self.equations[n])
            h = self.harmonics(sp.expand(R.xreplace({self.g: self.equations[n], self.gbar: self.conjugates[n]})))
            # The condition from exp(-i w T0) must be the conjugate one.
            if sp.expand(h.get(1, 0)) != 0 or sp.expand(h.get(-1, 0)) != 0:
                raise SystemExit("secular terms remain at order %d: %s" % (n, h))
        elif secular != 0 or R.has(self.g, self.gbar):
            raise SystemExit("secular terms at order %d but no time scale T%d" % (n, n))
        u = 0
        for m, c in h.items():
            if abs(m) == 1:
                continue
            u += c * self.E ** m / (self.w ** 2 - (m * self.w) ** 2)
        self.corrections[n] = sp.expand(u)
        if sp.expand(self.conjugate(self.corrections[n]) - self.corrections[n]) != 0:
            raise SystemExit("the correction u%d is not real" % n)

    def run(self):
        self.check_order_one()
        for n in range(1, self.N + 1):
            self.solve_order(n)


def plain(f, ms):
    """To GiNaC syntax: A(T1, ...) -> A, E^m -> exp(m*I*w*T0), ** -> ^."""
    T0 = sp.Symbol("T0", real=True)
    A, Ab = sp.Symbol("A"), sp.Symbol("Abar")
    f = f.subs({ms.A: A, ms.Abar: Ab})
    f = sp.expand(f)
    terms = []
    for m, c in sorted(ms.harmonics(f).items()):
        terms.append(c * (sp.exp(sp.I * m * ms.w * T0) if m != 0 else 1))
    text = str(sp.Add(*terms)) if terms else "0"
    return text.replace("**", "^")


def main(argv):
    start = time.time()
    ms = MultipleScales(parse_args(argv))
    ms.run()
    out = {
        "amplitude_equations": [
            {"amplitude": "A", "timescale": "T%d" % k, "rhs": plain(ms.equations[k], ms)}
            for k in sorted(ms.equations)
        ],
        "corrections": {"u%d" % n: plain(ms.corrections[n], ms) for n in sorted(ms.corrections)},
        "seconds": round(time.time() - start, 3),
    }
    json.dump(out, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main(sys.argv[1:])
