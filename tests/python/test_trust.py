#!/usr/bin/python3
"""`import secular` from several threads, and Ctrl-C inside a call (issue 21: N25, N27).

    test_trust.py

Run from the source root with PYTHONPATH naming build/python. Each case runs in a child
interpreter, so that a crash (the N25 reproducer died of SIGSEGV) fails the case instead of
ending the run.
"""

import glob
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

TEXTBOOK = "tests/specs/textbook/"

THREADS = r"""
import json, secular, sys, threading
T = "tests/specs/textbook/"
names = ("duffing_fifth_order.yaml", "mathieu_first_tongue.yaml", "van_der_pol_third_order.yaml")
def timeless(x):  # the JSON without its timings ("seconds" per order)
    if isinstance(x, dict): return {k: timeless(v) for k, v in x.items() if k != "seconds"}
    if isinstance(x, list): return [timeless(v) for v in x]
    return x
alone = {n: (timeless(secular.derive(secular.load(T + n)).json), timeless(secular.analyze(secular.load(T + n)).json)) for n in names}
results, errors = [], []
def work(name):
    try:
        for _ in range(3):
            # a new study each time: the last one is freed (by Python, in this thread) while
            # the other threads are inside the engine
            d = timeless(secular.derive(secular.load(T + name)).json)
            a = timeless(secular.analyze(secular.load(T + name)).json)
            results.append((name, d == alone[name][0], a == alone[name][1]))
    except Exception as e:
        errors.append(repr(e))
threads = [threading.Thread(target=work, args=(n,)) for n in names]
for t in threads: t.start()
for t in threads: t.join()
print(json.dumps({"results": results, "errors": errors}))
"""

SHARED = r"""
import secular, threading
T = "tests/specs/textbook/"
for name in ("van_der_pol.yaml", "damped_linear.yaml", "forced_duffing.yaml"):
    for _ in range(3):
        s = secular.load(T + name)
        threads = [threading.Thread(target=f, args=(s,)) for f in (secular.derive, secular.analyze, secular.derive, secular.analyze)]
        for t in threads: t.start()
        for t in threads: t.join()
print("no crash")
"""

CERTIFY = r"""
import secular, signal, sys
s = secular.load(sys.argv[1])
print("start", flush=True)
try:
    secular.certify(s)
    print("completed", flush=True)
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
print("handler restored:", signal.getsignal(signal.SIGINT) is signal.default_int_handler, flush=True)
secular.derive(s)  # the interruption is spent: the next call runs
print("derive after", flush=True)
"""


class Threads(unittest.TestCase):
    def test_three_threads_derive_and_analyze_as_one_thread_does(self):
        # N25: the module released the GIL with no lock of its own; GiNaC is not thread-safe.
        done = subprocess.run([sys.executable, "-c", THREADS], capture_output=True, text=True, timeout=600)
        self.assertEqual(done.returncode, 0, "exit %d (a negative number is a signal)\n%s" % (done.returncode, done.stderr[-2000:]))
        import json
        out = json.loads(done.stdout.strip().splitlines()[-1])
        self.assertEqual(out["errors"], [])
        self.assertEqual(len(out["results"]), 9)
        for name, same_derivation, same_analysis in out["results"]:
            self.assertTrue(same_derivation and same_analysis, name)


    def test_four_threads_on_one_study(self):
        # One study's derivation is made once, by whichever thread comes first (before: SIGSEGV
        # 3 runs of 3, the second thread freeing the first one's derivation under it).
        done = subprocess.run([sys.executable, "-c", SHARED], capture_output=True, text=True, timeout=600)
        self.assertEqual(done.returncode, 0, "exit %d (a negative number is a signal)\n%s" % (done.returncode, done.stderr[-2000:]))
        self.assertIn("no crash", done.stdout)


class CtrlC(unittest.TestCase):
    def test_sigint_during_the_compile_of_certify_stops_it_and_raises_keyboard_interrupt(self):
        # N27: the compile went on to its end (1.0-1.5 s) and kept its library.
        d = tempfile.mkdtemp()
        try:
            with open(TEXTBOOK + "damped_linear.yaml") as f:
                spec = f.read()
            spec = spec.replace("title: Weakly damped linear oscillator", "title: trust N27 %d" % os.getpid())
            with open(d + "/s.yaml", "w") as f:
                f.write(spec)
            env = dict(os.environ, XDG_CACHE_HOME=d + "/cache")
            p = subprocess.Popen([sys.executable, "-c", CERTIFY, d + "/s.yaml"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                 env=env, start_new_session=True, text=True,
                                 preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
            self.assertEqual(p.stdout.readline().strip(), "start")
            # The compiler at work: its folder exists.
            deadline = time.time() + 120
            while not glob.glob(d + "/cache/secular/*.tmp-*") and time.time() < deadline and p.poll() is None:
                time.sleep(0.02)
            self.assertTrue(glob.glob(d + "/cache/secular/*.tmp-*"), "no compilation seen")
            time.sleep(0.3)
            sent = time.time()
            os.killpg(p.pid, signal.SIGINT)
            line = p.stdout.readline().strip()
            elapsed = time.time() - sent
            p.wait(timeout=60)
            out, err = p.stdout.read(), p.stderr.read()  # not communicate(): it would miss what readline() buffered
            p.stdout.close()
            p.stderr.close()
            self.assertEqual(line, "KeyboardInterrupt", err)
            self.assertLess(elapsed, 1.0, "KeyboardInterrupt %.2f s after SIGINT" % elapsed)
            self.assertIn("handler restored: True", out)
            self.assertIn("derive after", out)
            self.assertEqual(p.returncode, 0, err)
            self.assertEqual(glob.glob(d + "/cache/secular/*"), [], "a library or work folder was left")
            print("KeyboardInterrupt %.2f s after SIGINT" % elapsed, file=sys.stderr)
        finally:
            shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
