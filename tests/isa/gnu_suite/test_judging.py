#!/usr/bin/env python3
"""CTest isa_gnu_suite_judging: run_suite.py --expected-failures judges by name.

1. judge_by_name() on made-up results: an unlisted failure, a listed test that
   passes and a listed name the suite lacks are each a problem; a listed
   failure and an unlisted pass are not.
2. run_suite.py on two real tests (--filter): a memory-DMA test (fails on
   orgsim-run) and a0.s (passes). With the committed list: exit 0. With a list
   lacking the DMA test: exit 1, "unexpected FAIL". With a list naming a0.s:
   exit 1, "expected failure now passes".
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import run_suite  # noqa: E402

failures = 0


def check(ok, what):
    global failures
    print("%s: %s" % ("ok  " if ok else "FAIL", what))
    failures += not ok


class FakeTest:
    def __init__(self, name):
        self.name = name


def fake_judging():
    tests = [FakeTest(n) for n in ("a.s", "b.s", "c.S", "d.c", "e.s")]
    results = {"a.s": ("PASS", ""), "b.s": ("FAIL", "status 1"), "c.S": ("XFAIL", "x"),
               "d.c": ("PASS", ""), "e.s": ("UNSUPPORTED", "exit status 77")}
    p = run_suite.judge_by_name(tests, results, ["b.s", "c.S"], False, "list")
    check(p == ["unexpected UNSUPPORTED: e.s  (exit status 77)"],
          "an unlisted UNSUPPORTED is a problem, listed FAIL/XFAIL are not: %r" % p)
    p = run_suite.judge_by_name(tests, results, ["b.s", "c.S", "e.s", "d.c"], False, "list")
    check(p == ["expected failure now passes: d.c (PASS; remove it from list)"],
          "a listed test that passes is a problem: %r" % p)
    p = run_suite.judge_by_name(tests, results, ["c.S", "e.s"], False, "list")
    check(p == ["unexpected FAIL: b.s  (status 1)"], "an unlisted FAIL is a problem: %r" % p)
    p = run_suite.judge_by_name(tests, results, ["b.s", "c.S", "e.s", "zz.s"], False, "list")
    check(p == ["listed in list but not in the suite: zz.s"],
          "a listed name the suite lacks is a problem: %r" % p)
    p = run_suite.judge_by_name(tests, results, ["b.s", "c.S", "e.s", "zz.s"], True, "list")
    check(p == [], "with --filter, names outside the selection are not checked: %r" % p)


def real_run(args, listed, work):
    lst = os.path.join(work, "list.txt")
    with open(lst, "w") as f:
        f.write("# test list\n" + "".join(n + "\n" for n in listed))
    cmd = [sys.executable, os.path.join(HERE, "run_suite.py"), "--sim", args.sim,
           "--toolchain-dir", args.toolchain_dir, "--build-dir", args.build_dir, "--jobs", "2",
           "--filter", r"^(mdma-8bit-1d\.c|a0\.s)$", "--expected-failures", lst]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=240)
    return p.returncode, p.stdout + p.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sim", required=True)
    ap.add_argument("--toolchain-dir", required=True)
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--expected-failures", required=True, help="the committed list")
    args = ap.parse_args()
    fake_judging()
    committed = run_suite.read_expected_failures(args.expected_failures)
    check("mdma-8bit-1d.c" in committed and "a0.s" not in committed,
          "the committed list names mdma-8bit-1d.c and not a0.s")
    with tempfile.TemporaryDirectory() as work:
        rc, out = real_run(args, committed, work)
        check(rc == 0 and "\n1 passed, " in out,
              "committed list, a0.s + mdma-8bit-1d.c: exit 0 (got %d)\n%s" % (rc, out))
        rc, out = real_run(args, [n for n in committed if n != "mdma-8bit-1d.c"], work)
        check(rc == 1 and re.search(r"unexpected \S+: mdma-8bit-1d\.c", out),
              "list without mdma-8bit-1d.c: exit 1, unexpected FAIL (got %d)\n%s" % (rc, out))
        rc, out = real_run(args, committed + ["a0.s"], work)
        check(rc == 1 and "expected failure now passes: a0.s" in out,
              "list with a0.s: exit 1, reported as passing (got %d)\n%s" % (rc, out))
    print("%s" % ("FAILED" if failures else "all checks hold"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
