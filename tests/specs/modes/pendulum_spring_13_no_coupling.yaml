# The amplitude equations of tests/specs/textbook/pendulum_spring_13.yaml without the resonant
# coupling of its 1:3 internal resonance (conj(A)^2*B and A^3 left out): certified against the
# full equations, they fail (the error stays at 5e-3 as eps falls, order 0.04), where the
# derived ones certify at order 1 (tests/test_normal_modes.cpp).
amplitude_equations:
  - "diff(A,T1) = -mu*A - I/8*(A^2*conjugate(A) + 2*A*B*conjugate(B))"
  - "diff(B,T1) = -mu*B - I/72*(6*A*conjugate(A)*B + 3*B^2*conjugate(B))"
