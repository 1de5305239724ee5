(* forced_duffing: Forced Duffing oscillator, primary resonance *)
(* Mathematica output of `secular derive tests/specs/textbook/forced_duffing.yaml --format mathematica` (secular 0.1.0) *)
realSymbols = {T0, T1, alpha, k, mu, sigma};

amplitudeEquations = {
  Dt[A, T1] == -A mu - 1/4 I k Exp[I T1 sigma] + 3/2 I A^2 alpha Conjugate[A]
};

rotorRates = {};

corrections = {
  u1 -> 1/8 A^3 alpha Exp[3 I T0] + 1/8 alpha Conjugate[A]^3 Exp[-3 I T0]
};

leading = {
  u0 -> A Exp[I T0] + Conjugate[A] Exp[-I T0]
};
