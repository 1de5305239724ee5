# The same surrogate written as a YAML escape: yaml-cpp refuses it itself ("invalid unicode"),
# exit 2 at the title (line 4); the title never reaches the JSON writer.
name: duffing
title: "Free Duffing oscillator \uD800 first order"
equations:
  u: "-u - eps*u^3"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
