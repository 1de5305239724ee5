# The two pendula of tests/specs/textbook/coupled_pendula.yaml with a symbolic stiffness k:
# modes 1, shape (1, 1), and sqrt(1 + 2k), shape (1, -1) (the second mode's amplitude
# equation carries w = sqrt(1 + 2k) in its denominators; tests/test_normal_modes.cpp).
name: coupled_pendula_symbolic
parameters: [mu, k]
equations:
  u: "-sin(u) - k*(u - v) - 2*eps*mu*diff(u,t)"
  v: "-sin(v) - k*(v - u) - 2*eps*mu*diff(v,t)"
expansion:
  u: "sqrt(eps)*(u0 + eps*u1)"
  v: "sqrt(eps)*(v0 + eps*v1)"
timescales: [T0, T1]
leading: {modes: [A, B]}
certify:
  # k = 0.6: the second frequency sqrt(2.2) is irrational, and the generated code evaluates
  # sqrt(1 + 2*k) at run time (the parameter is taken positive).
  parameters: {mu: 0.1, k: 0.6}
  initial:
    u: {value: "2*sqrt(eps)*0.8", rate: 0}
    v: {value: "2*sqrt(eps)*0.2", rate: 0}
  eps: [0.1, 0.05, 0.025]
  horizon: 2
