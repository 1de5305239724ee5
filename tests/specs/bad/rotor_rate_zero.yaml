# A rotor with initial rate 0: it must be a nonzero rational.
name: slider
equations:
  x: "-eps^2*sin(x)"
expansion:
  x: "X0 + eps^2*X2"
timescales: [T0, T2]
leading:
  X0: {rotor: A0, initial: {value: 0, rate: 0}}
