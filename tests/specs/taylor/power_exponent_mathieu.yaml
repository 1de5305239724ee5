# The damped Mathieu equation (Nayfeh & Mook 1979, sec. 5.4.2) with 2^(eps u) - 1 added, a power
# whose exponent is the state: the expansion has it (2^(eps u) = 1 + eps u log 2 + ...), the
# generated Taylor recurrences do not (docs/taylor.md), so `floquet --method taylor` is refused
# with that said and `--method auto` charts it by rk4 (tests/test_floquet_taylor.cpp). Not a
# textbook system: no answer is claimed.
name: power_exponent_mathieu
title: A damped Mathieu equation with a power of variable exponent
parameters: [mu, delta1, F]
equations:
  u: "-2*eps*mu*diff(u,t) - (1 + eps*delta1 - eps*F*cos(2*t))*u - 2^(eps*u) + 1"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
