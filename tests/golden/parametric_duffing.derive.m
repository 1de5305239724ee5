(* parametric_duffing: Parametrically forced Duffing oscillator *)
(* Mathematica output of `secular derive derivations/parametric_duffing.yaml --format mathematica` (secular 0.1.0) *)
realSymbols = {T0, T1, delta1};

amplitudeEquations = {
  Dt[A, T1] == -3/2 I A^2 Conjugate[A] + 1/2 I A delta1 - 1/4 I Conjugate[A]
};

rotorRates = {};

corrections = {
  u1 -> -1/16 Exp[-3 I T0] (2 Conjugate[A]^3 + Conjugate[A]) - 1/16 (2 A^3 + A) Exp[3 I T0]
};

leading = {
  u0 -> Exp[I T0] A + Conjugate[A] Exp[-I T0]
};
