# y^(-100) of a small coordinate (y = eps*Y1 + ...): derive spent minutes in GiNaC's series where
# y^(-10) was refused at once (issue 13's F_negative_power_slow). Refused at once, exit 2, line 7.
name: negative_power
parameters: [kappa3]
equations:
  x: "-eps^2*sin(x)*cos(y)"
  y: "-1/4*y + kappa3*y^(-100) - eps^2*cos(x)*sin(y)"
expansion:
  x: "X0 + eps^2*X2"
  y: "eps*Y1 + eps^2*Y2 + eps^3*Y3"
timescales: [T0, T2]
leading:
  X0: {rotor: A0, initial: {value: 0, rate: 1}}
  Y1: {oscillator: 1/2, amplitude: B}
