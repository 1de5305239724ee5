(* Parametrically forced Duffing oscillator (parametric_duffing) *)
(* Mathematica output of `secular analyze derivations/parametric_duffing.yaml --format mathematica` (secular 0.1.0) *)
realSymbols = {R, T1, a, delta1, eps, phi};

flow = {
  Dt[A, T1] == -1/4 I Conjugate[A] + 1/2 I A delta1 - 3/2 I Conjugate[A] A^2
};

realStates = {};

autonomous = {
  Dt[A, T1] == 1/2 I delta1 A - 3/2 I Conjugate[A] A^2 - 1/4 I Conjugate[A]
};

polar = {
  Dt[R, T1] == -1/4 Sin[2 phi] R,
  Dt[phi, T1] == -1/4 Cos[2 phi] + 1/2 delta1 - 3/2 R^2
};

invariants = {
  H -> -Conjugate[A] delta1 A + 1/4 Conjugate[A]^2 + 1/4 A^2 + 3/2 Conjugate[A]^2 A^2
};

fixedPoints = {
  <|"x" -> 1/12 Sqrt[48 delta1 - 24], "y" -> 0, "trace" -> 0, "determinant" -> -1/2 delta1 + 1/4|>,
  <|"x" -> -1/12 Sqrt[48 delta1 - 24], "y" -> 0, "trace" -> 0, "determinant" -> -1/2 delta1 + 1/4|>,
  <|"x" -> 0, "y" -> 0, "trace" -> 0, "determinant" -> 1/16 (2 delta1 - 1) (2 delta1 + 1)|>,
  <|"x" -> 0, "y" -> 1/12 Sqrt[48 delta1 + 24], "trace" -> 0, "determinant" -> 1/2 delta1 + 1/4|>,
  <|"x" -> 0, "y" -> -1/12 Sqrt[48 delta1 + 24], "trace" -> 0, "determinant" -> 1/2 delta1 + 1/4|>
};

frequencyResponse = {
  -8/3 eps a^2 delta1 + a^4 - 4/9 eps^2 + 16/9 eps^2 delta1^2 == 0
};

limitCycles = {};

tongues = {
  -1/2 < delta1 < 1/2
};
