# The paper's labels that no claim of derivations/*.claims.yaml carries, each with why
# (secular verify derivations --tex PAPER.tex; docs/claims.md). Our own words: a definition the
# specs take as given names the spec and the entry that encodes it; prose says what it is.
# A label listed here that a claim also carries is `checked`, the reason kept as a remark.
paper: "the paper (--tex)"
labels:
  # Sections and appendices: headings of prose.
  sec:mathieu: {status: not_checkable, reason: "a section heading; its equations have labels of their own"}
  sec:duffing: {status: not_checkable, reason: "a subsection heading; its equations have labels of their own"}
  sec:autoparametric: {status: not_checkable, reason: "a section heading; its equations have labels of their own"}
  sec:well: {status: not_checkable, reason: "a subsection heading; its equations have labels of their own"}
  sec:heuristic: {status: not_checkable, reason: "a subsubsection heading: a heuristic argument in prose, its one equation eq:heuristicbase"}
  sec:wellcalc: {status: not_checkable, reason: "a subsubsection heading; its equations have labels of their own"}
  sec:conclusion: {status: not_checkable, reason: "the conclusion: prose that restates results checked under their own labels"}
  App:constanteN: {status: not_checkable, reason: "an appendix heading; its equations (eq:inegdim ... eq:valchibis) have labels of their own"}
  App:Measuring: {status: not_checkable, reason: "an appendix on measuring amplitude and phase from the signals: a method, which certify implements (numeric/envelope.h) rather than a statement"}

  # Figures: regenerated from computed data by `secular figures` / `secular paper`, each
  # panel's numbers against the paper's (docs/figures.md).
  fig:portraitmathieu: {status: checked, reason: "figure check of secular figures: three phase portraits of the parametric Duffing slow flow, their separatrices and centres against the caption's values"}
  fig:energtrans: {status: checked, reason: "figure check of secular figures: the trajectory R+(phi) for delta1 = 0.25, H = 1e-3/6, drawn from the derived invariant"}
  fig:PortraitPhaseTheo: {status: checked, reason: "figure check of secular figures: the (theta, chi) portraits of the dimer in a well, separatrix J = 1/8 - Kt, for Kt = 0.2 and the other case"}

  # Appendix on the constant N and initial conditions, and the measurement of chi and theta.
  eq:inegdim: {status: not_checkable, reason: "conditions (much less than 1) on the initial conditions for the analysis to apply: an assumption, not an identity"}
