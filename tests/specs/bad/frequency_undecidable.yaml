# Frequencies sqrt(2) + sqrt(3) and sqrt(5 + 2*sqrt(6)): the second is the first written as a
# nested radical, so they are equal (1:1 internal resonance), but the engine cannot decide the
# independence of a nested radical from sqrt(2) and sqrt(3) exactly: it refuses rather than
# guess, naming the relation its numerical probe finds. Loads; refused by the engine at line 16.
name: two_oscillators
parameters: [beta]
equations:
  x: "-(5 + 2*sqrt(6))*x - eps*beta*x*y^2"
  y: "-(5 + 2*sqrt(6))*y - eps*beta*y*x^2"
expansion:
  x: "x0 + eps*x1"
  y: "y0 + eps*y1"
timescales: [T0, T1]
leading:
  x0: {oscillator: sqrt(2) + sqrt(3), amplitude: A}
  y0: {oscillator: sqrt(5 + 2*sqrt(6)), amplitude: B}
