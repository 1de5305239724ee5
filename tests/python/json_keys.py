"""Key by key: an analysis as SymPy objects (the --format sympy file, or secular.analyze's
Analysis) against the JSON of `secular analyze --format json`. Every key of the JSON must be
found, with an equal value: expressions equal at random points, names and classifications
equal as text, stabilities as True/False/None, numbers to 1e-12. A key of the JSON with no
counterpart fails ("dropped"), so that what the JSON gains the exports must gain too.

Used by test_formats.py (the SymPy file) and test_module.py (the Python objects).
"""

import random

import sympy
from sympy.parsing.sympy_parser import convert_xor, parse_expr, standard_transformations


class Mismatch(AssertionError):
    pass


def parse(text, symbols):
    return parse_expr(text, local_dict=dict(symbols), transformations=standard_transformations + (convert_xor,))


def same_expression(a, b, where):
    """a == b at three random points (complex amplitudes, real parameters and times)."""
    a, b = sympy.sympify(a), sympy.sympify(b)
    difference = a - b
    free = a.free_symbols | b.free_symbols
    rng = random.Random(7)
    for _ in range(3):
        point = {}
        for s in free:
            point[s] = rng.uniform(0.3, 1.3) if s.is_real else complex(rng.uniform(-1, 1), rng.uniform(-1, 1))
        value = complex(difference.subs(point).evalf(30))
        scale = 1 + abs(complex(b.subs(point).evalf(30)))
        if abs(value) > 1e-12 * scale:
            raise Mismatch("%s: %s differs from the JSON's %s by %s" % (where, a, b, value))


def compare(value, expected, symbols, where):
    """The SymPy side `value` against the JSON's `expected`, recursively; returns the number of
    leaves compared."""
    if isinstance(expected, dict):
        if not isinstance(value, dict):
            raise Mismatch("%s: a %s where the JSON has an object" % (where, type(value).__name__))
        if set(value) != set(expected):
            raise Mismatch("%s: keys %s, the JSON's %s (dropped: %s)" % (where, sorted(value), sorted(expected),
                                                                       sorted(set(expected) - set(value))))
        return sum(compare(value[k], expected[k], symbols, "%s.%s" % (where, k)) for k in expected)
    if isinstance(expected, list):
        if not isinstance(value, (list, tuple)) or len(value) != len(expected):
            raise Mismatch("%s: %r where the JSON has a list of %d" % (where, value, len(expected)))
        return sum(compare(v, e, symbols, "%s[%d]" % (where, i)) for i, (v, e) in enumerate(zip(value, expected)))
    if expected is None or isinstance(expected, bool):
        if value is not expected:
            raise Mismatch("%s: %r, the JSON's %r" % (where, value, expected))
        return 1
    if isinstance(expected, (int, float)):
        if isinstance(value, bool) or abs(complex(value) - expected) > 1e-12 * (1 + abs(expected)):
            raise Mismatch("%s: %r, the JSON's %r" % (where, value, expected))
        return 1
    # a string: text, an expression, or a condition "c >= 0"
    if isinstance(value, str):
        if value != expected:
            raise Mismatch("%s: %r, the JSON's %r" % (where, value, expected))
        return 1
    if isinstance(value, sympy.GreaterThan):
        if not expected.endswith(" >= 0"):
            raise Mismatch("%s: a condition where the JSON has %r" % (where, expected))
        same_expression(value.lhs - value.rhs, parse(expected[:-len(" >= 0")], symbols), where)
        return 1
    if isinstance(value, sympy.Symbol) and value.name == expected:
        return 1
    same_expression(value, parse(expected, symbols), where)
    return 1


def derivatives(equations, entries, name_key, rhs_key, symbols, where):
    """A list of Eq(Derivative(X, T), rhs) against the JSON's [{name_key: X, rhs_key: rhs}]."""
    if len(equations) != len(entries):
        raise Mismatch("%s: %d equations, the JSON's %d" % (where, len(equations), len(entries)))
    for eq, entry in zip(equations, entries):
        if str(eq.lhs.args[0]) != entry[name_key]:
            raise Mismatch("%s: d%s where the JSON has %s" % (where, eq.lhs.args[0], entry[name_key]))
        same_expression(eq.rhs, parse(entry[rhs_key], symbols), "%s %s" % (where, entry[name_key]))
    return len(entries)


def analysis(get, data, symbols, where):
    """`get(name)` the SymPy side's section (an attribute or the file's variable; KeyError when
    missing), `data` the JSON. Returns the number of values compared."""
    count = 0
    for key, expected in data.items():
        at = "%s %s" % (where, key)
        if key == "name":
            continue  # the document's title (the first line of the file)
        if key in ("flow", "autonomous"):
            count += derivatives(get(key), expected, "amplitude", "rhs", symbols, at)
        elif key == "polar":
            count += derivatives(get(key), expected, "variable", "rhs", symbols, at)
        elif key == "real_states":
            count += derivatives(get("real_states"), expected, "state", "rhs", symbols, at)
            polar = [e for e in expected if "polar_rhs" in e]
            count += derivatives(get("real_states_polar"), polar, "state", "polar_rhs", symbols, at + " polar_rhs")
        elif key == "reduced":
            count += derivatives(get("reduced"), expected["equations"], "variable", "rhs", symbols, at)
            count += compare(get("reduced_theta_coefficients"), expected["theta_coefficients"], symbols, at)
            if "chi_equations" in expected:
                count += derivatives(get("reduced_chi_equations"), expected["chi_equations"], "variable", "rhs", symbols, at)
            unknown = set(expected) - {"equations", "theta_coefficients", "chi_equations"}
            if unknown:
                raise Mismatch("%s: dropped %s" % (at, sorted(unknown)))
        elif key == "invariants":
            invariants, origins = get("invariants"), get("invariant_origins")
            if sorted(invariants) != sorted(i["name"] for i in expected):
                raise Mismatch("%s: %s, the JSON's %s" % (at, sorted(invariants), [i["name"] for i in expected]))
            for inv in expected:
                same_expression(invariants[inv["name"]].rhs, parse(inv["expression"], symbols), at + " " + inv["name"])
                count += 1 + compare(origins[inv["name"]], {k: v for k, v in inv.items() if k not in ("name", "expression")},
                                     symbols, at + " " + inv["name"])
        elif key == "tongues":
            tongues = get(key)
            count += compare(tongues, expected, symbols, at)
        else:
            try:
                value = get(key)
            except (KeyError, AttributeError):
                raise Mismatch("%s: dropped (no such section)" % at)
            count += compare(value, expected, symbols, at)
    return count
