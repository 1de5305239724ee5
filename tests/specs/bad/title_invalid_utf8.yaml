# The title holds ED A0 80, a UTF-16 surrogate (invalid UTF-8): derive --format json threw in
# nlohmann::json (internal error, issue 13's F_title_invalid_utf8_json). Exit 2 at the title.
name: duffing
title: "Free Duffing oscillator í € first order"
equations:
  u: "-u - eps*u^3"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
