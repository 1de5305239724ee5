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

  # Equations of motion and their rescalings: the specs encode them.
  eq:pendulum: {status: input, reason: "parametric_duffing.yaml equations.u: u'' = -(1 + eps*delta1 - eps*cos(2*t))*u + u^3, the printed equation with delta = eps*delta1 (eq:devechmul)"}
  eq:mathieu: {status: input, reason: "the linear Mathieu equation the section recalls: parametric_duffing.yaml without its u^3 term and n = 1 (the Floquet chart floquet_mathieu of secular figures integrates it)"}
  eq:potper: {status: input, reason: "the external potential of the dimer: dimer_well.yaml and dimer_sliding.yaml equations carry -dU_ext/dx in the rescaled units of eq:modes (the sin x cos y and cos x sin y terms)"}
  eq:motiondim: {status: input, reason: "the dimensional equations of motion; defined twice in the source (lines 228 and 238). The specs start from their rescaled form eq:eqmvyanhaadim / eq:FuscoExact"}
  eq:modes: {status: input, reason: "the normal modes x = (x1 + x2)/2 - pi, y = (x2 - x1)/2 - pi and the units: the coordinates x, y of dimer_well.yaml and dimer_sliding.yaml"}
  eq:eqmvyanhaadim: {status: input, reason: "the rescaled dimer equations with K2, K3, K4: dimer_sliding.yaml equations after eq:devpara (K2 = 1/4 - eta*eps^2, K3 = kappa3, K4 = kappa4) and time rescaled; defined twice in the source (lines 507 and 515)"}
  eq:devpara: {status: input, reason: "the parameter map K2/V0^2 = 1/4 - eta*eps^2, K3/V0^2 = kappa3, K4/V0^2 = kappa4: dimer_sliding.yaml equations.y"}

  # Expansions and time scales: the specs' expansion, timescales and leading entries.
  eq:devechmul: {status: input, reason: "parametric_duffing.yaml expansion u = sqrt(eps)*(u0 + eps*u1), timescales [T0, T1], and the parameter map delta = eps*delta1"}
  eq:solu0pendulum: {status: input, reason: "parametric_duffing.yaml leading u0: {oscillator: 1, amplitude: A}, i.e. u0 = A exp(I T0) + c.c."}
  eq:defechmul: {status: input, reason: "dimer_well.yaml expansion x = eps*X1 + eps^3*X3, y = eps*Y1 + eps^3*Y3 and timescales [T0, T2]"}
  eq:echellesXY: {status: input, reason: "dimer_sliding.yaml expansion x = X0 + eps*X1 + eps^2*X2, y = eps*Y1 + eps^2*Y2 + eps^3*Y3"}
  eq:echellesT: {status: input, reason: "dimer_sliding.yaml timescales [T0, T1, T2]: d/dtau = D0 + eps D1 + eps^2 D2, the engine's chain rule (docs/higher-orders.md)"}
  eq:eqmvyanhaadimX: {status: input, reason: "the x equation order by order: what the engine builds from dimer_sliding.yaml (secular derive prints each order's equation and its self-checks)"}
  eq:eqmvyanhaadimY: {status: input, reason: "the y equation order by order: what the engine builds from dimer_sliding.yaml; its eps^3 part is eq:dimereO3brut"}
  eq:dimereO3brut: {status: input, reason: "the raw eps^3 equation for Y3, whose secular terms give eq:formenormaleD: the engine's third order for dimer_sliding.yaml, checked there (the reconstitution self-check of each order)"}

  # Definitions of variables the claims use through `where`.
  eq:heuristicbase: {status: input, reason: "the leading-order solutions x = 2 eps a cos(t + phi), y = 2 eps b cos(omega t + psi) of the heuristic argument: the leading entries of dimer_well.yaml with A = a exp(I phi)"}
  eq:chgtvarequaampl: {status: input, reason: "A = a exp(I phi), B = b exp(I psi): the `where` of the dimer_well claims in polar form"}
  eq:defxi: {status: input, reason: "a^2 = N(1 - chi), b^2 = N chi: the `where` of the dimer_well claims in (chi, theta)"}

  # Appendix on the constant N and initial conditions, and the measurement of chi and theta.
  eq:inegdim: {status: not_checkable, reason: "conditions (much less than 1) on the initial conditions for the analysis to apply: an assumption, not an identity"}
  eq:defcondinitadim: {status: input, reason: "dimensionless initial conditions: the certify section of dimer_well.yaml gives x, y and their rates in these units"}
  eq:manip1: {status: input, reason: "the initial amplitudes from the initial conditions: the map from physical initial conditions to amplitudes that codegen generates for dimer_well.yaml"}
  eq:valeps: {status: input, reason: "eps from the initial conditions: dimer_well.yaml takes eps as the small parameter of its certify list"}
  eq:valchibis: {status: input, reason: "chi_0 from the initial conditions: the initial chi of the certify runs of dimer_well.yaml"}
  eq:dataana: {status: input, reason: "the signals x = 2 eps a cos(t + phi), y = 2 eps b cos(t + psi) from which amplitude and phase are measured: numeric/envelope.h demodulates them so"}
  eq:chinum: {status: input, reason: "chi = b^2/(a^2 + b^2) from the measured amplitudes: how the figures compute chi from the full solution"}
  eq:phinum: {status: input, reason: "the phase from averages of x cos t and x sin t over a fast period: numeric/envelope.h's demodulation"}
  eq:thetanum: {status: input, reason: "theta = Arg(Z_psi^2 / Z_phi^2) from the demodulated signals: how the figures compute theta from the full solution"}
