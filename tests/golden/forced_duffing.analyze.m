(* Forced Duffing oscillator, primary resonance (forced_duffing) *)
(* Mathematica output of `secular analyze tests/specs/textbook/forced_duffing.yaml --format mathematica` (secular 0.1.0) *)
(* D is written D$ *)
realSymbols = {R, T1, a, alpha, k, mu, phi, sigma};

flow = {
  Dt[A, T1] == -mu A - 1/4 I k Exp[I T1 sigma] + 3/2 I Conjugate[A] alpha A^2
};

realStates = {};

autonomous = {
  Dt[D$, T1] == -I sigma D$ - 1/4 I k + 3/2 I D$^2 alpha Conjugate[D$] - mu D$
};

polar = {
  Dt[R, T1] == -1/4 k Sin[phi] - R mu,
  Dt[phi, T1] == -sigma + 3/2 R^2 alpha - 1/4 k Cos[phi]/R
};

invariants = {};

fixedPoints = {
  <|"R" -> 0.47628826714652667, "a" -> 0.95257653429305333, "phi" -> -1.879998882609722, "trace" -> -1.0, "determinant" -> 0.16681125895278384|>
};

frequencyResponse = {
  -3/4 a^4 sigma alpha - 1/4 k^2 + a^2 sigma^2 + 9/64 a^6 alpha^2 + a^2 mu^2 == 0
};

limitCycles = {};

tongues = {};
