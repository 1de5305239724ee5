# order: 99999999999999999999 passed the loader and threw std::stoi's out_of_range in the verifier
# ("internal error: ... stoi", issue 13's claims_order_stoi). Refused at its line (7), exit 2.
spec: ../../../../derivations/parametric_duffing.yaml
claims:
  - label: eq:pendulum#taylor
    kind: taylor
    order: 99999999999999999999
    statement: "diff(u,t,2) = -u"
