#!/usr/bin/python3
"""The export formats of `secular derive` and `secular analyze`, end to end.

    test_formats.py sympy SECULAR       the SymPy file of each spec below loads in Python as it
                                        is, and every expression in it equals the JSON's
                                        (parsed with sympy's parse_expr, convert_xor) at random
                                        points; of analyze, every key of the JSON is there
                                        with an equal value (json_keys.py)
    test_formats.py golden SECULAR      Mathematica and Maple against tests/golden/ (neither
                                        system is available here), and a structural check of
                                        every spec's output: balanced brackets, no `**`, no
                                        lower-case function calls in Mathematica
    test_formats.py latex SECULAR       --format latex --standalone compiles with pdflatex

Run from the source root. Exit status 77 (CTest's SKIP_RETURN_CODE) when sympy or pdflatex
is missing. SECULAR_UPDATE_GOLDEN=1 rewrites the golden files.
"""

import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

SPECS = [
    "derivations/parametric_duffing.yaml",
    "derivations/dimer_well.yaml",
    "derivations/dimer_sliding.yaml",
    "tests/specs/textbook/forced_duffing.yaml",
    "tests/specs/textbook/van_der_pol.yaml",
    "tests/specs/textbook/damped_mathieu.yaml",
    "tests/specs/textbook/internal_resonance.yaml",
    "tests/specs/textbook/pendulum.yaml",
    "tests/specs/textbook/duffing_second_order.yaml",
]
# (command, spec, format) -> tests/golden/<spec name>.<command>.<m|mpl>
GOLDEN = [(c, s) for c in ("derive", "analyze")
          for s in ("derivations/parametric_duffing.yaml", "tests/specs/textbook/forced_duffing.yaml")]
SKIP = 77


def run(secular, *args):
    done = subprocess.run([secular, *args], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("FAIL: secular %s exited %d: %s" % (" ".join(args), done.returncode, done.stderr))
    return done.stdout


# ---- sympy ---------------------------------------------------------------------------------

def load_script(text):
    names = {}
    exec(compile(text, "<sympy output>", "exec"), names)  # the output must run as it is
    return names


def check_derive(sympy, secular, spec):
    """Every expression of the SymPy file equal to the JSON's (json_keys.py's comparison)."""
    import json_keys
    names = load_script(run(secular, "derive", spec, "--format", "sympy"))
    data = json.loads(run(secular, "derive", spec, "--format", "json"))
    symbols = {v.name: v for v in names.values() if isinstance(v, sympy.Symbol)}
    parse = lambda text: json_keys.parse(text, symbols)
    equations = names["amplitude_equations"]
    assert len(equations) == len(data["amplitude_equations"]), spec
    count = 0
    try:
        for eq, entry in zip(equations, data["amplitude_equations"]):
            assert isinstance(eq.lhs, sympy.Derivative), (spec, eq)
            assert str(eq.lhs.args[0]) == entry["amplitude"] and str(eq.lhs.args[1][0]) == entry["timescale"], (spec, eq)
            json_keys.same_expression(eq.rhs, parse(entry["rhs"]), spec + " d%s/d%s" % (entry["amplitude"], entry["timescale"]))
            count += 1
        for section in ("corrections", "leading", "rotor_rates"):
            assert sorted(names[section]) == sorted(data[section]), (spec, section)
            for key, text in data[section].items():
                value = names[section][key]
                json_keys.same_expression(value.rhs if isinstance(value, sympy.Eq) else value, parse(text), spec + " " + key)
                count += 1
    except json_keys.Mismatch as e:
        sys.exit("FAIL: %s" % e)
    return count


def check_analyze(sympy, secular, spec):
    """Every key of the JSON, in the SymPy file (json_keys.py): nothing the JSON has is dropped."""
    import json_keys
    names = load_script(run(secular, "analyze", spec, "--format", "sympy"))
    data = json.loads(run(secular, "analyze", spec, "--format", "json"))
    symbols = {v.name: v for v in names.values() if isinstance(v, sympy.Symbol)}
    try:
        return json_keys.analysis(lambda name: names[name], data, symbols, spec)
    except json_keys.Mismatch as e:
        sys.exit("FAIL: %s" % e)


def sympy_test(secular):
    try:
        import sympy
    except ImportError:
        print("SKIP: no sympy for", sys.executable)
        return SKIP
    total = 0
    for spec in SPECS:
        n = check_derive(sympy, secular, spec) + check_analyze(sympy, secular, spec)
        print("%-50s %3d expressions equal the JSON's" % (spec, n))
        total += n
    print("ok: %d expressions of %d specs" % (total, len(SPECS)))
    return 0


# ---- Mathematica and Maple -------------------------------------------------------------------

def without_version(text):
    # The second line names the command and the tool's version: not part of the comparison.
    lines = text.splitlines(keepends=True)
    return "".join(lines[:1] + lines[2:])


def balanced(text, where, pairs):
    stack = []
    closing = {c: o for o, c in pairs}
    in_string = False
    for i, ch in enumerate(text):
        if ch == '"':
            in_string = not in_string
        if in_string:
            continue
        if ch in (o for o, _ in pairs):
            stack.append(ch)
        elif ch in closing:
            if not stack or stack.pop() != closing[ch]:
                sys.exit("FAIL: %s: unbalanced %r at offset %d" % (where, ch, i))
    if stack:
        sys.exit("FAIL: %s: %s left open" % (where, "".join(stack)))


def code_of(text, opener, closer):
    """The text without its comments."""
    out, rest = [], text
    while opener in rest:
        before, _, after = rest.partition(opener)
        out.append(before)
        rest = after.partition(closer)[2]
    out.append(rest)
    return "".join(out)


def structure(text, fmt, where):
    import re
    if fmt == "mathematica":
        code = code_of(text, "(*", "*)")
        balanced(code, where, [("(", ")"), ("[", "]"), ("{", "}")])
        code = re.sub(r'"[^"]*"', '""', code)  # keys such as "c_theta" are strings
        for bad in ("**", "conjugate(", "exp(", "sqrt(", "sin(", "cos(", "Rational(", "_", ":="):
            if bad in code:
                sys.exit("FAIL: %s: %r in Mathematica" % (where, bad))
        if re.search(r"\b[a-z]\w*\(", code):
            sys.exit("FAIL: %s: a lower-case function call in Mathematica: %s" % (where, re.search(r"\b[a-z]\w*\(", code).group()))
        # every statement ends with a semicolon
        if code.strip() and not code.strip().endswith(";"):
            sys.exit("FAIL: %s: does not end with ;" % where)
    else:
        code = "\n".join(line for line in text.splitlines() if not line.startswith("#"))
        balanced(code, where, [("(", ")"), ("[", "]")])
        for bad in ("**", "Rational(", "Conjugate[", "Exp[", "=="):
            if bad in code:
                sys.exit("FAIL: %s: %r in Maple" % (where, bad))
        statements = [s for s in code.split(":\n") if s.strip()]
        for s in statements:
            if ":=" not in s:
                sys.exit("FAIL: %s: a statement that is not an assignment: %s" % (where, s[:60]))


def golden_test(secular):
    here = os.path.join("tests", "golden")
    update = os.environ.get("SECULAR_UPDATE_GOLDEN") == "1"
    for fmt, ext in (("mathematica", "m"), ("maple", "mpl")):
        for spec in SPECS:
            for command in ("derive", "analyze"):
                structure(run(secular, command, spec, "--format", fmt), fmt, "%s %s %s" % (command, spec, fmt))
        for command, spec in GOLDEN:
            name = os.path.splitext(os.path.basename(spec))[0]
            path = os.path.join(here, "%s.%s.%s" % (name, command, ext))
            text = run(secular, command, spec, "--format", fmt)
            if update:
                with open(path, "w") as f:
                    f.write(text)
                print("wrote", path)
                continue
            with open(path) as f:
                expected = f.read()
            # Byte for byte but the version line: the order of terms is the tool's own
            # (symbolic/algebra/canonical_order.h), the same on every run and every build.
            if without_version(text) != without_version(expected):
                sys.exit("FAIL: %s %s --format %s differs from %s (SECULAR_UPDATE_GOLDEN=1 rewrites it)" % (command, spec, fmt, path))
    print("ok: Mathematica and Maple of %d specs well formed; %d golden files match" % (len(SPECS), 2 * len(GOLDEN)))
    return 0


# ---- LaTeX --------------------------------------------------------------------------------------

def latex_test(secular):
    pdflatex = shutil.which("pdflatex")
    if pdflatex is None:
        print("SKIP: no pdflatex (texlive-latex-base)")
        return SKIP
    with tempfile.TemporaryDirectory() as tmp:
        for spec in SPECS:
            for command in ("derive", "analyze"):
                text = run(secular, command, spec, "--format", "latex", "--standalone")
                assert text.startswith("\\documentclass") and "\\end{document}" in text, spec
                name = "%s-%s" % (os.path.splitext(os.path.basename(spec))[0], command)
                with open(os.path.join(tmp, name + ".tex"), "w") as f:
                    f.write(text)
                done = subprocess.run([pdflatex, "-interaction=nonstopmode", "-halt-on-error", name + ".tex"], cwd=tmp,
                                      capture_output=True, text=True)
                if done.returncode != 0 or not os.path.exists(os.path.join(tmp, name + ".pdf")):
                    errors = [l for l in done.stdout.splitlines() if l.startswith("!")]
                    sys.exit("FAIL: pdflatex on secular %s %s --format latex --standalone: %s" % (command, spec, errors[:3]))
        print("ok: pdflatex compiles the standalone LaTeX of %d specs (derive and analyze)" % len(SPECS))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("sympy", "golden", "latex"):
        sys.exit(__doc__)
    test = {"sympy": sympy_test, "golden": golden_test, "latex": latex_test}[sys.argv[1]]
    sys.exit(test(os.path.abspath(sys.argv[2])))
