(* Forced Duffing oscillator, primary resonance (forced_duffing) *)
(* Mathematica output of `secular analyze tests/specs/textbook/forced_duffing.yaml --format mathematica` (secular 0.1.0) *)
(* D is written D$ *)
realSymbols = {R, T1, a, alpha, k, mu, phi, sigma};

flow = {
  Dt[A, T1] == -A mu - 1/4 I k Exp[I T1 sigma] + 3/2 I A^2 alpha Conjugate[A]
};

realStates = {};

autonomous = {
  Dt[D$, T1] == -1/4 I k - D$ mu - I D$ sigma + 3/2 I D$^2 alpha Conjugate[D$]
};

polar = {
  Dt[R, T1] == -R mu - 1/4 k Sin[phi],
  Dt[phi, T1] == -1/4 k Cos[phi]/R - sigma + 3/2 R^2 alpha
};

invariants = {};

fixedPoints = {
  <|"R" -> 0.47628826714652667, "a" -> 0.95257653429305333, "phi" -> -1.879998882609722, "trace" -> -1.0, "determinant" -> 0.16681125895278381|>
};

frequencyResponse = {
  -1/4 k^2 + a^2 mu^2 + a^2 sigma^2 - 3/4 a^4 alpha sigma + 9/64 a^6 alpha^2 == 0
};

limitCycles = {};

tongues = {};
