# Claims of the paper (sec:mathieu, the parametrically forced Duffing oscillator), written
# as printed. The verdicts are computed by `secular verify`; none is written here.
# Format: docs/claims.md.
spec: parametric_duffing.yaml
paper: "Maddi, Coste, Saint Jean, Parametric resonance in a conservative system of coupled nonlinear oscillators"
context:
  variables: [R, phi, Ar, Ai, dAr, dAi]
  constants: [H, average_value]
  ranges:
    delta1: [-0.45, 0.45]
claims:
  - label: eq:amplitudeparametric
    kind: amplitude_equation
    latex: '2 i \frac{\partial A}{\partial T_1} = - \delta_1 A + \frac{1}{2}\overline{A} + 3\vert A \vert^2 A'
    statement: "2*I*diff(A,T1) = -delta1*A + 1/2*conjugate(A) + 3*abs(A)^2*A"

  - label: eq:stabAzero
    kind: linearisation
    latex: '\delta \ddot{A}_r = -\left(\delta_1^2 - \frac{1}{4}\right)\frac{\delta A_r}{4}'
    statement: "diff(dAr,T1,2) = -(delta1^2 - 1/4)*dAr/4"
    where: ["A = Ar + I*Ai"]
    point: ["Ar = 0", "Ai = 0"]
    perturbations: {dAr: Ar, dAi: Ai}

  - label: eq:stabAzero#saddle
    kind: fixed_point
    latex: '\text{the fixed point } A = 0 \text{ is a saddle point for } -1/2 \leqslant \delta_1 \leqslant 1/2'
    where: ["A = Ar + I*Ai"]
    point: ["Ar = 0", "Ai = 0"]
    type: saddle
    ranges: {delta1: [-0.49, 0.49]}

  - label: eq:stabAzero#tongue
    kind: tongue
    latex: '-1/2 \leqslant \delta_1 \leqslant 1/2'
    statement: "-1/2 <= delta1 <= 1/2"

  - label: eq:equaparametric
    kind: change_of_variables
    latex: '\frac{\partial R}{\partial T_1} = - \frac{R}{4} \sin 2 \phi, \quad \frac{\partial \phi}{\partial T_1} = \frac{\delta_1}{2} - \frac{1}{4} \cos 2 \phi - \frac{3}{2}R^2'
    where: ["A = R*exp(I*phi)"]
    statement:
      - "diff(R,T1) = -R/4*sin(2*phi)"
      - "diff(phi,T1) = delta1/2 - 1/4*cos(2*phi) - 3/2*R^2"

  - label: eq:equaparametric#effective-detuning
    kind: identity
    latex: '\text{the nonlinear effective detuning } {\delta_1} - {3}R^2'
    note: "Formalised as: the phase equation is that of the linear problem with delta1 replaced by the effective detuning."
    where: ["A = R*exp(I*phi)", "delta_eff = delta1 - 3*R^2"]
    statement: "diff(phi,T1) = delta_eff/2 - 1/4*cos(2*phi)"

  - label: sec:mathieuamplitude#effective-detuning-half
    kind: identity
    latex: '\text{a finite amplitude induces an effective nonlinear detuning } \delta_1- 3 R^2/2 < \delta_1'
    note: "The same statement as eq:equaparametric#effective-detuning, printed a second time with R^2/2."
    where: ["A = R*exp(I*phi)", "delta_eff = delta1 - 3*R^2/2"]
    statement: "diff(phi,T1) = delta_eff/2 - 1/4*cos(2*phi)"

  - label: eq:lagrangianparametric
    kind: lagrangian
    latex: 'L = i \left(\overline{A} \frac{\partial A}{\partial T_1} - A \frac{\partial \overline{A}}{\partial T_1}\right) + \delta_1 \vert A\vert^2 - \frac{1}{4}\left(A^2 + \overline{A}^2\right) - \frac{3}{2}\vert A \vert^4'
    statement: "L = I*(conjugate(A)*diff(A,T1) - A*diff(conjugate(A),T1)) + delta1*abs(A)^2 - 1/4*(A^2 + conjugate(A)^2) - 3/2*abs(A)^4"

  - label: eq:hamiltonianparametric
    kind: conserved
    latex: 'H = \frac{3}{2}\vert A \vert^4 + \frac{1}{4}\left(A^2 + \overline{A}^2\right) - \delta_1 \vert A\vert^2'
    statement: "H = 3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2"
    compare_with: H

  - label: eq:hamiltonianparametric#polar
    kind: identity
    latex: '\frac{3}{2}\vert A \vert^4 + \frac{1}{4}\left(A^2 + \overline{A}^2\right) - \delta_1 \vert A\vert^2 = R^2\left(\frac{3}{2}R^2 + \frac{1}{2}\cos 2\phi - \delta_1\right)'
    where: ["A = R*exp(I*phi)"]
    statement: "3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2 = R^2*(3/2*R^2 + 1/2*cos(2*phi) - delta1)"

  - label: eq:hamiltonianparametric#from-lagrangian
    kind: lagrangian_quantity
    latex: '\text{Since this lagrangian is time-independent, we readily deduce the conserved quantity } H'
    lagrangian: "I*(conjugate(A)*diff(A,T1) - A*diff(conjugate(A),T1)) + delta1*abs(A)^2 - 1/4*(A^2 + conjugate(A)^2) - 3/2*abs(A)^4"
    quantity: energy
    statement: "H = 3/2*abs(A)^4 + 1/4*(A^2 + conjugate(A)^2) - delta1*abs(A)^2"

  - label: eq:portraitparametric
    kind: solution
    latex: 'R_\pm^2(\phi) = \frac{1}{3} \left\{\delta_1 - \frac{\cos2 \phi}{2} \pm\left[\left(\delta_1 - \frac{\cos2 \phi}{2}\right)^2 + 6 H\right]^{1/2}\right\}'
    note: "The contour lines H = const of the derived Hamiltonian, both branches."
    where: ["A = R*exp(I*phi)"]
    equation: "derived_H = H"
    statement:
      - "R^2 = 1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2))"
      - "R^2 = 1/3*(delta1 - cos(2*phi)/2 - ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2))"

  - label: eq:derivphi
    kind: identity
    latex: '\frac{\partial \phi}{\partial T_1} = \mp \frac{1}{2}\left[\left(\delta_1 - \frac{\cos2 \phi}{2}\right)^2 + 6 H\right]^{1/2} \quad (\text{branch } R_+)'
    where:
      - "A = R*exp(I*phi)"
      - "R = sqrt(1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"
    statement: "diff(phi,T1) = -1/2*((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)"
    ranges: {H: [0.01, 0.3]}

  - label: eq:derivphi#minus
    kind: identity
    latex: '\frac{\partial \phi}{\partial T_1} = \mp \frac{1}{2}\left[\left(\delta_1 - \frac{\cos2 \phi}{2}\right)^2 + 6 H\right]^{1/2} \quad (\text{branch } R_-)'
    where:
      - "A = R*exp(I*phi)"
      - "R = sqrt(1/3*(delta1 - cos(2*phi)/2 - ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"
    statement: "diff(phi,T1) = 1/2*((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)"
    ranges: {H: [-0.02, -0.001], delta1: [0.6, 1.2]}

  - label: eq:derivphi#sign-plus
    kind: sign
    latex: '\partial \phi/\partial T_1 \leqslant 0 \text{ on a branch } R_+(\phi)'
    where:
      - "A = R*exp(I*phi)"
      - "R = sqrt(1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"
    statement: "diff(phi,T1) <= 0"
    ranges: {H: [-0.1, 0.3], delta1: [-1, 1], phi: [-3.14159, 3.14159]}

  - label: eq:derivphi#sign-minus
    kind: sign
    latex: '\partial \phi/\partial T_1 \geqslant 0 \text{ on a branch } R_-(\phi)'
    where:
      - "A = R*exp(I*phi)"
      - "R = sqrt(1/3*(delta1 - cos(2*phi)/2 - ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"
    statement: "diff(phi,T1) >= 0"
    ranges: {H: [-0.1, 0.3], delta1: [-1, 1], phi: [-3.14159, 3.14159]}

  - label: fig:Tonguenonlin#decreasing-phi
    kind: sign
    latex: '\text{For increasing time, they are travelled in the sense of decreasing } \phi'
    note: "The trajectories R_+ through (R0 = 1e-4, phi0 = 0), for delta1 in the tongue."
    where:
      - "A = R*exp(I*phi)"
      - "H = 1e-8*(3/2*1e-8 + 1/2 - delta1)"
      - "R = sqrt(1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"
    statement: "diff(phi,T1) < 0"
    ranges: {delta1: [-0.49, 0.49], phi: [-3.14159, 3.14159]}

  - label: fig:Tonguenonlin#max-increasing
    kind: sign
    latex: '\text{The maximum of the amplitude, } R(\pm\pi/2) \text{ is an increasing function of } \delta_1 \text{ when } \delta_1 \in [-1/2,1/2]'
    note: "R_+(pi/2)^2 on the trajectory through (R0 = 1e-4, phi0 = 0), differentiated in delta1."
    where:
      - "H = 1e-8*(3/2*1e-8 + 1/2 - delta1)"
      - "Rmax2 = 1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2))"
      - "phi = Pi/2"
    constants: [Rmax2]
    statement: "diff(Rmax2,delta1) > 0"
    ranges: {delta1: [-0.5, 0.5]}

  - label: sec:mathieuamplitude#A0-saddle
    kind: fixed_point
    latex: '\text{The fixed point } A = 0 \text{ ... is a saddle when } -1/2 < \delta_1 < 1/2'
    where: ["A = Ar + I*Ai"]
    point: ["Ar = 0", "Ai = 0"]
    type: saddle
    ranges: {delta1: [-0.49, 0.49]}

  - label: sec:mathieuamplitude#A0-node-above
    kind: fixed_point
    latex: '\text{The fixed point } A = 0 \text{ ... a node otherwise } (\delta_1 > 1/2)'
    where: ["A = Ar + I*Ai"]
    point: ["Ar = 0", "Ai = 0"]
    type: node
    ranges: {delta1: [0.51, 2]}

  - label: sec:mathieuamplitude#A0-node-below
    kind: fixed_point
    latex: '\text{The fixed point } A = 0 \text{ ... a node otherwise } (\delta_1 < -1/2)'
    where: ["A = Ar + I*Ai"]
    point: ["Ar = 0", "Ai = 0"]
    type: node
    ranges: {delta1: [-2, -0.51]}

  - label: sec:mathieuamplitude#nodal-point-half-pi
    kind: fixed_point
    latex: '\text{two additional nodal points } [\sqrt{(\delta_1+1/2)/3},\pi/2]'
    where: ["A = R*exp(I*phi)"]
    point: ["R = sqrt((delta1 + 1/2)/3)", "phi = Pi/2"]
    system: [R, phi]
    type: node

  - label: sec:mathieuamplitude#nodal-point-three-half-pi
    kind: fixed_point
    latex: '\text{two additional nodal points } [\sqrt{(\delta_1+1/2)/3},3\pi/2]'
    where: ["A = R*exp(I*phi)"]
    point: ["R = sqrt((delta1 + 1/2)/3)", "phi = 3*Pi/2"]
    system: [R, phi]
    type: node

  - label: sec:mathieuamplitude#H-NP
    kind: identity
    latex: 'H = H_{NP} \equiv -(\delta_1 + 1/2)^2/6'
    where: ["A = R*exp(I*phi)", "R = sqrt((delta1 + 1/2)/3)", "phi = Pi/2"]
    statement: "derived_H = -(delta1 + 1/2)^2/6"

  - label: sec:mathieuamplitude#saddle-point-zero
    kind: fixed_point
    latex: '\text{two additional saddle points } [\sqrt{(\delta_1-1/2)/3},0]'
    where: ["A = R*exp(I*phi)"]
    point: ["R = sqrt((delta1 - 1/2)/3)", "phi = 0"]
    system: [R, phi]
    type: saddle
    ranges: {delta1: [0.55, 2]}

  - label: sec:mathieuamplitude#saddle-point-pi
    kind: fixed_point
    latex: '\text{two additional saddle points } [\sqrt{(\delta_1-1/2)/3},\pi]'
    where: ["A = R*exp(I*phi)"]
    point: ["R = sqrt((delta1 - 1/2)/3)", "phi = Pi"]
    system: [R, phi]
    type: saddle
    ranges: {delta1: [0.55, 2]}

  - label: sec:mathieuamplitude#H-SP
    kind: identity
    latex: 'H = H_{SP} \equiv -(\delta_1 - 1/2)^2/6'
    where: ["A = R*exp(I*phi)", "R = sqrt((delta1 - 1/2)/3)", "phi = 0"]
    statement: "derived_H = -(delta1 - 1/2)^2/6"
    ranges: {delta1: [0.55, 2]}

  - label: sec:mathieuamplitude#effective-detuning-saddle
    kind: identity
    latex: '\text{The saddle points are such that } R^2=(\delta_1-1/2)/3, \text{ which gives an effective detuning of } 1/2'
    where: ["A = R*exp(I*phi)", "R = sqrt((delta1 - 1/2)/3)", "delta_eff = delta1 - 3*R^2"]
    statement: "delta_eff = 1/2"
    ranges: {delta1: [0.55, 2]}

  - label: sec:mathieuamplitude#effective-detuning-nodal
    kind: identity
    latex: '\text{At the nodal points } R^2 = (\delta_1+1/2)/3, \text{ so that the effective detuning is } -1/2'
    where: ["A = R*exp(I*phi)", "R = sqrt((delta1 + 1/2)/3)", "delta_eff = delta1 - 3*R^2"]
    statement: "delta_eff = -1/2"

  - label: fig:compaMathieu#R-max
    kind: solution
    latex: 'R_{max} \approx \sqrt{(2\delta_1+1)/3}, \text{ the maximum amplitude on the separatrix}'
    note: "The separatrix is H = 0; its amplitude is largest at phi = pi/2."
    where: ["A = R*exp(I*phi)", "phi = Pi/2"]
    equation: "derived_H = 0"
    statement: "R = sqrt((2*delta1 + 1)/3)"

  - label: fig:compaMathieu#R0
    kind: value
    latex: 'H = 10^{-4}/6, \ \phi(t = 0) = 0 \text{ thus } R(t = 0) = 8.16\; 10^{-3} \ (\delta_1 = 0.25)'
    where: ["A = R*exp(I*phi)", "phi = 0", "delta1 = 0.25"]
    equation: "derived_H = 1e-4/6"
    unknown: R
    near: "0.008"
    statement: "R = 8.16e-3"

  - label: eq:lagrangienMathieuNL#dHdt
    kind: energy_rate
    latex: '\dd {\cal H}/\dd t = \epsilon u^2 \sin 2 t'
    lagrangian: "diff(u,t)^2/2 - (1 + delta - eps*cos(2*t))*u^2/2 + u^4/4"
    where: ["delta = eps*delta1"]
    constants: [delta, calH]
    statement: "diff(calH,t) = eps*u^2*sin(2*t)"

  - label: eq:derivHamMathieu
    kind: energy_rate
    latex: '\frac{\dd {\cal H}}{\dd t} = 2 \epsilon^2 R^2\left[\sin 2 t + \frac{1}{2}\sin(4 t + 2 \phi) - \frac{1}{2}\sin 2 \phi\right]'
    lagrangian: "diff(u,t)^2/2 - (1 + delta - eps*cos(2*t))*u^2/2 + u^4/4"
    where: ["delta = eps*delta1", "u = 2*R*sqrt(eps)*cos(t + phi)"]
    constants: [delta, calH]
    statement: "diff(calH,t) = 2*eps^2*R^2*(sin(2*t) + 1/2*sin(4*t + 2*phi) - 1/2*sin(2*phi))"

  - label: eq:derivHamMathieumoy
    kind: average
    latex: '\langle \frac{\dd {\cal H}}{\dd t} \rangle \equiv \frac{1}{2 \pi}\int_{-\pi}^{\pi}\frac{\dd {\cal H}}{\dd t} \dd t = - \epsilon^2 R^2 \sin 2 \phi'
    integrand: "2*eps^2*R^2*(sin(2*t) + 1/2*sin(4*t + 2*phi) - 1/2*sin(2*phi))"
    over: t
    statement: "average = -eps^2*R^2*sin(2*phi)"

  - label: eq:derivHamMathieumoy#slow-average
    kind: average
    latex: '\langle \langle \frac{\dd {\cal H}}{\dd t} \rangle\rangle \equiv \frac{1}{2 \pi}\int_{-\pi}^{\pi}\langle \frac{\dd {\cal H}}{\dd t} \rangle \dd \phi = 0 \quad (R = R_+(\phi))'
    note: "The paper labels this equation eq:derivHamMathieumoy as well (a duplicate label)."
    integrand: "-eps^2*R^2*sin(2*phi)"
    where: ["R = sqrt(1/3*(delta1 - cos(2*phi)/2 + ((delta1 - cos(2*phi)/2)^2 + 6*H)^(1/2)))"]
    over: phi
    statement: "average = 0"

  - label: sec:mathieuenergy#gain
    kind: sign
    latex: '\text{let us begin with } \phi = \pi. \text{ As time increases, the phase decreases and the amplitude increases up to its maximum ... at } \phi = \pi/2'
    where: ["A = R*exp(I*phi)"]
    statement: "diff(R,T1) > 0"
    ranges: {phi: [1.5708, 3.14159], R: [0.01, 1]}

  - label: sec:mathieuenergy#restitution
    kind: sign
    latex: '\text{In the next quarter period ... the amplitude decreases, } 2\phi \in [0,\pi]'
    where: ["A = R*exp(I*phi)"]
    statement: "diff(R,T1) < 0"
    ranges: {phi: [0.0001, 1.5707], R: [0.01, 1]}
