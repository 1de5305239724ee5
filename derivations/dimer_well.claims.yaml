# Claims of the paper about the dimer trapped in a well (sec:well, App:Noether,
# App:constanteN), written as printed. The verdicts are computed by `secular verify`.
# Kt is the paper's \widetilde{K} (K = eps^2 Kt). Format: docs/claims.md.
spec: dimer_well.yaml
paper: "Maddi, Coste, Saint Jean, Parametric resonance in a conservative system of coupled nonlinear oscillators"
context:
  variables: [a, b, phi, psi, theta, chi, Ar, Ai, dAr, dAi, dchi, dtheta, x1, x2]
  complex: [D, dA, dAp]
  constants: [a0, phi0, b0, psi0, N, J, K, sigma, theta_s, chi0, omega, F, G, H, Q]
  ranges:
    Kt: [0.05, 0.45]
    chi: [0, 1]
claims:
  # --- the full equations -----------------------------------------------------------
  - label: eq:potadim
    kind: potential
    latex: 'U(x,y) = 2 \left(1 - \cos x \cos y + K y^2\right)'
    note: "The potential whose gradient gives eq:FuscoExact."
    where: ["K = eps^2*Kt"]
    statement: "U = 2*(1 - cos(x)*cos(y) + K*y^2)"

  - label: eq:potadim#from-potper
    kind: identity
    latex: 'U_{ext} + \frac{k}{2}(x_2 - x_1 - a)^2 = 2 \left(1 - \cos x \cos y + K y^2\right) \quad (\text{units } a/2\pi, U_0)'
    note: "eq:potper plus the harmonic bond, in the normal modes eq:modes (x1 = x - y, x2 = x + y + 2 pi)."
    where: ["x1 = x - y", "x2 = x + y + 2*Pi"]
    statement: "2 - cos(x1) - cos(x2) + K*(x2 - x1 - 2*Pi)^2/2 = 2*(1 - cos(x)*cos(y) + K*y^2)"

  - label: eq:FuscoExact
    kind: full_equations
    latex: '\ddot x = - \sin x \cos y, \quad \ddot y = - 2 K y - \cos x\sin y'
    note: "From eq:motiondim (harmonic bond) in the units a/(2 pi), U0, sqrt(m a^2/(4 pi^2 U0)) and the normal modes eq:modes."
    constants: [m, k, U0]
    from:
      - "diff(x1,t,2) = (k*(x2 - x1 - a) - (2*Pi*U0/a)*sin(2*Pi*x1/a))/m"
      - "diff(x2,t,2) = (k*(x1 - x2 + a) - (2*Pi*U0/a)*sin(2*Pi*x2/a))/m"
    where: ["m = 1", "U0 = 1", "a = 2*Pi", "k = K", "K = eps^2*Kt", "x = (x1 + x2)/2 - Pi", "y = (x2 - x1)/2 - Pi"]
    statement:
      - "diff(x,t,2) = -sin(x)*cos(y)"
      - "diff(y,t,2) = -2*K*y - cos(x)*sin(y)"

  - label: eq:FuscoStiff
    kind: taylor
    latex: '\ddot x = - x + \frac{1}{2} y^2 x + \frac{1}{6} x^3, \quad \ddot y = - (2 K +1) y + \frac{1}{6} y^3 + \frac{1}{2} y x^2'
    order: 3
    where: ["K = eps^2*Kt"]
    statement:
      - "diff(x,t,2) = -x + 1/2*y^2*x + 1/6*x^3"
      - "diff(y,t,2) = -(2*K + 1)*y + 1/6*y^3 + 1/2*y*x^2"

  - label: eq:FuscoStiffApprox
    kind: identity
    latex: '\ddot x +\left[1 -{b^2 \epsilon^2} - {b^2 \epsilon^2}\cos(2 \omega t + 2 \psi) \right]x - \frac{1}{6} x^3 \approx 0, \ \ddot y +\left[\omega^2 - {a^2 \epsilon^2} - {a^2 \epsilon^2}\cos(2 t + 2 \phi) \right]y - \frac{1}{6} y^3 \approx 0'
    note: "eq:FuscoStiff with y = 2 eps b cos(omega t + psi) in the coupling of the x equation, x = 2 eps a cos(t + phi) in that of the y equation (eq:heuristicbase), omega^2 = 1 + 2K."
    where: ["omega = sqrt(1 + 2*K)"]
    statement:
      - "1/2*(2*eps*b*cos(omega*t + psi))^2*x = (b^2*eps^2 + b^2*eps^2*cos(2*omega*t + 2*psi))*x"
      - "-(2*K + 1)*y + 1/2*y*(2*eps*a*cos(t + phi))^2 = -(omega^2 - a^2*eps^2 - a^2*eps^2*cos(2*t + 2*phi))*y"

  # --- the amplitude equations ------------------------------------------------------
  - label: eq:softorder1
    kind: correction
    latex: 'X_1 = A(T_2) e^{i T_0} + \overline{A}(T_2) e^{-i T_0}, \quad Y_1 = B(T_2) e^{i T_0} + \overline{B}(T_2) e^{-i T_0}'
    statement:
      - "X1 = A*exp(I*T0) + conjugate(A)*exp(-I*T0)"
      - "Y1 = B*exp(I*T0) + conjugate(B)*exp(-I*T0)"

  - label: eq:Amplitude
    kind: amplitude_equation
    latex: '2 i \frac{\partial A}{\partial T_2} = \frac{1}{2}\vert A \vert^2 A + \vert B \vert^2 A + \frac{1}{2} B^2 \overline{A}, \quad 2 i \frac{\partial B}{\partial T_2} = -2 \K B + \frac{1}{2}\vert B \vert^2 B + \vert A \vert^2 B+ \frac{1}{2} A^2 \overline{B}'
    statement:
      - "2*I*diff(A,T2) = 1/2*abs(A)^2*A + abs(B)^2*A + 1/2*B^2*conjugate(A)"
      - "2*I*diff(B,T2) = -2*Kt*B + 1/2*abs(B)^2*B + abs(A)^2*B + 1/2*A^2*conjugate(B)"

  # --- simple solutions (sec:wellparametric) -----------------------------------------
  - label: sec:wellparametric#zero-marginal
    kind: eigenvalue
    latex: '(A = 0,B = 0) \text{ ... is marginally stable since the frequency for } A \text{ vanishes}'
    where: ["A = Ar + I*Ai"]
    system: [Ar, Ai]
    restrict: {B: 0}
    point: ["Ar = 0", "Ai = 0"]
    statement: "sigma = 0"

  - label: sec:wellparametric#A-alone
    kind: amplitude_equation
    latex: 'B = 0: \ 4 i(\partial A/\partial T_2) = \vert A \vert^2 A'
    restrict: {B: 0}
    statement: "4*I*diff(A,T2) = abs(A)^2*A"

  - label: sec:wellparametric#A-solution
    kind: solution
    latex: 'A_0 \equiv a_0 e^{i \phi_0}, \ \ A_0(T_2) = a_0 \exp-i \left(a_0^2 T_2/4 + \phi_0\right)'
    restrict: {B: 0}
    initial: ["A = a0*exp(I*phi0)"]
    statement: "A = a0*exp(-I*(a0^2*T2/4 + phi0))"

  - label: eq:comRP
    kind: reconstruction
    latex: 'x(t) = 2 \epsilon a_0 \cos\left[\left(1 - \frac{\epsilon^2 a_0^2}{4}\right)t + \phi_0\right]'
    restrict: {B: 0}
    solve_flow: {A: "a0*exp(I*phi0)"}
    statement: "x = 2*eps*a0*cos((1 - eps^2*a0^2/4)*t + phi0)"

  - label: sec:wellparametric#B-with-A0
    kind: change_of_variables
    latex: '2 i \frac{\partial B}{\partial T_2} = -2 \K B + \frac{1}{2}\vert B \vert^2 B + a_0^2 B + \frac{a_0^2}{2} e^{-i a_0^2 T_2/2} \overline{B} \quad (\phi_0 = 0)'
    where: ["A = a0*exp(-I*a0^2*T2/4)"]
    statement: "2*I*diff(B,T2) = -2*Kt*B + 1/2*abs(B)^2*B + a0^2*B + a0^2/2*exp(-I*a0^2*T2/2)*conjugate(B)"

  - label: eq:parametricD
    kind: change_of_variables
    latex: '\frac{\partial D}{\partial T_2} = i \left({\K}- \frac{ a_0^2}{4}\right)D +i \frac{a_0^2}{4} \overline{D} -\frac{i }{4}\vert D \vert^2 D'
    where: ["A = a0*exp(-I*a0^2*T2/4)", "B = D*exp(-I*a0^2*T2/4)"]
    statement: "diff(D,T2) = I*(Kt - a0^2/4)*D + I*a0^2/4*conjugate(D) - I/4*abs(D)^2*D"

  - label: sec:wellparametric#AP-tongue
    kind: tongue
    latex: '\text{The solution } (A = A_0,B = 0) \text{ is parametrically unstable for } 0 \leqslant \K \leqslant a_0^2/2'
    about: {B: "0"}
    statement: "0 <= Kt <= a0^2/2"

  - label: sec:wellparametric#B-alone
    kind: amplitude_equation
    latex: 'A = 0: \ 4 i(\partial B/\partial T_2) = -4\K B +\vert B \vert^2 B'
    restrict: {A: 0}
    statement: "4*I*diff(B,T2) = -4*Kt*B + abs(B)^2*B"

  - label: sec:wellparametric#B-solution
    kind: solution
    latex: 'B \equiv b_0 e^{i \psi_0}, \ \ B(T_2) = b_0 \exp-i \left[\left(\K - b_0^2 /4\right))T_2 + \psi_0\right]'
    restrict: {A: 0}
    initial: ["B = b0*exp(I*psi0)"]
    statement: "B = b0*exp(-I*((Kt - b0^2/4)*T2 + psi0))"

  - label: sec:wellparametric#dA-prime
    kind: change_of_variables
    latex: '2 i \frac{\partial \delta A''}{\partial T_2} = \frac{ b_0^2}{4}\delta A'' + \frac{a b_0^2}{2}e^{2 i \psi} \overline{\delta A''}'
    note: "A = dAp small, B on its solution b0 exp(i psi) (psi its phase, from the flow)."
    linearise: [A]
    where: ["B = b0*exp(I*psi)", "A = dAp"]
    statement: "2*I*diff(dAp,T2) = b0^2/4*dAp + a*b0^2/2*exp(2*I*psi)*conjugate(dAp)"

  - label: sec:wellparametric#dA-autonomous
    kind: change_of_variables
    latex: 'i \frac{\partial \delta A}{\partial T_2} =\left({\K} + \frac{b_0^2}{4}\right)\delta A + \frac{ b_0^2}{4}\overline{\delta A} \quad (\delta A'' = \delta A e^{i \psi})'
    linearise: [A]
    where: ["B = b0*exp(I*psi)", "A = dA*exp(I*psi)"]
    statement: "I*diff(dA,T2) = (Kt + b0^2/4)*dA + b0^2/4*conjugate(dA)"

  - label: sec:wellparametric#dA-real
    kind: change_of_variables
    latex: '\frac{\partial \delta A_r}{\partial T_2} = {\K}\delta A_i, \qquad \frac{\partial \delta A_i}{\partial T_2} = -\left( {\K} + \frac{ b_0^2}{2} \right)\delta A_r'
    linearise: [A]
    where: ["B = b0*exp(I*psi)", "A = dA*exp(I*psi)", "dA = dAr + I*dAi"]
    statement:
      - "diff(dAr,T2) = Kt*dAi"
      - "diff(dAi,T2) = -(Kt + b0^2/2)*dAr"

  - label: sec:wellparametric#sigma
    kind: eigenvalue
    latex: '\sigma^2 = - {\K} \left(\frac{ b_0^2}{2} + {\K}\right) \leqslant 0'
    linearise: [A]
    where: ["B = b0*exp(I*psi)", "A = dA*exp(I*psi)", "dA = dAr + I*dAi"]
    system: [dAr, dAi]
    point: ["dAr = 0", "dAi = 0"]
    statement: "sigma^2 = -Kt*(b0^2/2 + Kt)"

  # --- constants of the motion and phase portrait (sec:wellportrait) -----------------
  - label: eq:equaampldim3
    kind: change_of_variables
    latex: '\dot a = \frac{ b^2 a}{4} \sin \theta, \ \dot b = - \frac{ a^2 b}{4} \sin \theta, \ \dot\theta = 2{\K} + \frac{1}{2}\left(b^2 -a^2 \right)(1 + \cos \theta)'
    note: "Under eq:chgtvarequaampl and theta = 2(psi - phi)."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement:
      - "diff(a,T2) = b^2*a/4*sin(theta)"
      - "diff(b,T2) = -a^2*b/4*sin(theta)"
      - "diff(theta,T2) = 2*Kt + 1/2*(b^2 - a^2)*(1 + cos(theta))"

  - label: eq:phases
    kind: change_of_variables
    latex: '\phi(t) = -\int_0^t \left[\frac{ a(u)^2}{4} + \frac{ b(u)^2 }{2} + \frac{ b(u)^2 }{4}\cos \theta(u)\right]\dd u, \qquad \psi(t) = \phi(t) + \theta(t)/2'
    note: "The integral form, differentiated; psi = phi + theta/2 is the definition of theta."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement: "diff(phi,T2) = -(a^2/4 + b^2/2 + b^2/4*cos(theta))"

  - label: eq:norme
    kind: conserved
    latex: 'a^2 + b^2 \equiv N'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement: "N = a^2 + b^2"

  - label: eq:norme#differential
    kind: identity
    latex: 'a^2 + b^2 \equiv N \Longleftrightarrow a \dd a = -b \dd b'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement: "a*diff(a,T2) = -b*diff(b,T2)"

  - label: eq:Horak
    kind: conserved
    latex: 'J \equiv \frac{a^4}{8} + \frac{b^4}{8} - \K a^2 - \frac{ b^2 a^2}{4} \cos \theta'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement: "J = a^4/8 + b^4/8 - Kt*a^2 - b^2*a^2/4*cos(theta)"

  - label: eq:Horak#first-line
    kind: identity
    latex: '\frac{ b^2 a^2}{4} \sin \theta \dd \theta - \frac{ b^2}{2} \cos \theta a \dd a + \frac{ a^2}{2} \cos \theta a \dd a - 2\K a \dd a + \frac{ a^3}{2} \dd a - \frac{ b^2}{2} a \dd a = 0'
    note: "The differentials along a trajectory, divided by dT2."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement: "b^2*a^2/4*sin(theta)*diff(theta,T2) - b^2/2*cos(theta)*a*diff(a,T2) + a^2/2*cos(theta)*a*diff(a,T2) - 2*Kt*a*diff(a,T2) + a^3/2*diff(a,T2) - b^2/2*a*diff(a,T2) = 0"

  - label: eq:Horak#second-line
    kind: identity
    latex: '- \frac{ b^2 a^2}{4} \dd \left(\cos \theta\right) - \frac{ b^2}{2} \cos \theta \dd \left(\frac{a^2}{2}\right) - \frac{ a^2}{2} \cos \theta \dd \left(\frac{b^2}{2}\right) - \K \dd\left({a^2}\right) + \dd \left(\frac{a^4}{8}\right) + \dd \left(\frac{b^4}{8}\right) = 0'
    note: "The differentials along a trajectory, divided by dT2 (d(cos theta) = -sin theta dtheta, d(a^2/2) = a da, ...)."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)"]
    statement: "b^2*a^2/4*sin(theta)*diff(theta,T2) - b^2/2*cos(theta)*a*diff(a,T2) - a^2/2*cos(theta)*b*diff(b,T2) - 2*Kt*a*diff(a,T2) + a^3/2*diff(a,T2) + b^3/2*diff(b,T2) = 0"

  - label: eq:equaamplchi
    kind: change_of_variables
    latex: '\dot\chi = -\frac{1}{2} \chi(1 - \chi )\sin \theta, \quad \dot \theta = 2\K + \frac{1}{2}(2\chi - 1)(1 + \cos \theta)'
    note: "Under eq:defxi with N = 1."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    statement:
      - "diff(chi,T2) = -1/2*chi*(1 - chi)*sin(theta)"
      - "diff(theta,T2) = 2*Kt + 1/2*(2*chi - 1)*(1 + cos(theta))"

  - label: eq:fpsepa
    kind: fixed_point
    latex: '\chi^* = 0, \quad \cos \theta^* = {4\K}-1 \quad (\text{AP}; 0 \leqslant \K \leqslant 1/2)'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    system: [chi, theta]
    point: ["chi = 0", "cos(theta) = 4*Kt - 1"]
    exists: "0 <= Kt <= 1/2"

  - label: eq:valJ
    kind: identity
    latex: 'J(\chi,\theta) = \frac{1}{8} - \frac{1}{4}\chi(1 - \chi)(1 + \cos \theta) - \K (1 - \chi)'
    note: "eq:Horak with a^2 = 1 - chi, b^2 = chi (eq:defxi, N = 1)."
    where: ["J = a^4/8 + b^4/8 - Kt*a^2 - b^2*a^2/4*cos(theta)", "a = sqrt(1 - chi)", "b = sqrt(chi)"]
    statement: "J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"

  - label: eq:valJ#conserved
    kind: conserved
    latex: 'J(\chi,\theta) = \frac{1}{8} - \frac{1}{4}\chi(1 - \chi)(1 + \cos \theta) - \K (1 - \chi) \text{ is the constant of the motion}'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    statement: "J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"

  - label: eq:fpsepa#J
    kind: identity
    latex: '\text{these fixed points correspond to } J = 1/8-\K'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "chi = 0", "theta = acos(4*Kt - 1)"]
    statement: "J = 1/8 - Kt"

  - label: eq:stabfpsepa
    kind: linearisation
    latex: '{\delta \dot\chi} = - \frac{1}{2}\sin \theta^* \delta \chi, \quad {\delta \dot\theta} = \sin \theta^* \delta \theta'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1", "theta_s = theta"]
    point: ["chi = 0", "cos(theta) = 4*Kt - 1"]
    perturbations: {dchi: chi, dtheta: theta}
    statement:
      - "diff(dchi,T2) = -1/2*sin(theta_s)*dchi"
      - "diff(dtheta,T2) = sin(theta_s)*dtheta"

  - label: eq:stabfpsepa#saddle
    kind: fixed_point
    latex: '\text{which shows that these fixed points are saddle points}'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    system: [chi, theta]
    point: ["chi = 0", "cos(theta) = 4*Kt - 1"]
    type: saddle

  - label: eq:fpnode
    kind: fixed_point
    latex: '\chi^* = \frac{1}{2} -{\K}, \quad \theta^* = 0 \quad \text{... showing that this fixed point is a node}'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    system: [chi, theta]
    point: ["chi = 1/2 - Kt", "theta = 0"]
    type: node

  - label: eq:fpnode#exists
    kind: fixed_point
    latex: '\text{which only exists in the AP regime } (0 \leqslant \K \leqslant 1/2)'
    note: "For a positive stiffness Kt (the physical domain; for -1/2 < Kt < 0 it would exist as well)."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    system: [chi, theta]
    point: ["chi = 1/2 - Kt", "theta = 0"]
    exists: "0 <= Kt <= 1/2"
    ranges: {Kt: [0, 1.2]}

  - label: eq:fpnode#J
    kind: identity
    latex: '\text{which corresponds to } J = -\K(1 + \K)/2'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "chi = 1/2 - Kt", "theta = 0"]
    statement: "J = -Kt*(1 + Kt)/2"

  - label: eq:fpnode#linearisation
    kind: linearisation
    latex: '{\delta\ddot\chi} = -\left(\frac{1}{2} - {\K}\right)\left(\frac{1}{2} + {\K}\right)\delta \chi'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    point: ["chi = 1/2 - Kt", "theta = 0"]
    perturbations: {dchi: chi, dtheta: theta}
    statement: "diff(dchi,T2,2) = -(1/2 - Kt)*(1/2 + Kt)*dchi"

  - label: sec:wellportrait#J-local-minimum
    kind: extremum
    latex: '\text{In the AP regime, } J \text{ has the local minimum } J = 1/8 - \K \text{ for the fixed points~\eqref{eq:fpsepa}}'
    function: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"
    system: [chi, theta]
    point: ["chi = 0", "cos(theta) = 4*Kt - 1"]
    type: minimum

  - label: sec:wellportrait#J-absolute-minimum
    kind: extremum
    latex: '\text{and the absolute minimum } J = -{\K}\left(\K + 1\right)/2 \text{ for the fixed point~\eqref{eq:fpnode}}'
    function: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"
    system: [chi, theta]
    point: ["chi = 1/2 - Kt", "theta = 0"]
    type: minimum

  - label: eq:varJ
    kind: sign
    latex: '-\K(\K+ 1)/2 \leqslant J \leqslant 1/8 \qquad \hbox{(AP)}'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"]
    statement: "-Kt*(Kt + 1)/2 <= J <= 1/8"
    ranges: {Kt: [0, 0.5], chi: [0, 1], theta: [-3.14159, 3.14159]}

  - label: eq:varJ#NR
    kind: sign
    latex: '1/8 - \K \leqslant J \leqslant 1/8 \qquad \hbox{(NR)}'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"]
    statement: "1/8 - Kt <= J <= 1/8"
    ranges: {Kt: [0.5, 2], chi: [0, 1], theta: [-3.14159, 3.14159]}

  - label: eq:Horakxi
    kind: identity
    latex: '{4}\left(\frac{\dd \chi}{\dd t}\right)^2 = \chi^2 (1 - \chi)^2 - \left[\frac{\chi^2 + (1 - \chi)^2}{2} - {4 \K} (1-\chi) - {4 J}\right]^2'
    note: "With J = J(chi, theta) of eq:valJ; the paper's t is the slow time T2 here."
    time: t
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1",
            "J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"]
    statement: "4*diff(chi,t)^2 = chi^2*(1 - chi)^2 - ((chi^2 + (1 - chi)^2)/2 - 4*Kt*(1 - chi) - 4*J)^2"

  - label: eq:solchiplusmoins
    kind: solution
    latex: '\chi_{\pm}^+= \frac{1}{2} -{\K} \pm \sqrt{\left({\K} + \frac{1}{2}\right)^2 - \frac{1}{4} + {2 J}} \quad (F(\chi) = + G(\chi))'
    where: ["F = chi*(1 - chi)", "G = (chi^2 + (1 - chi)^2)/2 - 4*Kt*(1 - chi) - 4*J"]
    equation: "F = G"
    statement:
      - "chi = 1/2 - Kt + sqrt((Kt + 1/2)^2 - 1/4 + 2*J)"
      - "chi = 1/2 - Kt - sqrt((Kt + 1/2)^2 - 1/4 + 2*J)"

  - label: eq:solchiplusmoins#condition
    kind: implication
    latex: '\text{we must have } \chi_{-}^+ \geqslant 0, \text{ which implies } J > 1/8 - \K'
    premise: "1/2 - Kt - sqrt((Kt + 1/2)^2 - 1/4 + 2*J) >= 0"
    statement: "J > 1/8 - Kt"
    ranges: {Kt: [0.02, 0.48], J: [-0.15, 0.125]}

  - label: eq:solchimoinsplus
    kind: solution
    latex: '\chi_{+}^- =1 - \frac{1}{\K}\left(\frac{1}{8} - {J}\right) \quad (F(\chi) = - G(\chi))'
    where: ["F = chi*(1 - chi)", "G = (chi^2 + (1 - chi)^2)/2 - 4*Kt*(1 - chi) - 4*J"]
    equation: "F = -G"
    statement: "chi = 1 - 1/Kt*(1/8 - J)"

  - label: eq:equaphase
    kind: identity
    latex: '\cos \theta = \frac{\chi^2 + (1 - \chi)^2 - 8 \K (1-\chi) - 8 J}{2 \chi(1 - \chi)} = \frac{G(\chi)}{F(\chi)}'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "F = chi*(1 - chi)", "G = (chi^2 + (1 - chi)^2)/2 - 4*Kt*(1 - chi) - 4*J"]
    statement:
      - "cos(theta) = (chi^2 + (1 - chi)^2 - 8*Kt*(1 - chi) - 8*J)/(2*chi*(1 - chi))"
      - "cos(theta) = G/F"

  - label: eq:chistar
    kind: solution
    latex: '\chi^*_\pm = 1 - \frac{1 - 8J}{8 \K} \left(1 \pm \sqrt{1 - \frac{8 \K}{1 - 8J}}\right) \quad (G'' F - F '' G = 0)'
    where: ["F = chi*(1 - chi)", "G = (chi^2 + (1 - chi)^2)/2 - 4*Kt*(1 - chi) - 4*J"]
    equation: "diff(G,chi)*F - diff(F,chi)*G = 0"
    statement:
      - "chi = 1 - (1 - 8*J)/(8*Kt)*(1 + sqrt(1 - 8*Kt/(1 - 8*J)))"
      - "chi = 1 - (1 - 8*J)/(8*Kt)*(1 - sqrt(1 - 8*Kt/(1 - 8*J)))"

  - label: sec:wellportrait#limit-fpnode
    kind: identity
    latex: '\text{The limit } \chi_-^+ = \chi_+^+ \text{, which requires the vanishing of the square root, is the fixed point~\eqref{eq:fpnode}}'
    where: ["J = -Kt*(Kt + 1)/2", "chi = 1/2 - Kt + sqrt((Kt + 1/2)^2 - 1/4 + 2*J)"]
    statement: "chi = 1/2 - Kt"

  - label: sec:wellportrait#separatrix-max
    kind: solution
    latex: '\text{the amplitude along the separatrix ... increases from } \chi = 0 \text{ up to a maximum amplitude } \chi = 1-2\K'
    note: "On the separatrix J = 1/8 - Kt the largest chi is at theta = 0, where F = G."
    where: ["F = chi*(1 - chi)", "G = (chi^2 + (1 - chi)^2)/2 - 4*Kt*(1 - chi) - 4*J", "J = 1/8 - Kt"]
    equation: "F = G"
    statement:
      - "chi = 0"
      - "chi = 1 - 2*Kt"

  - label: sec:wellportrait#theta-increases
    kind: sign
    latex: '\text{... eq:equaamplchi, which shows that } \theta \text{ increases with time}'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    statement: "diff(theta,T2) > 0"
    ranges: {Kt: [0.02, 0.48], chi: [0, 1], theta: [-3.14159, 3.14159]}

  - label: sec:wellportrait#theta-increases-open
    kind: implication
    latex: '\text{(the same, restricted to the open trajectories } J > 1/8 - \K)'
    note: "A reading of the sentence restricted to the open trajectories, where theta runs over [-pi, pi]."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    premise: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi) > 1/8 - Kt"
    statement: "diff(theta,T2) > 0"
    ranges: {Kt: [0.02, 0.48], chi: [0, 1], theta: [-3.14159, 3.14159]}

  - label: sec:wellportrait#chi-increases
    kind: sign
    latex: '\chi \text{ increases with time for } \theta \in [-\pi,0]'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    statement: "diff(chi,T2) >= 0"
    ranges: {chi: [0, 1], theta: [-3.14159, 0]}

  - label: sec:wellportrait#chi-decreases
    kind: sign
    latex: '\chi \text{ decreases with time for } \theta \in [0,\pi]'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "a = sqrt(N*(1 - chi))", "b = sqrt(N*chi)", "N = 1"]
    statement: "diff(chi,T2) <= 0"
    ranges: {chi: [0, 1], theta: [0, 3.14159]}

  # --- numbers in the captions (Kt = 0.158, theta0 = 0, J from eq:valJ) --------------
  - label: fig:PortraitPhaseCalc#chi0-0.8-J
    kind: value
    latex: '\chi_0 = 0.8 \ (J =0.013)'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.8"]
    statement: "J = 0.013"

  - label: fig:PortraitPhaseCalc#chi0-0.64-J
    kind: value
    latex: '\chi_0 = 0.64 \ (J =-0.047)'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.64"]
    statement: "J = -0.047"

  - label: fig:PortraitPhaseCalc#chi0-0.48-J
    kind: value
    latex: '\chi_0 = 0.48 \ (J = - 0.082)'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.48"]
    statement: "J = -0.082"

  - label: fig:PortraitPhaseCalc#chi0-0.32-J
    kind: value
    latex: '\chi_0 = 0.32 \ (J = -0.091)'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.32"]
    statement: "J = -0.091"

  - label: fig:PortraitPhaseCalc#chi0-0.16-J
    kind: value
    latex: '\chi_0 = 0.16 \ (J =-0.075)'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.16"]
    statement: "J = -0.075"

  - label: fig:PortraitPhaseCalc#chi0-0.001-J
    kind: value
    latex: '\chi_0 = 0.001 \ (J =-0.034)'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.001"]
    statement: "J = -0.034"

  - label: fig:evoltimedata#chi0-J
    kind: value
    latex: '\text{Upper plot~: } \chi_0 = 0.52 \ (J = - 0.082)'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.52"]
    statement: "J = -0.082"

  - label: fig:evoltimedata#chi0-J-bottom
    kind: value
    latex: '\text{Bottom plot~: } \chi_0 = 0.999 \ (J = - 0.034)'
    where: ["J = 1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)", "Kt = 0.158", "theta = 0", "chi = 0.999"]
    statement: "J = -0.034"

  - label: fig:evoltimedata#open
    kind: trajectory
    latex: '\text{Upper plot~: } \chi_0 = 0.52 \ (J = - 0.082), \text{ open trajectory in Fig.~\ref{fig:PortraitPhaseCalc}}'
    invariant: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"
    separatrix: "1/8 - Kt"
    closed: below
    where: ["Kt = 0.158"]
    at: ["chi = 0.52", "theta = 0"]
    statement: open

  - label: fig:evoltimedata#closed
    kind: trajectory
    latex: '\text{Bottom plot~: } \chi_0 = 0.999 \ (J = - 0.034), \text{ closed trajectory in Fig.~\ref{fig:PortraitPhaseCalc}}'
    invariant: "1/8 - 1/4*chi*(1 - chi)*(1 + cos(theta)) - Kt*(1 - chi)"
    separatrix: "1/8 - Kt"
    closed: below
    where: ["Kt = 0.158"]
    at: ["chi = 0.999", "theta = 0"]
    statement: closed

  # --- App:Noether -------------------------------------------------------------------
  - label: eq:lagrangien
    kind: lagrangian
    latex: '\lag = i\left(A \dot{\overline{A}} - \overline{A}\dot{A}\right) + i\left(B \dot{\overline{B}} - \overline{B}\dot{B} \right) + \frac{\vert A\vert^4 + \vert B\vert^4}{4} + \vert A \vert^2 \vert B \vert^2 - 2 \K \vert B\vert^2 +\frac{B^2 \overline{A}^2 + A^2\overline{B}^2}{4}'
    statement: "L = I*(A*diff(conjugate(A),T2) - conjugate(A)*diff(A,T2)) + I*(B*diff(conjugate(B),T2) - conjugate(B)*diff(B,T2)) + (abs(A)^4 + abs(B)^4)/4 + abs(A)^2*abs(B)^2 - 2*Kt*abs(B)^2 + (B^2*conjugate(A)^2 + A^2*conjugate(B)^2)/4"

  - label: App:Noether#charge
    kind: lagrangian_quantity
    latex: '\frac{\partial \lag}{\partial \dot{{A}}} (i {A}) + \frac{\partial \lag}{\partial \dot{\overline{A}}} (- i\overline{A}) + \frac{\partial \lag}{\partial \dot{{B}}} (i {B}) + \frac{\partial \lag}{\partial \dot{\overline{B}}} (- i\overline{B}) = 2 \vert A \vert^2 + 2 \vert B \vert^2'
    lagrangian: "I*(A*diff(conjugate(A),T2) - conjugate(A)*diff(A,T2)) + I*(B*diff(conjugate(B),T2) - conjugate(B)*diff(B,T2)) + (abs(A)^4 + abs(B)^4)/4 + abs(A)^2*abs(B)^2 - 2*Kt*abs(B)^2 + (B^2*conjugate(A)^2 + A^2*conjugate(B)^2)/4"
    quantity: noether
    generator: {A: "I*A", B: "I*B"}
    statement: "Q = 2*abs(A)^2 + 2*abs(B)^2"

  - label: eq:constW
    kind: conserved
    latex: 'H = 2 \K \vert B \vert^2 - \vert A \vert^2 \vert B \vert^2 - \frac{\vert A \vert^4 +\vert B \vert^4}{4} - \frac{1}{4}\left(B^2 \overline{A}^2 + A^2 \overline{B}^2\right)'
    statement: "H = 2*Kt*abs(B)^2 - abs(A)^2*abs(B)^2 - (abs(A)^4 + abs(B)^4)/4 - 1/4*(B^2*conjugate(A)^2 + A^2*conjugate(B)^2)"
    compare_with: H

  - label: eq:constW#from-lagrangian
    kind: lagrangian_quantity
    latex: '-H \equiv \dot{A} \frac{\partial \lag}{\partial \dot{A}} +\dot{\overline{A}} \frac{\partial \lag}{\partial \dot{\overline{A}}} + \dot{B} \frac{\partial \lag}{\partial \dot{B}} +\dot{\overline{B}} \frac{\partial \lag}{\partial \dot{\overline{B}}} - \lag, \text{ so that } H = \text{eq:constW}'
    lagrangian: "I*(A*diff(conjugate(A),T2) - conjugate(A)*diff(A,T2)) + I*(B*diff(conjugate(B),T2) - conjugate(B)*diff(B,T2)) + (abs(A)^4 + abs(B)^4)/4 + abs(A)^2*abs(B)^2 - 2*Kt*abs(B)^2 + (B^2*conjugate(A)^2 + A^2*conjugate(B)^2)/4"
    quantity: energy
    sign: -1
    statement: "H = 2*Kt*abs(B)^2 - abs(A)^2*abs(B)^2 - (abs(A)^4 + abs(B)^4)/4 - 1/4*(B^2*conjugate(A)^2 + A^2*conjugate(B)^2)"

  - label: App:Noether#H-polar
    kind: identity
    latex: 'H = 2 \K (N - a^2) + \frac{a^4 + b^4}{4} - \underbrace{\left[a^2 b^2 + \frac{a^4 + b^4}{2} \right]}_{ = N^2/2} - \frac{1}{2} a^2 b^2 \cos \theta'
    where: ["H = 2*Kt*abs(B)^2 - abs(A)^2*abs(B)^2 - (abs(A)^4 + abs(B)^4)/4 - 1/4*(B^2*conjugate(A)^2 + A^2*conjugate(B)^2)",
            "A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "N = a^2 + b^2"]
    statement:
      - "H = 2*Kt*(N - a^2) + (a^4 + b^4)/4 - (a^2*b^2 + (a^4 + b^4)/2) - 1/2*a^2*b^2*cos(theta)"
      - "a^2*b^2 + (a^4 + b^4)/2 = N^2/2"

  - label: App:Noether#H-N-J
    kind: identity
    latex: 'H - 2 \K N + \frac{N^2}{2} = 2\left(\frac{a^4 + b^4}{8} - \K a^2 - \frac{1}{4} a^2 b^2 \cos \theta\right) = 2 J'
    where: ["H = 2*Kt*abs(B)^2 - abs(A)^2*abs(B)^2 - (abs(A)^4 + abs(B)^4)/4 - 1/4*(B^2*conjugate(A)^2 + A^2*conjugate(B)^2)",
            "A = a*exp(I*phi)", "B = b*exp(I*psi)", "theta = 2*(psi - phi)", "N = a^2 + b^2",
            "J = a^4/8 + b^4/8 - Kt*a^2 - b^2*a^2/4*cos(theta)"]
    statement:
      - "H - 2*Kt*N + N^2/2 = 2*((a^4 + b^4)/8 - Kt*a^2 - 1/4*a^2*b^2*cos(theta))"
      - "H - 2*Kt*N + N^2/2 = 2*J"

  # --- App:constanteN and sec:wellcompa ----------------------------------------------
  - label: eq:soluadim
    kind: reconstruction
    latex: '\widetilde{x}\left(\widetilde{t}\right) = 2 \epsilon a \cos\left(\widetilde{t}+\phi\right),\qquad \widetilde{y}\left(\widetilde{t}\right) = 2 \epsilon b \cos\left(\widetilde{t}+\psi\right)'
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)"]
    statement:
      - "x = 2*eps*a*cos(t + phi)"
      - "y = 2*eps*b*cos(t + psi)"

  - label: eq:condinitadim
    kind: reconstruction
    latex: '\xt = 2 \epsilon \sqrt{N(1 - \chi_0)} \cos\phi_0, \ \dxt = -2 \epsilon \sqrt{N(1 - \chi_0)} \sin\phi_0, \ \yt = 2 \epsilon \sqrt{N \chi_0} \cos\psi_0, \ \dyt = -2 \epsilon \sqrt{N \chi_0} \sin\psi_0'
    where: ["A = sqrt(N*(1 - chi0))*exp(I*phi0)", "B = sqrt(N*chi0)*exp(I*psi0)"]
    at: ["t = 0"]
    statement:
      - "x = 2*eps*sqrt(N*(1 - chi0))*cos(phi0)"
      - "diff(x,t) = -2*eps*sqrt(N*(1 - chi0))*sin(phi0)"
      - "y = 2*eps*sqrt(N*chi0)*cos(psi0)"
      - "diff(y,t) = -2*eps*sqrt(N*chi0)*sin(psi0)"

  - label: eq:manip2
    kind: identity
    latex: '\xt^2 + \dxt^2 + \yt^2 + \dyt^2 = 4 \epsilon^2 N'
    constants: [xt, dxt, yt, dyt]
    where: ["xt = 2*eps*sqrt(N*(1 - chi0))*cos(phi0)", "dxt = -2*eps*sqrt(N*(1 - chi0))*sin(phi0)", "yt = 2*eps*sqrt(N*chi0)*cos(psi0)", "dyt = -2*eps*sqrt(N*chi0)*sin(psi0)"]
    statement: "xt^2 + dxt^2 + yt^2 + dyt^2 = 4*eps^2*N"
    ranges: {chi0: [0.05, 0.95]}

  - label: eq:valchi
    kind: identity
    latex: '\chi_0 \equiv \frac{\yt^2 + \dyt^2}{ \xt^2 + \dxt^2 + \yt^2 + \dyt^2}'
    constants: [xt, dxt, yt, dyt]
    where: ["xt = 2*eps*sqrt(N*(1 - chi0))*cos(phi0)", "dxt = -2*eps*sqrt(N*(1 - chi0))*sin(phi0)", "yt = 2*eps*sqrt(N*chi0)*cos(psi0)", "dyt = -2*eps*sqrt(N*chi0)*sin(psi0)"]
    statement: "chi0 = (yt^2 + dyt^2)/(xt^2 + dxt^2 + yt^2 + dyt^2)"
    ranges: {chi0: [0.05, 0.95]}

  - label: eq:defesp
    kind: identity
    latex: '\epsilon^2 \equiv \left.\frac{m \left( {\dot x_1}^2 + {\dot x_2}^2\right)}{8 U_0} \right\vert_{(t = 0)}= \frac{{\dot x}_0^2 + {\dot y}_0^2}{4}'
    note: "Dimensionless (m = U0 = 1), with x1 = x - y, x2 = x + y + 2 pi."
    constants: [dx1, dx2, dx0, dy0]
    where: ["dx1 = dx0 - dy0", "dx2 = dx0 + dy0"]
    statement: "(dx1^2 + dx2^2)/8 = (dx0^2 + dy0^2)/4"

  - label: sec:wellcompa#sine-convention
    kind: reconstruction
    latex: 'x(t) = 2 \epsilon a \sin(t + \phi) \text{ and } y(t) = 2 \epsilon b \sin( t+ \psi)'
    note: "The text's convention for the simulations, against eq:soluadim (cosines)."
    where: ["A = a*exp(I*phi)", "B = b*exp(I*psi)"]
    statement:
      - "x = 2*eps*a*sin(t + phi)"
