# Claims of the paper about the sliding dimer (sec:sliding), written as printed. The
# verdicts are computed by `secular verify`. Format: docs/claims.md.
spec: dimer_sliding.yaml
paper: "Maddi, Coste, Saint Jean, Parametric resonance in a conservative system of coupled nonlinear oscillators"
context:
  variables: [R, phi]
  complex: [D]
  constants: [kappa, K2, Ht, Y1, xs]
  ranges:
    eta: [0.1, 0.9]
claims:
  - label: eq:slidingYsolu0
    kind: correction
    latex: 'X_0 = A_0(T_1,\ldots)T_0'
    statement: "X0 = A0*T0"

  - label: eq:ordre1X
    kind: amplitude_equation
    latex: '\text{... requires } {\partial A_0}/{ \partial T_1} = 0'
    statement: "diff(A0,T1) = 0"

  - label: eq:ordre1X#X1
    kind: correction
    latex: '\text{Then we take without loss of generality } X_1 = 0'
    statement: "X1 = 0"

  - label: eq:dimereO1
    kind: correction
    latex: 'Y_1 = B(T_1)e^{i T_0/2} + \overline{B}(T_1)e^{-i T_0/2}'
    statement: "Y1 = B*exp(I*T0/2) + conjugate(B)*exp(-I*T0/2)"

  - label: eq:dimereO2
    kind: amplitude_equation
    latex: '\text{... which requires } {\partial A_0}/{ \partial T_2} = 0'
    statement: "diff(A0,T2) = 0"

  - label: eq:dimereO2solu
    kind: correction
    latex: 'X_0 = A_0(T_3)T_0, \quad X_2 = \frac{1}{A_0(T_3)^2} \sin[A_0(T_3)T_0]'
    statement:
      - "X0 = A0*T0"
      - "X2 = 1/A0^2*sin(A0*T0)"

  - label: eq:dimereO2Y
    kind: amplitude_equation
    latex: '\text{The resonant term must vanish, therefore } \partial B/\partial T_1 = 0'
    statement: "diff(B,T1) = 0"

  - label: eq:dimereO2Ysolu
    kind: correction
    latex: 'Y_2 = 8 \kappa_3 \vert B(T_2)\vert^2 - \frac{4 \kappa_3}{3}B(T_2)^2 e^{i T_0} - \frac{4 \kappa_3}{3}\overline{B}(T_2)^2 e^{-i T_0}'
    statement: "Y2 = 8*kappa3*abs(B)^2 - 4*kappa3/3*B^2*exp(I*T0) - 4*kappa3/3*conjugate(B)^2*exp(-I*T0)"

  - label: eq:dimereO3
    kind: amplitude_equation
    latex: 'e^{i T_0/2}\left[- i \frac{\partial B}{\partial T_2} + \eta B - \left(3\kappa_4 - \frac{40 \kappa_3^2}{3}\right) B^2 \overline{B} - \frac{\overline{B}}{2}e^{i(A_0 - 1)T_0}\right] = 0'
    note: "The secular bracket set to zero, with A0 = 1 - eps^2 (T2 = eps^2 T0) as the text then injects."
    where: ["A0 = 1 - eps^2", "T0 = T2/eps^2"]
    statement: "-I*diff(B,T2) + eta*B - (3*kappa4 - 40*kappa3^2/3)*B^2*conjugate(B) - conjugate(B)/2*exp(I*(A0 - 1)*T0) = 0"

  - label: eq:dimereO3#coupling
    kind: identity
    latex: '2Y_1 \cos X_0 = B e^{i \left(A_0 + \frac{1}{2}\right)T_0} + \boxed{\overline{B}e^{i \left(A_0 - \frac{1}{2}\right)T_0}} + B e^{- i \left(A_0 - \frac{1}{2}\right)T_0} + \overline{B} e^{-i \left(A_0 + \frac{1}{2}\right)T_0}'
    where: ["Y1 = B*exp(I*T0/2) + conjugate(B)*exp(-I*T0/2)", "X0 = A0*T0"]
    statement: "2*Y1*cos(X0) = B*exp(I*(A0 + 1/2)*T0) + conjugate(B)*exp(I*(A0 - 1/2)*T0) + B*exp(-I*(A0 - 1/2)*T0) + conjugate(B)*exp(-I*(A0 + 1/2)*T0)"

  - label: sec:sliding#velocity
    kind: identity
    latex: 'x(\tau) = A_0 \tau + \frac{\epsilon^2}{A_0^2}\sin A_0 \tau \donc \frac{\dd x}{\dd \tau} = A_0 + \frac{\epsilon^2}{A_0}\cos A_0 \tau'
    where: ["xs = A0*tau + eps^2/A0^2*sin(A0*tau)"]
    statement: "diff(xs,tau) = A0 + eps^2/A0*cos(A0*tau)"

  - label: sec:sliding#A0
    kind: rotor_rate
    latex: '\left.\frac{\dd x}{\dd \tau}\right\vert_{\tau = 0} = A_0 + \frac{\epsilon^2}{A_0} = 1 \donc A_0 = 1 - \epsilon^2 + {\cal O}(\epsilon^4)'
    order: 4
    statement: "A0 = 1 - eps^2"

  - label: eq:formenormaleB
    kind: amplitude_equation
    latex: '\frac{\partial B}{\partial T_2} =- i \eta B + i \kappa B^2 \overline{B} + i \frac{\overline{B}}{2}e^{- i T_2}, \quad \kappa \equiv 3 \kappa_4 - \frac{40 \kappa_3^2}{3}'
    where: ["kappa = 3*kappa4 - 40*kappa3^2/3"]
    statement: "diff(B,T2) = -I*eta*B + I*kappa*B^2*conjugate(B) + I*conjugate(B)/2*exp(-I*T2)"

  - label: eq:formenormaleD
    kind: change_of_variables
    latex: '\frac{\partial D}{\partial T_2} = i \left(\frac{1}{2} - \eta \right) D + i \kappa \vert D \vert^2 D + i \frac{\overline{D}}{2} \quad (B = e^{- i T_2/2}D)'
    where: ["B = exp(-I*T2/2)*D", "kappa = 3*kappa4 - 40*kappa3^2/3"]
    statement: "diff(D,T2) = I*(1/2 - eta)*D + I*kappa*abs(D)^2*D + I*conjugate(D)/2"

  - label: eq:hamiltonianparametricmod
    kind: conserved
    latex: '\widetilde{H} = - R^2\left(\frac{1}{2}\kappa R^2 + \frac{1}{2}\cos 2\phi + \frac{1}{2}- \eta\right)'
    where: ["B = exp(-I*T2/2)*D", "D = R*exp(I*phi)", "kappa = 3*kappa4 - 40*kappa3^2/3"]
    statement: "Ht = -R^2*(1/2*kappa*R^2 + 1/2*cos(2*phi) + 1/2 - eta)"
    compare_with: H

  - label: eq:resparadim
    kind: tongue
    latex: '0 \leqslant \eta \leqslant 1'
    statement: "0 <= eta <= 1"

  - label: fig:DimereSlidingRP#spring-left
    kind: value
    latex: '\text{the spring constant } 1/4 - \epsilon^2 \eta \text{ is } 0.2375 \ (\eta = 1.25)'
    where: ["K2 = 1/4 - eps^2*eta", "eps = 0.1", "eta = 1.25"]
    statement: "K2 = 0.2375"

  - label: fig:DimereSlidingRP#spring-centre
    kind: value
    latex: '0.245 \ (\eta = 0.5)'
    where: ["K2 = 1/4 - eps^2*eta", "eps = 0.1", "eta = 0.5"]
    statement: "K2 = 0.245"

  - label: fig:DimereSlidingRP#spring-right
    kind: value
    latex: '0.255 \ (\eta = -0.5)'
    where: ["K2 = 1/4 - eps^2*eta", "eps = 0.1", "eta = -0.5"]
    statement: "K2 = 0.255"

  - label: fig:DimereSliding#R0
    kind: reconstruction
    latex: '\phi(0) = Arg(B)\vert_{t = 0} = 0 \text{ and } R(0) = y(0)/(2 \epsilon)'
    where: ["B = R*exp(I*phi)", "phi = 0"]
    at: ["tau = 0"]
    statement: "y = 2*eps*R"
