# Aliases that stand for 930000 nodes, under the limit of a million: the check for duplicate
# keys walked every one of them (40 ms of CPU in Release, over 10 s in the fuzz build: found by
# scripts/fuzz as a timeout); now it visits each list once. Then the unknown key is found.
name: many
equations:
  u: "-u"
expansion:
  u: "eps*u1"
timescales: [T0, T1]
leading:
  u1: {oscillator: 1, amplitude: A}
l0: &a0 [x,x,x,x,x,x,x,x,x,x]
l1: &a1 [*a0,*a0,*a0,*a0,*a0,*a0,*a0,*a0,*a0,*a0]
l2: &a2 [*a1,*a1,*a1,*a1,*a1,*a1,*a1,*a1,*a1,*a1]
l3: &a3 [*a2,*a2,*a2,*a2,*a2,*a2,*a2,*a2,*a2,*a2]
l4: &a4 [*a3,*a3,*a3,*a3,*a3,*a3,*a3,*a3,*a3,*a3]
l5: &a5 [*a4,*a4,*a4,*a4,*a4,*a4,*a4,*a3,*a3,*a3]
