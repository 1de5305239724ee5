# Two documents.
spec: ../../../../derivations/parametric_duffing.yaml
paper: x
claims: []
---
spec: y
