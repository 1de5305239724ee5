(* Parametrically forced Duffing oscillator (parametric_duffing) *)
(* Mathematica output of `secular analyze derivations/parametric_duffing.yaml --format mathematica` (secular 0.1.0) *)
realSymbols = {R, T1, a, delta1, eps, phi};

flow = {
  Dt[A, T1] == -1/4 I Conjugate[A] + 1/2 I A delta1 - 3/2 I A^2 Conjugate[A]
};

realStates = {};

autonomous = {
  Dt[A, T1] == -1/4 I Conjugate[A] + 1/2 I A delta1 - 3/2 I A^2 Conjugate[A]
};

polar = {
  Dt[R, T1] == -1/4 R Sin[2 phi],
  Dt[phi, T1] == 1/2 delta1 - 1/4 Cos[2 phi] - 3/2 R^2
};

invariants = {
  H -> 1/4 A^2 + 1/4 Conjugate[A]^2 - A delta1 Conjugate[A] + 3/2 A^2 Conjugate[A]^2
};

fixedPoints = {
  <|"x" -> 0, "y" -> 0, "trace" -> 0, "determinant" -> 1/16 (-1 + 2 delta1) (1 + 2 delta1)|>,
  <|"x" -> 1/12 Sqrt[-24 + 48 delta1], "y" -> 0, "trace" -> 0, "determinant" -> 1/4 - 1/2 delta1|>,
  <|"x" -> -1/12 Sqrt[-24 + 48 delta1], "y" -> 0, "trace" -> 0, "determinant" -> 1/4 - 1/2 delta1|>,
  <|"x" -> 0, "y" -> 1/12 Sqrt[24 + 48 delta1], "trace" -> 0, "determinant" -> 1/4 + 1/2 delta1|>,
  <|"x" -> 0, "y" -> -1/12 Sqrt[24 + 48 delta1], "trace" -> 0, "determinant" -> 1/4 + 1/2 delta1|>
};

frequencyResponse = {
  -4/9 eps^2 - 8/3 a^2 delta1 eps + a^4 + 16/9 delta1^2 eps^2 == 0
};

limitCycles = {};

tongues = {
  -1/2 < delta1 < 1/2
};
