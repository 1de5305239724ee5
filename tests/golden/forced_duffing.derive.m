(* forced_duffing: Forced Duffing oscillator, primary resonance *)
(* Mathematica output of `secular derive tests/specs/textbook/forced_duffing.yaml --format mathematica` (secular 0.1.0) *)
realSymbols = {T0, T1, alpha, k, mu, sigma};

amplitudeEquations = {
  Dt[A, T1] == 3/2 I A^2 Conjugate[A] alpha - A mu - 1/4 I k Exp[I T1 sigma]
};

rotorRates = {};

corrections = {
  u1 -> 1/8 Exp[3 I T0] A^3 alpha + 1/8 Exp[-3 I T0] Conjugate[A]^3 alpha
};

leading = {
  u0 -> Exp[-I T0] Conjugate[A] + A Exp[I T0]
};
