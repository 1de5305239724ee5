# The `tex:` map names `K`, which the spec does not declare (its parameter is Kt).
name: duffing
parameters: [Kt]
equations:
  u: "-u - Kt*u^3"
expansion:
  u: "eps*u1"
timescales: [T0, T2]
leading:
  u1: {oscillator: 1, amplitude: A}
tex:
  K: '\widetilde{K}'
