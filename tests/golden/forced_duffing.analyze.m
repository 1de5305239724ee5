(* Forced Duffing oscillator, primary resonance (forced_duffing) *)
(* Mathematica output of `secular analyze tests/specs/textbook/forced_duffing.yaml --format mathematica` (secular 0.1.0) *)
(* D is written D$ *)
realSymbols = {R, T1, a, alpha, k, mu, phi, sigma};

timescale = T1;

notes = {};

flow = {
  Dt[A, T1] == -A mu - 1/4 I k Exp[I T1 sigma] + 3/2 I A^2 alpha Conjugate[A]
};

realStates = {};

realStatesPolar = {};

rotatingFrame = {
  <|"amplitude" -> "A", "new_amplitude" -> "D", "omega" -> sigma, "substitution" -> "A = D*exp(I*T1*sigma)"|>
};

autonomous = {
  Dt[D$, T1] == -1/4 I k - D$ mu - I D$ sigma + 3/2 I D$^2 alpha Conjugate[D$]
};

polar = {
  Dt[R, T1] == -R mu - 1/4 k Sin[phi],
  Dt[phi, T1] == -1/4 k Cos[phi]/R - sigma + 3/2 R^2 alpha
};

invariants = {};

invariantOrigins = {};

fixedPoints = {
  <|"values" -> <|"R" -> 0.47628826714652667, "a" -> 0.95257653429305333, "phi" -> -1.879998882609722|>, "conditions" -> {}, "jacobian" -> {{-0.5, 0.076074776665066207}, {1.0935127869447525, -0.5}}, "trace" -> -1.0, "determinant" -> 0.16681125895278381, "classification" -> "stable node", "order" -> 1, "type" -> "stable node", "stable" -> True, "eigenvalues" -> {-0.78842458467893506, -0.21157541532106494}, "at" -> <|"alpha" -> 1.0, "k" -> 1.0, "mu" -> 0.5, "sigma" -> 0.5|>|>
};

frequencyResponse = {
  <|"parameter" -> "sigma", "amplitude" -> "a", "coordinate" -> "u", "amplitude_scale" -> 2, "relation" -> -1/4 k^2 + a^2 mu^2 + a^2 sigma^2 - 3/4 a^4 alpha sigma + 9/64 a^6 alpha^2, "backbone" -> 3/8 a^2 alpha, "peak" -> <|"amplitude" -> 1/2 k/mu, "parameter" -> 3/32 alpha k^2/mu^2|>, "folds" -> {}, "at" -> <|"alpha" -> 1.0, "k" -> 1.0, "mu" -> 0.5|>, "order" -> 1|>
};

limitCycles = {};

unsolved = {};

tongues = {};
