# Forced Duffing oscillator, primary resonance (forced_duffing)
# Maple output of `secular analyze tests/specs/textbook/forced_duffing.yaml --format maple` (secular 0.1.0)
# D is written D_
real_symbols := [R, T1, a, alpha, k, mu, phi, sigma]:

flow := [
  Diff(A, T1) = -A*mu - 1/4*I*k*exp(I*T1*sigma) + 3/2*I*A^2*alpha*conjugate(A)
]:

real_states := []:

autonomous := [
  Diff(D_, T1) = -1/4*I*k - D_*mu - I*D_*sigma + 3/2*I*D_^2*alpha*conjugate(D_)
]:

polar := [
  Diff(R, T1) = -R*mu - 1/4*k*sin(phi),
  Diff(phi, T1) = -1/4*k*cos(phi)/R - sigma + 3/2*R^2*alpha
]:

invariants := []:

fixed_points := [
  table(["R" = 0.47628826714652667, "a" = 0.95257653429305333, "phi" = -1.879998882609722, "trace" = -1.0, "determinant" = 0.16681125895278381])
]:

frequency_response := [
  -1/4*k^2 + a^2*mu^2 + a^2*sigma^2 - 3/4*a^4*alpha*sigma + 9/64*a^6*alpha^2 = 0
]:

limit_cycles := []:

tongues := []:
