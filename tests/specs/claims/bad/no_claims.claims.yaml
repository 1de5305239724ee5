spec: ../../../../derivations/parametric_duffing.yaml
