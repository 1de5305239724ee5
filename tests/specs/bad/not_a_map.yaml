# The top level is a list, not a map of keys.
- name: duffing
- equations: {u: "-u - u^3"}
