#!/usr/bin/env python3
"""Runs the GNU simulator's Blackfin test suite (gdb sim/testsuite/bfin)
against a simulator command, building each test the way the suite's own
DejaGnu harness does (sim/testsuite/lib/sim-defs.exp, bfin/allinsn.exp):

  .s  bfin-elf-as <as opts> -I<suite> -o T.o T.s;  bfin-elf-ld <ld opts> -o T.x T.o
  .S  bfin-elf-gcc T.S -Wa,<as opts> -Wa,-I<suite> -I<suite> -c -o T.o;  bfin-elf-ld ...
  .c  bfin-elf-gcc T.c -Wa,<as opts> -Wa,-I<suite> -Wl,<ld opts> <cc opts> -I<suite> -o T.x

and judging the run as the harness does: exit status must equal `# status:`
(default 0) and the combined stdout+stderr must match `# output:` (a Tcl
glob, default "pass\\n"); exit status 77 means unsupported. `# xfail:` tests
that fail count as expected failures.

Built programs are cached in the build directory, keyed by the source, the
suite's include files and the build commands.

Ends with a line "N passed, N failed, N skipped".

With --expected-failures FILE the run is judged by name: FILE lists the tests
expected not to pass (one name a line, `#` comments); any other test that does
not pass (FAIL, XFAIL, UNSUPPORTED, UNTESTED) fails the run, whatever the
count, and so does a listed test that passes (the list must be kept true) or a
listed name the suite does not have.
"""

import argparse
import concurrent.futures
import hashlib
import os
import re
import shlex
import shutil
import subprocess
import sys

OPTION_RE = re.compile(r"^#[ \t]*([a-zA-Z]*)\(?([^):]*)\)?[ \t]*:[ \t]*(.*?)[ \t]*$")
KNOWN_OPTIONS = {"as", "ld", "cc", "progopts", "progos", "requires", "sim", "status", "output",
                 "mach", "timeout", "xerror", "xfail", "kfail"}


def toolchain_dir():
    if os.environ.get("ORGSIM_TOOLCHAIN_DIR"):
        return os.environ["ORGSIM_TOOLCHAIN_DIR"]
    cache = os.environ.get("ORGSIM_CACHE", os.path.expanduser("~/.cache/orgsim"))
    return os.path.join(cache, "toolchain")


def default_suite_dir():
    installed = os.path.join(toolchain_dir(), "share", "orgsim", "gdb-testsuite", "bfin")
    if os.path.isdir(installed):
        return installed
    ref = os.environ.get("REF")
    if ref and os.path.isdir(os.path.join(ref, "gdb-13.1/sim/testsuite/bfin")):
        return os.path.join(ref, "gdb-13.1/sim/testsuite/bfin")
    cache = os.path.expanduser("~/.cache/orgsim")
    if os.path.isdir(cache):
        for name in sorted(os.listdir(cache)):
            cand = os.path.join(cache, name, "tree", "gdb-13.1/sim/testsuite/bfin")
            if os.path.isdir(cand):
                return cand
    return installed


def slurp_options(path):
    """Option lines as sim-defs.exp's slurp_options reads them: arbitrary
    lines until the first option, then options until the first other line."""
    opts = []
    seen = False
    with open(path, errors="replace") as f:
        for line in f:
            line = line.strip()
            m = OPTION_RE.match(line)
            if m:
                opts.append((m.group(1), m.group(2).strip(), m.group(3)))
                seen = True
            elif seen:
                break
    return opts


def tcl_glob_to_regex(pattern):
    """Tcl `string match` semantics: * ? [chars] and backslash escapes."""
    out = []
    i = 0
    while i < len(pattern):
        c = pattern[i]
        if c == "*":
            out.append(".*")
        elif c == "?":
            out.append(".")
        elif c == "\\" and i + 1 < len(pattern):
            i += 1
            out.append(re.escape(pattern[i]))
        elif c == "[":
            j = pattern.find("]", i + 1)
            if j < 0:
                out.append(re.escape(c))
            else:
                body = pattern[i + 1:j]
                out.append("[" + body.replace("\\", "\\\\") + "]")
                i = j
        else:
            out.append(re.escape(c))
        i += 1
    return re.compile("".join(out) + r"\Z", re.S)


class Test:
    def __init__(self, path):
        self.path = path
        self.name = os.path.basename(path)
        self.opts = {k: "" for k in KNOWN_OPTIONS}
        self.opts["status"] = "0"
        self.opts["xerror"] = "no"
        self.error = None
        seen_output = False
        for name, machs, value in slurp_options(path):
            if name not in KNOWN_OPTIONS:
                self.error = "unknown option %s" % name
                continue
            if machs and "bfin" not in machs.split():
                continue
            if name == "output":
                value = self.opts["output"] + value
                seen_output = True
            elif name in ("xfail", "kfail"):
                value = (self.opts[name] + " " + value).strip()
            self.opts[name] = value
        if not seen_output:
            self.opts["output"] = "pass\n" if self.opts["xerror"] == "no" else "fail\n"
        self.opts["output"] = self.opts["output"].replace("\\n", "\n")

    def for_bfin(self):
        machs = self.opts["mach"].split()
        return "bfin" in machs or "all" in machs


class Builder:
    def __init__(self, suite, build_dir, tools):
        self.suite = suite
        self.build_dir = build_dir
        self.tools = tools
        h = hashlib.sha256()
        for name in sorted(os.listdir(suite)):
            if name.endswith((".inc", ".h", ".lds")):
                with open(os.path.join(suite, name), "rb") as f:
                    h.update(name.encode() + b"\0" + f.read())
        self.include_hash = h.hexdigest()

    def commands(self, test):
        src = test.path
        base = os.path.join(self.build_dir, test.name)
        obj, exe = base + ".o", base + ".x"
        as_opts = shlex.split(test.opts["as"]) + ["-I" + self.suite]
        ld_opts = shlex.split(test.opts["ld"])
        cc_opts = shlex.split(test.opts["cc"])
        wa = ["-Wa," + o for o in as_opts]
        wl = ["-Wl," + o for o in ld_opts]
        if src.endswith(".c"):
            # DejaGnu's target_compile puts the sources before the flags, so
            # "-nostdlib -lc" in a test's options still resolves its calls.
            return [[self.tools["gcc"], src] + wa + wl + cc_opts + ["-I" + self.suite, "-o", exe]], exe
        if src.endswith(".S"):
            if self.tools.get("gcc"):
                compile_cmd = [self.tools["gcc"], src] + wa + ["-I" + self.suite, "-c", "-o", obj]
                cmds = [compile_cmd]
            else:
                # Stopgap before bfin-elf-gcc exists: the host preprocessor in
                # assembler mode, then bfin-elf-as.
                pre = base + ".i"
                cmds = [[self.tools["cpp"], "-x", "assembler-with-cpp", "-undef", "-D__bfin__",
                         "-D__BFIN__", "-D__ADSPLPBLACKFIN__", "-D__ASSEMBLER__",
                         "-I" + self.suite]
                        + ["-I" + d for d in self.tools.get("cpp_includes", [])]
                        + [src, "-o", pre],
                        [self.tools["as"]] + as_opts + ["-o", obj, pre]]
        else:
            cmds = [[self.tools["as"]] + as_opts + ["-o", obj, src]]
        cmds.append([self.tools["ld"]] + ld_opts + ["-o", exe, obj])
        return cmds, exe

    def build(self, test):
        """Returns (exe, None) or (None, error text)."""
        if not self.tools.get("gcc"):
            if test.path.endswith(".c") or (test.path.endswith(".S") and not self.tools.get("cpp")):
                return None, "untested: no C compiler"
        cmds, exe = self.commands(test)
        h = hashlib.sha256()
        with open(test.path, "rb") as f:
            h.update(f.read())
        h.update(self.include_hash.encode())
        for c in cmds:
            h.update(("\0".join(c) + "\n").encode())
        key = h.hexdigest()
        stamp = exe + ".key"
        if os.path.exists(exe) and os.path.exists(stamp):
            with open(stamp) as f:
                if f.read().strip() == key:
                    return exe, None
        for c in cmds:
            r = subprocess.run(c, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               errors="replace")
            # The DejaGnu harness fails a test on any tool output; warnings
            # (gcc 12 warns about the suite's implicit declarations) are
            # tolerated here, so only a failing tool fails the build.
            if r.returncode != 0:
                return None, "build failed: %s\n%s" % (" ".join(c), r.stdout)
        with open(stamp, "w") as f:
            f.write(key + "\n")
        return exe, None


def run_test(test, builder, sim_cmd, timeout):
    """Returns (result, detail): result in PASS FAIL XFAIL XPASS UNSUPPORTED UNTESTED."""
    if test.error:
        return "FAIL", test.error
    exe, err = builder.build(test)
    if exe is None:
        if err.startswith("untested"):
            return "UNTESTED", err
        return ("XFAIL" if test.opts["xfail"] else "FAIL"), err
    cmd = sim_cmd + shlex.split(test.opts["sim"]) + [exe] + shlex.split(test.opts["progopts"])
    t = int(test.opts["timeout"]) if test.opts["timeout"].isdigit() else timeout
    try:
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=t,
                           stdin=subprocess.DEVNULL)
        rc = r.returncode
        out = r.stdout.decode("latin-1").replace("\r", "")
    except subprocess.TimeoutExpired as e:
        rc = None
        out = (e.stdout or b"").decode("latin-1") + "\n[timeout after %ds]" % t
    if rc is not None and rc < 0:
        rc = 128 - rc  # killed by a signal, as a shell reports it
    if rc == 77:
        return "UNSUPPORTED", "exit status 77"
    want = int(test.opts["status"]) if test.opts["status"].lstrip("-").isdigit() else 0
    matched = tcl_glob_to_regex(test.opts["output"]).match(out) is not None
    xerror = test.opts["xerror"] != "no"
    ok = (rc == want and not xerror and matched) or (rc != want and xerror and matched)
    detail = "status %s (want %d)\n%s" % (rc, want, out[-2000:])
    if test.opts["xfail"]:
        return ("XPASS" if ok else "XFAIL"), detail
    return ("PASS" if ok else "FAIL"), detail


def read_expected_failures(path):
    """Test names from FILE: one a line, `#` starts a comment."""
    names = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                names.append(line)
    return names


def judge_by_name(tests, results, expected, filtered, list_path):
    """Problems (one line each) when the results are judged against the expected failures."""
    problems = []
    ran = {t.name for t in tests}
    for t in tests:
        res = results[t.name][0]
        passed = res in ("PASS", "XPASS")
        if t.name in expected and passed:
            problems.append("expected failure now passes: %s (%s; remove it from %s)" %
                            (t.name, res, list_path))
        elif t.name not in expected and not passed:
            first = results[t.name][1].split("\n")[0]
            problems.append("unexpected %s: %s  (%s)" % (res, t.name, first))
    if not filtered:
        for name in sorted(set(expected) - ran):
            problems.append("listed in %s but not in the suite: %s" % (list_path, name))
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("suite", nargs="?", default=None,
                    help="test directory (default: the installed gdb-testsuite/bfin)")
    ap.add_argument("--sim", default=None, help="simulator command (default: orgsim-run)")
    ap.add_argument("--build-dir", default=None, help="where built tests are cached")
    ap.add_argument("--jobs", "-j", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--filter", default=None, help="only tests whose file name matches REGEX")
    ap.add_argument("--timeout", type=int, default=120, help="seconds per test run")
    ap.add_argument("--log", default=None, help="per-test results (default: BUILD_DIR/suite.log)")
    ap.add_argument("--list-failures", action="store_true", help="print the failing tests")
    ap.add_argument("--expect-min-pass", type=int, default=None,
                    help="exit 0 when at least N tests pass (known failures tolerated)")
    ap.add_argument("--toolchain-dir", default=None, help="bfin-elf toolchain prefix")
    ap.add_argument("--expected-failures", default=None, metavar="FILE",
                    help="judge by name: only the tests listed in FILE may fail, and they must")
    args = ap.parse_args()
    expected = read_expected_failures(args.expected_failures) if args.expected_failures else None

    suite = os.path.abspath(args.suite or default_suite_dir())
    if not os.path.isdir(suite):
        print("run_suite: no test suite at %s" % suite, file=sys.stderr)
        return 2
    tc = args.toolchain_dir or toolchain_dir()
    bindir = os.path.join(tc, "bin")
    tools = {t: os.path.join(bindir, "bfin-elf-" + t) for t in ("as", "ld", "gcc")}
    if not os.access(tools["gcc"], os.X_OK):
        tools["gcc"] = None
        tools["cpp"] = shutil.which("cpp")
        newlib_inc = []
        for root in (tc, os.path.expanduser("~/.cache/orgsim")):
            for dirpath, dirnames, _ in os.walk(root):
                if dirpath.endswith("libgloss/bfin/include"):
                    newlib_inc.append(dirpath)
                    dirnames[:] = []
                if dirpath.count(os.sep) - root.count(os.sep) > 5:
                    dirnames[:] = []
        tools["cpp_includes"] = newlib_inc[:1]
    for t in ("as", "ld"):
        if not os.access(tools[t], os.X_OK):
            print("run_suite: missing %s" % tools[t], file=sys.stderr)
            return 2

    sim_cmd = shlex.split(args.sim) if args.sim else [shutil.which("orgsim-run") or "orgsim-run"]
    build_dir = os.path.abspath(args.build_dir or os.path.join(os.getcwd(), "gnu-suite-build"))
    os.makedirs(build_dir, exist_ok=True)
    log_path = args.log or os.path.join(build_dir, "suite.log")

    names = sorted(n for n in os.listdir(suite) if n.endswith((".s", ".S", ".c")))
    if args.filter:
        rx = re.compile(args.filter)
        names = [n for n in names if rx.search(n)]
    tests = [Test(os.path.join(suite, n)) for n in names]
    tests = [t for t in tests if t.for_bfin()]
    builder = Builder(suite, build_dir, tools)

    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {pool.submit(run_test, t, builder, sim_cmd, args.timeout): t for t in tests}
        for fut in concurrent.futures.as_completed(futures):
            t = futures[fut]
            try:
                results[t.name] = fut.result()
            except Exception as e:  # a harness problem must not hide the other results
                results[t.name] = ("FAIL", "harness error: %r" % e)

    counts = {}
    with open(log_path, "w") as log:
        log.write("suite: %s\nsimulator: %s\n\n" % (suite, " ".join(sim_cmd)))
        for t in tests:
            res, detail = results[t.name]
            counts[res] = counts.get(res, 0) + 1
            log.write("%s: %s\n" % (res, t.name))
            if res in ("FAIL", "XPASS"):
                log.write("".join("    " + l + "\n" for l in detail.rstrip("\n").split("\n")))
    passed = counts.get("PASS", 0) + counts.get("XPASS", 0)
    failed = counts.get("FAIL", 0)
    skipped = counts.get("UNSUPPORTED", 0) + counts.get("UNTESTED", 0) + counts.get("XFAIL", 0)
    if args.list_failures:
        for t in tests:
            if results[t.name][0] == "FAIL":
                first = results[t.name][1].split("\n")[0]
                print("FAIL: %s  (%s)" % (t.name, first))
    detail = ", ".join("%d %s" % (v, k) for k, v in sorted(counts.items()))
    print("results: %s; log: %s" % (detail, log_path))
    print("%d passed, %d failed, %d skipped" % (passed, failed, skipped))
    status = None
    if expected is not None:
        problems = judge_by_name(tests, results, expected, bool(args.filter),
                                 args.expected_failures)
        for p in problems:
            print("run_suite: " + p)
        print("run_suite: judged by name against %s (%d listed): %s" % (
            args.expected_failures, len(expected),
            "%d problem(s)" % len(problems) if problems else "ok"))
        status = 1 if problems else 0
    if args.expect_min_pass is not None:
        if passed < args.expect_min_pass:
            print("run_suite: expected at least %d passes" % args.expect_min_pass, file=sys.stderr)
            return 1
        return status or 0
    if status is not None:
        return status
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
