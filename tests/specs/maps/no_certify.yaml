# A spec without a certify section: `secular atlas` has no horizon and no initial state to integrate (tests/test_atlas.cpp).
name: no_certify
title: Forced Duffing oscillator, hardening, with hysteresis
source: "Nayfeh & Mook 1979, sec. 4.1.4"
parameters: [mu, alpha, k, sigma]
equations:
  u: "-u + eps*(-2*mu*diff(u,t) - alpha*u^3 + k*cos((1 + eps*sigma)*t))"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
