# The parametrically forced Duffing oscillator (Mathieu-Duffing) at its principal parametric
# resonance, to third order, set up as OSCILATE's example examples/Duffing_parametric.py sets it
# up (bench/oscilate_inprocess.py derives both in one process):
#   x'' + x + delta x + gamma x^3 = F x cos(omega t),  omega = 2 + eps sigma,
# with delta, gamma and F of order eps and x of order one (OSCILATE's scale_parameters with
# scaling 1 for each). The example also has a damping and scales F at eps^Ne; here F is at eps,
# as in the paper's derivations/parametric_duffing.yaml, so that the resonance shows at T1.
name: mathieu_duffing_third_order
title: Parametrically forced Duffing oscillator, third order (OSCILATE's setup)
parameters: [delta, gamma, F, sigma]
equations:
  u: "-u - eps*delta*u - eps*gamma*u^3 + eps*F*u*cos((2 + eps*sigma)*t)"
expansion:
  u: "u0 + eps*u1 + eps^2*u2 + eps^3*u3"
timescales: [T0, T1, T2, T3]
leading:
  u0: {oscillator: 1, amplitude: A}
