# Parameter names that are C++ keywords of recent standards, alternative tokens and macros of
# the C library, a small parameter and a spec name that are macros too: each is a fine name in
# a spec; the generated C++ must rename them (and still compile).
name: errno
title: Damped linear oscillator with its parameters named as C++ keywords and macros
small: M_PI
parameters: [decltype, noexcept, static_assert, thread_local, co_await, requires, concept, consteval, char8_t,
             wchar_t, typeid, bitand, compl, not_eq, dynamic_cast, EOF, NAN, INFINITY, HUGE_VAL, RAND_MAX,
             secular, Parameters, GeneratedSystem, decltype_, EOF_]
equations:
  u: "-u - 2*M_PI*(decltype + noexcept + static_assert + thread_local + co_await + requires + concept + consteval + char8_t + wchar_t + typeid + bitand + compl + not_eq + dynamic_cast + EOF + NAN + INFINITY + HUGE_VAL + RAND_MAX + secular + Parameters + GeneratedSystem + decltype_ + EOF_)*diff(u,t)"
expansion:
  u: "u0 + M_PI*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
