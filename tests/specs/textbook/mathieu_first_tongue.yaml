# Mathieu equation at its first resonance, carried to fifth order:
#   u'' + (1 + eps delta1 - eps F cos 2t) u = 0.
# The order-1 and order-2 slow flows do not commute (the order-1 flow couples A to
# conj(A), the order-2 one rotates A), so the mixed derivatives decide the order-3 terms.
# Known answer (Abramowitz & Stegun 1964, 20.2.25, a = 1 + eps delta1, q = eps F/2): the
# characteristic values b1 = 1 - q - q^2/8 + q^3/64 - q^4/1536 - 11 q^5/36864 and
# a1 = 1 + q - q^2/8 - q^3/64 - q^4/1536 + 11 q^5/36864 bound the tongue, i.e.
#   delta1 = -/+ F/2 - eps F^2/32 +/- eps^2 F^3/512 - eps^3 F^4/24576 -/+ 11 eps^4 F^5/1179648.
name: mathieu_first_tongue
title: Mathieu equation, first tongue to fifth order
source: "Abramowitz & Stegun 1964, 20.2.25"
parameters: [delta1, F]
equations:
  u: "-(1 + eps*delta1 - eps*F*cos(2*t))*u"
expansion:
  u: "u0 + eps^1*u1 + eps^2*u2 + eps^3*u3 + eps^4*u4 + eps^5*u5"
timescales: [T0, T1, T2, T3, T4, T5]
leading:
  u0: {oscillator: 1, amplitude: A}
analysis:
  tongue: {parameter: delta1}
