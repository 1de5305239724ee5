(* parametric_duffing: Parametrically forced Duffing oscillator *)
(* Mathematica output of `secular derive derivations/parametric_duffing.yaml --format mathematica` (secular 0.1.0) *)
realSymbols = {T0, T1, delta1};

amplitudeEquations = {
  Dt[A, T1] == -1/4 I Conjugate[A] + 1/2 I A delta1 - 3/2 I A^2 Conjugate[A]
};

rotorRates = {};

corrections = {
  u1 -> -1/16 (A + 2 A^3) Exp[3 I T0] - 1/16 (Conjugate[A] + 2 Conjugate[A]^3) Exp[-3 I T0]
};

leading = {
  u0 -> A Exp[I T0] + Conjugate[A] Exp[-I T0]
};
