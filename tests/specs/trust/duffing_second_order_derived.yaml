# The amplitude equations derived for tests/specs/textbook/duffing_second_order.yaml (Nayfeh
# 1981, sec. 6.2.1), stated by hand: certify --amplitude-equations must certify them.
amplitude_equations:
  - "diff(A,T1) = 3/2*I*A^2*conjugate(A)"
  - "diff(A,T2) = -15/16*I*A^3*conjugate(A)^2"
