# A stray comma opens a line (yaml-cpp 0.7's LoadAll would loop forever on this).
, name: duffing
equations:
  u: "-u - u^3"
