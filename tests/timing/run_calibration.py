#!/usr/bin/env python3
"""Calibration tests of the ISS cycle model (docs/timing.md, "Calibration").

Each benchmark is a small program (tests/timing/*.S, one also with C) that
reads CYCLES around its kernels and prints the counts with DBG. The runner
builds it with the bfin-elf toolchain (code in L1 instruction SRAM, data in
L1 data or SDRAM: l1.ld), runs it under orgsim-run in the operating
environment with --stats, and compares every count with the value it derives
itself from the rules of docs/timing.md. The numbers come from the model's
sources, parsed at run time, so the test follows the documented constants:
  isa/src/timing_params.h          issue, flow, latencies, L1 banks
  isa/include/orgsim/isa/ext_memory.h  SDRAM timing (SdramConfig, ExtMemoryConfig)
  isa/src/cache.cc                 the data cache geometry
  isa/run/orgsim_run.cc            the SDRAM size orgsim-run maps
Where the model has state (SDRAM rows, the EBIU queue, refresh, cache
contents) the runner replays the kernel's accesses through its own model of
those documented rules (class Sdram, class Cache) from the absolute cycle the
program reports. For the C benchmark it derives the count from the run's
instruction trace (class TraceRules). Every run's --stats must add up:
issue (one per bundle) + stall cycles = cycles.

That replay checks the model's logic against the rules, but it reads the same
constants as the model: a wrong stall or branch cost moves both. So the counts
that a public source fixes are also asserted as literals (PINNED, each with its
source; docs/timing.md "Pinned figures" must list the same numbers).

Usage: run_calibration.py --sim ORGSIM_RUN --build-dir DIR [--toolchain DIR]
                          [--bench NAME ...] [--list] [--markdown]
Exit status 0 when every check of the selected benchmarks passes.
"""

import argparse
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))

# ------------------------------------------------------------------------------------------
# The documented constants, from the model's sources.


def _eval_int(expr, where):
    expr = expr.strip()
    if not re.fullmatch(r"[0-9a-fA-FxXuU+\-*/() <>]+", expr):
        raise ValueError("%s: cannot evaluate %r" % (where, expr))
    expr = re.sub(r"(?<=[0-9a-fA-F])[uU]\b", "", expr).replace("/", "//")
    return int(eval(expr, {"__builtins__": {}}))  # digits and operators only


def parse_timing_params(path):
    """Every `constexpr <int type> kName = value;` of timing_params.h."""
    params = {}
    text = open(path).read()
    for m in re.finditer(r"constexpr\s+(?:unsigned|uint32_t|uint64_t|int)\s+(k\w+)\s*=\s*([^;]+);",
                         text):
        params[m.group(1)] = _eval_int(m.group(2), path)
    needed = ["kDefaultCycles", "kPushPopCyclesPerReg", "kMul32Cycles", "kLinkCycles",
              "kUnlinkCycles", "kSyncCycles", "kTestsetCycles", "kStiCycles", "kJumpCycles",
              "kCallCycles", "kRtsCycles", "kBranchNotTakenPredicted", "kBranchTakenMispredicted",
              "kBranchTakenPredicted", "kBranchNotTakenNotPredicted", "kLoopBackExtraCycles",
              "kDregToAddrRegStall", "kLoadToAddrRegStall", "kDagToAddrRegStall",
              "kLoadToDregUseStall", "kMacResultLatency", "kAstatToBranchStall",
              "kSysRegStall", "kStoreToLoadForwardStall",
              "kL1DataBankA", "kL1DataBankB", "kL1SubBankBytes", "kL1SubBankConflictStall"]
    missing = [n for n in needed if n not in params]
    if missing:
        raise ValueError("%s: missing %s" % (path, ", ".join(missing)))
    return params


def _struct_defaults(text, struct, where):
    m = re.search(r"struct\s+%s\s*\{(.*?)\n\};" % struct, text, re.S)
    if not m:
        raise ValueError("%s: no struct %s" % (where, struct))
    out = {}
    for f in re.finditer(r"uint32_t\s+(\w+)\s*=\s*([^;]+);", m.group(1)):
        out[f.group(1)] = _eval_int(f.group(2), where)
    return out


def parse_ext_memory(header, run_cc, cache_cc):
    text = open(header).read()
    sd = _struct_defaults(text, "SdramConfig", header)
    ext = _struct_defaults(text, "ExtMemoryConfig", header)
    m = re.search(r"kSdramSize\s*=\s*([^;]+);", open(run_cc).read())
    if not m:
        raise ValueError("%s: no kSdramSize" % run_cc)
    sd["size_bytes"] = _eval_int(m.group(1), run_cc)  # orgsim-run overrides the default
    m = re.search(r"bf537_dcache_bank_geometry\(\)\s*\{\s*return\s*\{([^}]*)\}", open(cache_cc).read())
    if not m:
        raise ValueError("%s: no bf537_dcache_bank_geometry" % cache_cc)
    size, ways, line, sub = (_eval_int(v, cache_cc) for v in m.group(1).split(","))
    for k in ("cas_latency", "trcd", "trp", "tras", "twr", "column_bits", "bus_bytes",
              "refresh_period_sclk", "refresh_busy_sclk"):
        if k not in sd:
            raise ValueError("%s: SdramConfig has no %s" % (header, k))
    for k in ("cclk_per_sclk", "path_in_sclk", "path_out_sclk"):
        if k not in ext:
            raise ValueError("%s: ExtMemoryConfig has no %s" % (header, k))
    return {"sdram": sd, "ext": ext, "dcache": dict(size=size, ways=ways, line=line, sub=sub)}


def branch_cycles(P, predicted, taken):
    if predicted:
        return P["kBranchTakenPredicted"] if taken else P["kBranchNotTakenNotPredicted"]
    return P["kBranchTakenMispredicted"] if taken else P["kBranchNotTakenPredicted"]


# ------------------------------------------------------------------------------------------
# SDRAM: the rules of docs/timing.md "External memory (SDRAM)", in SCLK, one open row per
# internal bank, one access at a time, refresh of all banks every refresh_period_sclk.


class Sdram:
    def __init__(self, M):
        s, e = M["sdram"], M["ext"]
        self.n = e["cclk_per_sclk"]
        self.path_in, self.path_out = e["path_in_sclk"], e["path_out_sclk"]
        self.cl, self.trcd, self.trp = s["cas_latency"], s["trcd"], s["trp"]
        self.tras, self.twr = s["tras"], s["twr"]
        self.bus_bytes = s["bus_bytes"]
        self.period, self.busy = s["refresh_period_sclk"], s["refresh_busy_sclk"]
        size_bits = s["size_bytes"].bit_length() - 1
        self.bank_shift = size_bits - 2  # the top two address bits pick the bank
        byte_bits = self.bus_bytes.bit_length() - 1
        self.row_shift = byte_bits + s["column_bits"]
        self.row_mask = (1 << (self.bank_shift - self.row_shift)) - 1
        self.banks = [dict(open=False, row=0, activated=0, write_done=0) for _ in range(4)]
        self.bus_free = 0
        self.epoch = 0

    def _start(self, now):  # taken at the next SCLK edge, after the path in; queued
        return max(-(-now // self.n) + self.path_in, self.bus_free)

    def _refresh(self, t):
        if not self.period:
            return t
        epoch = t // self.period
        if epoch == self.epoch:
            return t
        self.epoch = epoch
        for b in self.banks:
            b["open"] = False
        return max(t, epoch * self.period + self.busy)

    def _open(self, addr, t):
        b = self.banks[(addr >> self.bank_shift) & 3]
        row = (addr >> self.row_shift) & self.row_mask
        if b["open"] and b["row"] == row:
            return t
        if b["open"]:  # row conflict: precharge (after tRAS and tWR), then activate
            t = max(t, b["activated"] + self.tras, b["write_done"] + self.twr) + self.trp
        b.update(open=True, row=row, activated=t)
        return t + self.trcd

    def _cclk(self, done_sclk, now):
        return max(0, done_sclk * self.n - now)

    def read(self, addr, nbytes, now):
        t = self._open(addr, self._refresh(self._start(now)))
        done = t + self.cl + -(-nbytes // self.bus_bytes)
        self.bus_free = done
        return self._cclk(done + self.path_out, now)

    def write(self, addr, nbytes, now):
        t = self._open(addr, self._refresh(self._start(now)))
        done = t + -(-nbytes // self.bus_bytes)
        self.banks[(addr >> self.bank_shift) & 3]["write_done"] = done
        self.bus_free = done
        return self._cclk(done, now)

    def line_fill(self, addr, now):
        """Core cycles until the 64-bit chunk holding addr is in (critical word first)."""
        t = self._open(addr, self._refresh(self._start(now)))
        first = t + self.cl
        self.bus_free = first + 32 // self.bus_bytes
        return self._cclk(first + -(-8 // self.bus_bytes) + self.path_out, now)

    def write_back(self, line, now):
        t = self._open(line, self._refresh(self._start(now)))
        done = t + 32 // self.bus_bytes
        self.banks[(line >> self.bank_shift) & 3]["write_done"] = done
        self.bus_free = done


class Cache:
    """One data cache bank: sets of `ways` lines, true LRU (docs/timing.md "L1 caches")."""

    def __init__(self, M):
        g = M["dcache"]
        self.line = g["line"]
        self.ways = g["ways"]
        self.sets_per_sub = g["sub"] // (g["ways"] * g["line"])
        self.subs = g["size"] // g["sub"]
        self.sub_shift = g["sub"].bit_length() - 1
        self.sets = {}  # set index -> [[line, dirty], ...], least recently used first
        self.hits = self.misses = self.fills = self.writebacks = 0

    def _index(self, addr):
        in_sub = (addr // self.line) & (self.sets_per_sub - 1)
        return ((addr >> self.sub_shift) & (self.subs - 1)) * self.sets_per_sub + in_sub

    def access(self, addr, write):
        """(hit, dirty victim line or None); write-back, allocate on read and write."""
        line = addr & ~(self.line - 1)
        lines = self.sets.setdefault(self._index(addr), [])
        for k, entry in enumerate(lines):
            if entry[0] == line:
                self.hits += 1
                lines.append(lines.pop(k))
                entry[1] = entry[1] or write
                return True, None
        self.misses += 1
        self.fills += 1
        victim = None
        if len(lines) == self.ways:
            old = lines.pop(0)
            if old[1]:
                victim = old[0]
                self.writebacks += 1
        lines.append([line, write])
        return False, victim


class Memory:
    """The data side of docs/timing.md for SDRAM addresses: a bundle's accesses go one after
    the other; a load waits for its data (cache hit: 0, miss: the line fill's critical
    chunk, uncached: the SDRAM read), a store is posted; dirty victims are written back
    before the fill."""

    def __init__(self, M, cached, conflict_stall):
        self.sdram = Sdram(M)
        self.cache = Cache(M) if cached else None
        self.conflict_stall = conflict_stall

    def conflict(self, accesses):
        """Two cached accesses of one bundle in the same cache sub-bank (address bits
        13:12 of the one data cache bank) take turns, as two SRAM accesses do."""
        if self.cache is None or len(accesses) != 2:
            return 0
        (a, _, _), (b, _, _) = accesses
        return self.conflict_stall if (a >> 12) & 3 == (b >> 12) & 3 else 0

    def stall(self, addr, size, write, now):
        if self.cache is None:
            if write:
                self.sdram.write(addr, size, now)
                return 0
            return self.sdram.read(addr, size, now)
        hit, victim = self.cache.access(addr, write)
        if hit:
            return 0
        if victim is not None:
            self.sdram.write_back(victim, now)
        return self.sdram.line_fill(addr, now)

    def replay(self, t0, bundles):
        """Cycles of a run of single-cycle bundles issued back to back from cycle t0; each
        bundle is a list of (addr, size, write), made in its (only) cycle one after the
        other. Issue takes 1 cycle, memory stalls add. No register stalls: the kernels
        have none."""
        now = t0
        for accesses in bundles:
            cur = now
            for addr, size, write in accesses:
                cur += self.stall(addr, size, write, cur)
            now = cur + 1 + self.conflict(accesses)
        return now - t0


# The first bundle of BENCH_INIT (before SYSCFG.CCEN is set) is the only one CYCLES does
# not count: the model's clock at a bundle that reads CYCLES = c is c + 1.
UNCOUNTED_BUNDLES = 1


# ------------------------------------------------------------------------------------------
# Trace rules: the cycle count of an instruction trace (orgsim-run --trace) by the rules
# of docs/timing.md, for the compiled C benchmark. Registers are parsed from the
# disassembly; only the forms the benchmark uses are known (anything else is an error).

_REG = r"(R[0-7]|P[0-5]|SP|FP|I[0-3]|M[0-3]|B[0-3]|L[0-3]|A[01]|RETS|CYCLES|ASTAT|CC)"
_DAG = {"P0", "P1", "P2", "P3", "P4", "P5", "SP", "FP"} | {
    "%s%d" % (g, n) for g in "IMBL" for n in range(4)}


def _regs(text):
    out = set()
    for m in re.finditer(r"(?<![\w.])" + _REG + r"(?:\.[LHWX])?(?![\w])", text):
        out.add("ASTAT" if m.group(1) == "CC" else m.group(1))
    return out


def _reg_list(text):
    regs = []
    for m in re.finditer(r"([RP])([0-7]):([0-7])", text):
        top = 7 if m.group(1) == "R" else 5
        regs += ["%s%d" % (m.group(1), k) for k in range(int(m.group(3)), top + 1)]
    return regs


class Slot:
    def __init__(self):
        self.reads, self.addr, self.writes = set(), set(), set()
        self.loads, self.late, self.dag, self.mac = set(), set(), set(), set()
        self.cycles = 1
        self.flow = None  # None, "uncond", "cond"
        self.target = None
        self.predicted = False


def parse_slot(P, text):
    s = Slot()
    t = re.sub(r"/\*.*?\*/", "", text).strip().rstrip(";").strip().upper()
    if t in ("NOP", "MNOP", ""):
        return s
    if re.fullmatch(r"LINK 0X[0-9A-F]+", t):
        s.cycles = P["kLinkCycles"]
        s.reads |= {"RETS", "FP"}
        s.addr |= {"SP"}
        s.writes |= {"SP", "FP"}
        return s
    if t == "UNLINK":
        s.cycles = P["kUnlinkCycles"]
        s.addr |= {"FP"}
        s.writes |= {"SP", "FP", "RETS"}
        s.loads |= {"FP", "RETS"}
        return s
    if t == "RTS":
        s.cycles, s.flow = P["kRtsCycles"], "uncond"
        s.reads |= {"RETS"}
        return s
    m = re.fullmatch(r"(CALL|JUMP(?:\.[SL])?) (0X[0-9A-F]+|\((P[0-5])\))", t)
    if m:
        s.cycles = P["kCallCycles"] if m.group(1) == "CALL" else P["kJumpCycles"]
        s.flow = "uncond"
        if m.group(1) == "CALL":
            s.writes |= {"RETS"}
        if m.group(3):
            s.addr |= {m.group(3)}
        return s
    m = re.fullmatch(r"IF !?CC JUMP (0X[0-9A-F]+)( \(BP\))?", t)
    if m:
        s.flow, s.target, s.predicted = "cond", int(m.group(1), 16), bool(m.group(2))
        s.reads |= {"ASTAT"}
        return s
    m = re.fullmatch(r"LSETUP ?\(.*\) LC[01] = (P[0-5])(?: >> 0X1)?", t)
    if m:
        s.reads |= {m.group(1)}
        s.writes |= {"LOOP"}
        return s
    m = re.fullmatch(r"\[--SP\] = \((.*)\)", t)
    if m:
        regs = _reg_list(m.group(1))
        s.cycles = len(regs) * P["kPushPopCyclesPerReg"]
        s.reads |= set(regs)
        s.addr |= {"SP"}
        s.writes |= {"SP"}
        return s
    m = re.fullmatch(r"\((.*)\) = \[SP\+\+\]", t)
    if m:
        regs = _reg_list(m.group(1))
        s.cycles = len(regs) * P["kPushPopCyclesPerReg"]
        s.addr |= {"SP"}
        s.writes |= set(regs) | {"SP"}
        s.loads |= set(regs)
        return s
    m = re.fullmatch(r"(.*?) (=|\+=|-=|\*=|<<=|>>=|>>>=) (.*)", t)
    if not m:
        raise ValueError("trace rules: unknown instruction %r" % text)
    lhs, op, rhs = m.groups()
    if "[" in lhs or "[" in rhs:  # a load or a store
        mem = lhs if "[" in lhs else rhs
        inner = re.search(r"\[(.*)\]", mem).group(1)
        ptrs = _regs(inner)
        if not ptrs <= _DAG:
            raise ValueError("trace rules: unknown address %r" % text)
        s.addr |= ptrs
        if "++" in inner or "--" in inner:
            ptr = sorted(_regs(re.split(r"\+\+|--", inner)[0]))
            s.writes |= set(ptr)
            s.dag |= set(ptr)
        if "[" in lhs:
            s.reads |= _regs(rhs)
        else:
            dest = _regs(lhs)
            s.writes |= dest
            s.loads |= dest
        return s
    dest, srcs = _regs(lhs), _regs(rhs)
    if op != "=":
        srcs |= dest
    if not dest:
        raise ValueError("trace rules: no destination in %r" % text)
    s.writes |= dest
    if dest <= _DAG:
        if srcs <= _DAG:  # pointer arithmetic, a move between DAG registers, an immediate
            s.addr |= srcs
            s.dag |= dest
        else:  # from a data register: reaches the DAGs late
            s.reads |= srcs
            s.late |= dest
        return s
    s.reads |= srcs
    if op == "*=":
        s.cycles = P["kMul32Cycles"]
        s.mac |= dest
    elif "*" in rhs:
        s.mac |= dest
    return s


_TRACE_LINE = re.compile(r"^([0-9a-f]{8})  ((?:[0-9a-f]{4} ?)+)  (.*)$")


def read_trace(path):
    out = []
    for line in open(path):
        m = _TRACE_LINE.match(line.rstrip("\n"))
        if m:
            out.append((int(m.group(1), 16), len(m.group(2).split()) * 2, m.group(3)))
    return out


def trace_cycles(P, trace, start_text, stop_text):
    """Cycles from the first bundle whose text is start_text up to (not including) the
    next one whose text is stop_text, by the documented rules; the scoreboard starts
    empty (the benchmark settles with NOPs before START)."""
    starts = [k for k, (_, _, text) in enumerate(trace) if text.strip() == start_text]
    if not starts:
        raise ValueError("trace rules: no %r in the trace" % start_text)
    k = starts[0]
    now = 0
    data_ready, addr_ready = {}, {}
    astat_ready = 0  # when a conditional branch may use CC
    while True:
        pc, length, text = trace[k]
        if text.strip() == stop_text:
            return now
        slots = [parse_slot(P, part) for part in text.split("||")]
        nxt = trace[k + 1][0]
        issue = now
        for s in slots:
            if s.flow == "cond":
                issue = max(issue, astat_ready)
            for r in s.reads:
                issue = max(issue, data_ready.get(r, 0))
            for r in s.addr:
                issue = max(issue, addr_ready.get(r, 0))
        cycles = max(s.cycles for s in slots)
        for s in slots:
            if s.flow == "cond":
                cycles = branch_cycles(P, s.predicted, nxt == s.target)
        if not any(s.flow for s in slots) and nxt != pc + length:
            cycles += P["kLoopBackExtraCycles"]  # a hardware loop back to its top
        end = issue + cycles
        for s in slots:
            for r in s.writes:
                data_ready[r] = addr_ready[r] = end
            for r in s.dag:
                addr_ready[r] = end + P["kDagToAddrRegStall"]
            for r in s.loads:
                data_ready[r] = end + P["kLoadToDregUseStall"]
                addr_ready[r] = end + P["kLoadToAddrRegStall"]
            for r in s.late:
                addr_ready[r] = end + P["kDregToAddrRegStall"]
            for r in s.mac:
                data_ready[r] = end + P["kMacResultLatency"]
            if "ASTAT" in s.writes:
                astat_ready = end + P["kAstatToBranchStall"]
        now = end
        k += 1


# ------------------------------------------------------------------------------------------
# The benchmarks. Each check returns rows (name, rule, expected, measured[, public]).


class Row:
    def __init__(self, name, rule, expected, measured, public=None):
        self.name, self.rule = name, rule
        self.expected, self.measured, self.public = expected, measured, public

    @property
    def ok(self):
        return self.expected == self.measured


def dbg_values(stdout, reg=None):
    vals = []
    for m in re.finditer(r"^DBG : (\w+) = 0x([0-9a-f]+)$", stdout, re.M):
        if reg is None or m.group(1) == reg:
            vals.append(int(m.group(2), 16))
    return vals


def kernels(P, vals, empty, rows, bench):
    """Asserts the empty measurement, returns the kernel counts without it."""
    rows.append(Row(bench + ".empty", "START bundle(s) only", empty, vals[0]))
    return [v - vals[0] for v in vals[1:]]


def check_load_use(P, res):
    rows = []
    v = kernels(P, dbg_values(res[""].stdout), P["kDefaultCycles"], rows, "load_use")
    names = (["chain_preg", "chain_dreg"] + ["move_d%d" % d for d in range(6)] +
             ["load_d%d" % d for d in range(5)] + ["dag", "ireg"])
    got = dict(zip(names, v))
    one = P["kDefaultCycles"]
    rows.append(Row("load_use.chain_preg", "8 x `P0 = [P0]`: load -> address register",
                    8 * one + 7 * P["kLoadToAddrRegStall"], got["chain_preg"]))
    rows.append(Row("load_use.chain_dreg", "8 x `R0 = [P1]; R1 = R1 + R0`: load -> Dreg use",
                    16 * one + 8 * P["kLoadToDregUseStall"], got["chain_dreg"]))
    for d in range(6):
        rows.append(Row("load_use.move_d%d" % d, "`P2 = R2`, %d NOPs, `R3 = [P2]`" % d,
                        (2 + d) * one + max(0, P["kDregToAddrRegStall"] - d),
                        got["move_d%d" % d]))
    for d in range(5):
        rows.append(Row("load_use.load_d%d" % d, "`P2 = [P1]`, %d NOPs, `R3 = [P2]`" % d,
                        (2 + d) * one + max(0, P["kLoadToAddrRegStall"] - d),
                        got["load_d%d" % d]))
    rows.append(Row("load_use.dag", "`P2 = P1; P2 += 4; R3 = [P2]; R3 = [P2++]; R3 = [P2]`",
                    5 * one + 4 * P["kDagToAddrRegStall"], got["dag"]))
    rows.append(Row("load_use.ireg", "`I0 = R2; R3 = [I0]`",
                    2 * one + P["kDregToAddrRegStall"], got["ireg"]))
    return rows


def check_branch(P, res):
    rows = []
    v = kernels(P, dbg_values(res[""].stdout), P["kDefaultCycles"], rows, "branch")
    n, one = 10, P["kDefaultCycles"]
    bc = lambda bp, taken: branch_cycles(P, bp, taken)  # noqa: E731
    for name, bp, got in (("bwd_nobp", False, v[0]), ("bwd_bp", True, v[1])):
        rows.append(Row("branch." + name, "10-iteration loop closed by `IF !CC JUMP`%s" %
                        (" (BP)" if bp else ""),
                        n * (2 * one + P["kAstatToBranchStall"]) + (n - 1) * bc(bp, True) +
                        bc(bp, False), got))
    for k, (taken, bp) in enumerate(((False, False), (False, True), (True, False),
                                     (True, True))):
        name = "fwd_%s_%s" % ("t" if taken else "nt", "bp" if bp else "nobp")
        body = bc(bp, taken) + (1 if taken else 2) * one
        rows.append(Row("branch." + name, "forward branch %s%s in a 10-iteration hardware loop"
                        % ("always taken" if taken else "never taken", ", (BP)" if bp else ""),
                        one + n * body, v[2 + k]))
    rows.append(Row("branch.jump", "`JUMP.S` over one instruction", P["kJumpCycles"], v[6]))
    rows.append(Row("branch.call_rts", "`CALL` of a function that is `RTS`",
                    P["kCallCycles"] + P["kRtsCycles"], v[7]))
    return rows


def check_pushpop(P, res):
    rows = []
    v = kernels(P, dbg_values(res[""].stdout), 2 * P["kDefaultCycles"], rows, "pushpop")
    lists = [("R7:7", 1), ("R7:6", 2), ("P5:4", 2), ("R7:4", 4), ("P5:0", 6), ("R7:0", 8),
             ("R7:5, P5:3", 6), ("R7:0, P5:0", 14)]
    k = 0
    for regs, n in lists:
        for what, form in (("push", "[--SP] = (%s)"), ("pop", "(%s) = [SP++]")):
            rows.append(Row("pushpop.%s_%d_%s" % (what, n, regs.replace(":", "").replace(", ", "_")),
                            "`%s`: %d registers" % (form % regs, n),
                            n * P["kPushPopCyclesPerReg"], v[k]))
            k += 1
    rows.append(Row("pushpop.push_1", "`[--SP] = R0`", P["kDefaultCycles"], v[k]))
    rows.append(Row("pushpop.pop_1", "`R0 = [SP++]`", P["kDefaultCycles"], v[k + 1]))
    rows.append(Row("pushpop.link", "`LINK 0`", P["kLinkCycles"], v[k + 2]))
    rows.append(Row("pushpop.unlink", "`UNLINK`", P["kUnlinkCycles"], v[k + 3]))
    return rows


def check_hwloop(P, res):
    rows = []
    v = kernels(P, dbg_values(res[""].stdout, "R5"), P["kDefaultCycles"], rows, "hwloop")
    one, back = P["kDefaultCycles"], P["kLoopBackExtraCycles"]
    rows.append(Row("hwloop.loop3", "`LSETUP`, 20 iterations of 3 instructions",
                    one + 20 * 3 * one + 19 * back, v[0]))
    rows.append(Row("hwloop.loop1", "`LSETUP`, 20 iterations of 1 instruction",
                    one + 20 * one + 19 * back, v[1]))
    inner = one + 5 * 2 * one + 4 * back + one
    rows.append(Row("hwloop.nested", "4 x (inner `LSETUP`, 5 x 2 instructions, 1 more)",
                    one + 4 * inner + 3 * back, v[2]))
    return rows


def check_multicycle(P, res):
    rows = []
    v = kernels(P, dbg_values(res[""].stdout), P["kDefaultCycles"], rows, "multicycle")
    one = P["kDefaultCycles"]
    cases = [("mul32", "`R3 *= R1`", P["kMul32Cycles"]),
             ("mul32_use", "`R3 *= R1; R4 = R3 + R3`",
              P["kMul32Cycles"] + one + P["kMacResultLatency"]),
             ("mult16_use", "`R3 = R0.L * R1.L (IS); R4 = R3 + R3`",
              2 * one + P["kMacResultLatency"]),
             ("csync", "`CSYNC`", P["kSyncCycles"]),
             ("ssync", "`SSYNC` (no stores pending)", P["kSyncCycles"]),
             ("cli_sti", "`CLI R2; STI R2`", one + P["kStiCycles"]),
             ("testset", "`TESTSET (P1)` on L1 data", P["kTestsetCycles"]),
             ("divs_divq", "`DIVS; DIVQ`", 2 * one),
             ("parallel", "`R3 = R1 + R0 (NS) || R2 = [P1] || NOP`", one),
             ("store_load", "`[P1] = R0; R2 = [P1]` (L1)", 2 * one + P["kStoreToLoadForwardStall"]),
             ("sysreg", "`RETS = R0; R2 = RETS`", 2 * one + P["kSysRegStall"])]
    for k, (name, rule, exp) in enumerate(cases):
        rows.append(Row("multicycle." + name, rule, exp, v[k]))
    return rows


def conv_reference(pairs=32):
    pix = lambda r, j: ((r * 37 + j * 11) % 61) + 1  # noqa: E731  (conv3x3.S PIX)
    out = [sum((r * 3 + c + 1) * pix(r, j + c) for r in range(3) for c in range(3))
           for j in range(2 * pairs)]
    return out


def check_conv3x3(P, res):
    rows = []
    vals = dbg_values(res[""].stdout)
    v = kernels(P, vals[:2], 2 * P["kDefaultCycles"], rows, "conv3x3")
    pairs, one = 32, P["kDefaultCycles"]
    per_pair = 9 * one  # nine dual-MAC bundles, one load (and one store) each, no stall
    exp = one + one + (pairs // 2) * 2 * per_pair + one  # first load, LSETUP, loop, last store
    rows.append(Row("conv3x3.row64", "64 output pixels: load, `LSETUP`, 16 x 18 MAC bundles, "
                    "store", exp, v[0]))
    rows.append(Row("conv3x3.per_pair", "loop cycles per output pair (2 pixels)",
                    per_pair, (v[0] - 3 * one) // pairs,
                    "9 (Vision Systems Design, Feb. 2005)"))
    ref = conv_reference(pairs)
    rows.append(Row("conv3x3.sum", "sum of the 64 output pixels", sum(ref), vals[2]))
    rows.append(Row("conv3x3.first", "output pixel 0", ref[0], vals[3]))
    rows.append(Row("conv3x3.last", "output pixel 63", ref[-1], vals[4]))
    return rows


def dot_reference(n=100):
    return sum((i + 1) * ((3 * i + 2) % 7 + 1) for i in range(n))


def check_dot_l1(P, res):
    rows = []
    vals = dbg_values(res[""].stdout)
    kernels(P, vals[:1], P["kDefaultCycles"], rows, "dot_l1")
    one = P["kDefaultCycles"]
    # Rowe's count: CYCLES read, register copy, LSETUP, 50 one-bundle iterations.
    base = 3 * one
    cases = [("bank_b", "x in bank A, y in bank B", base + 50 * one,
              "53 (rowetel.com, BF537-STAMP, data in L1)"),
             ("same_subbank", "x and y in the same 4 KB sub-bank of bank A",
              base + 50 * (one + P["kL1SubBankConflictStall"]),
              "103 (rowetel.com, data in external memory, cached)"),
             ("other_subbank", "x and y in different sub-banks of bank A", base + 50 * one,
              None)]
    for k, (name, rule, exp, public) in enumerate(cases):
        rows.append(Row("dot_l1." + name, rule, exp, vals[1 + 2 * k], public))
        rows.append(Row("dot_l1.%s_value" % name, "the dot product", dot_reference(),
                        vals[2 + 2 * k]))
    return rows


X_SDRAM, Y_SDRAM = 0x00100000, 0x00100100  # dot_sdram.S: .sdram at 0x100000, y .balign 256


def check_dot_sdram(P, res, M):
    rows = []
    one = P["kDefaultCycles"]
    for label, cached in (("cached", True), ("uncached", False)):
        r = res[label]
        vals = dbg_values(r.stdout)
        mem = Memory(M, cached, P["kL1SubBankConflictStall"])
        for run, (r4, r2, r3, dot) in zip(("cold", "hot"), (vals[0:4], vals[4:8])):
            # The first loads, two bundles after the R4 = CYCLES read.
            mem.replay(r4 + UNCOUNTED_BUNDLES + one, [[(X_SDRAM, 4, False), (Y_SDRAM, 4, False)]])
            loop = [[(X_SDRAM + 4 * k, 4, False), (Y_SDRAM + 4 * k, 4, False)]
                    for k in range(1, 51)]
            exp = mem.replay(r3 + UNCOUNTED_BUNDLES, [[], [], []] + loop)
            public = None
            if cached and run == "hot":
                public = "103 (rowetel.com, data in external memory, cached)"
            rows.append(Row("dot_sdram.%s_%s" % (label, run),
                            "Rowe's count, data in SDRAM, %s, %s" %
                            ("cached" if cached else "uncached",
                             "cold" if run == "cold" else "second run"), exp, r2, public))
            rows.append(Row("dot_sdram.%s_%s_value" % (label, run), "the dot product",
                            dot_reference(), dot))
        if cached:
            rows += cache_stat_rows("dot_sdram.cached", mem.cache, r.stats)
    return rows


def cache_stat_rows(prefix, cache, stats):
    got = stats.get("dcache bank A")
    exp = (cache.hits, cache.misses, cache.fills, cache.writebacks)
    return [Row(prefix + ".dcache", "--stats dcache bank A hits/misses/fills/write-backs",
                "%d/%d/%d/%d" % exp, "%d/%d/%d/%d" % got if got else None)]


def check_stride(P, res, M):
    rows = []
    one = P["kDefaultCycles"]
    walk, set_base, way = 0x00200000, 0x00300000, 0x4000
    three = [set_base, set_base + way, set_base + 2 * way]
    for label, cached in (("cached", True), ("uncached", False)):
        r = res[label]
        vals = dbg_values(r.stdout)
        rows.append(Row("stride.%s.empty" % label, "START bundle(s) only", one, vals[0]))
        mem = Memory(M, cached, P["kL1SubBankConflictStall"])
        kernels_ = [
            ("walk_cold", "128 loads, stride 32 B, over 4 KB", [[(walk + 32 * k, 4, False)]
                                                               for k in range(128)]),
            ("walk_hot", "the same walk again", [[(walk + 32 * k, 4, False)]
                                                for k in range(128)]),
            ("thrash", "8 x loads of 3 lines 16 KB apart (one 2-way set)",
             [[(a, 4, False)] for _ in range(8) for a in three]),
            ("two_lines", "8 x loads of 2 of those lines",
             [[(a, 4, False)] for _ in range(8) for a in three[:2]]),
            ("thrash_st", "8 x stores to the 3 lines (dirty victims)",
             [[(a, 4, True)] for _ in range(8) for a in three]),
        ]
        for k, (name, rule, body) in enumerate(kernels_):
            count, start = vals[1 + 2 * k], vals[2 + 2 * k]
            exp = mem.replay(start + UNCOUNTED_BUNDLES, [[], []] + body)  # START, LSETUP
            rows.append(Row("stride.%s_%s" % (label, name), rule + (", cached" if cached else
                                                                     ", uncached"), exp, count))
        if cached:
            rows += cache_stat_rows("stride.cached", mem.cache, r.stats)
    return rows


def check_c_dot(P, res):
    rows = []
    one = P["kDefaultCycles"]
    for label in ("O0", "O2"):
        r = res[label]
        vals = dbg_values(r.stdout)
        rows.append(Row("c_dot.%s.empty" % label, "START bundle(s) only", one, vals[0]))
        trace = read_trace(r.trace)
        # The second START (the first is the empty measurement's).
        starts = [k for k, (_, _, t) in enumerate(trace) if t.strip() == "R6 = CYCLES;"]
        exp = trace_cycles(P, trace[starts[1]:], "R6 = CYCLES;", "R7 = CYCLES;")
        public = "3373 (rowetel.com, \"vanilla C\", flags not stated)" if label == "O0" else None
        rows.append(Row("c_dot.%s" % label, "`dot()` at -%s, CALL to return: trace rules" % label,
                        exp, vals[1], public))
        rows.append(Row("c_dot.%s_value" % label, "the dot product", dot_reference(), vals[2]))
    return rows


# name: (check, variants: label -> (objects [(source, cflags)], orgsim-run args, trace))
BENCHMARKS = {
    "load_use": (check_load_use, {"": ([("load_use.S", [])], [], False)}),
    "branch": (check_branch, {"": ([("branch.S", [])], [], False)}),
    "pushpop": (check_pushpop, {"": ([("pushpop.S", [])], [], False)}),
    "hwloop": (check_hwloop, {"": ([("hwloop.S", [])], [], False)}),
    "multicycle": (check_multicycle, {"": ([("multicycle.S", [])], [], False)}),
    "conv3x3": (check_conv3x3, {"": ([("conv3x3.S", [])], [], False)}),
    "dot_l1": (check_dot_l1, {"": ([("dot_l1.S", [])], [], False)}),
    "dot_sdram": ("sdram:check_dot_sdram", {
        "cached": ([("dot_sdram.S", [])], ["--caches", "all"], False),
        "uncached": ([("dot_sdram.S", [])], ["--caches", "off"], False)}),
    "stride": ("sdram:check_stride", {
        "cached": ([("stride.S", [])], ["--caches", "all"], False),
        "uncached": ([("stride.S", [])], ["--caches", "off"], False)}),
    "c_dot": (check_c_dot, {
        "O0": ([("c_dot_main.S", []), ("c_dot.c", ["-O0"])], [], True),
        "O2": ([("c_dot_main.S", []), ("c_dot.c", ["-O2"])], [], True)}),
}


# ------------------------------------------------------------------------------------------
# Public figures as literals (docs/timing.md, "Pinned figures"). The checks above derive each
# count from the model's own constants, so a wrong constant moves the expectation and the
# model together; these do not. Each is the count a benchmark must give by the documented
# source, whatever timing_params.h says: name -> (cycles, source key of docs/timing.md).
# The table in docs/timing.md must list the same names and numbers (checked below).

PINNED = {
    # Data hazards: GCC bfin_adjust_cost (Dreg -> address register +4, load -> address
    # register +3, one cycle hidden per instruction in between), load latency 1.
    "load_use.chain_preg": (29, "GCC"),
    "load_use.chain_dreg": (16, "GCC"),
    "load_use.move_d0": (6, "GCC"),
    "load_use.move_d1": (6, "GCC"),
    "load_use.move_d2": (6, "GCC"),
    "load_use.move_d3": (6, "GCC"),
    "load_use.move_d4": (6, "GCC"),
    "load_use.move_d5": (7, "GCC"),
    "load_use.load_d0": (5, "GCC"),
    "load_use.load_d1": (5, "GCC"),
    "load_use.load_d2": (5, "GCC"),
    "load_use.load_d3": (5, "GCC"),
    "load_use.load_d4": (6, "GCC"),
    "load_use.dag": (5, "GCC"),
    "load_use.ireg": (6, "GCC"),
    # Program flow: PRM "Branch Prediction" (0 / 8 / 4 / 8 extra, unconditional 4 + 1),
    # PRM "Hardware Loops" (zero overhead).
    "branch.fwd_nt_nobp": (31, "PRM"),
    "branch.fwd_nt_bp": (111, "PRM"),
    "branch.fwd_t_nobp": (101, "PRM"),
    "branch.fwd_t_bp": (61, "PRM"),
    "branch.jump": (5, "PRM"),
    "branch.call_rts": (10, "PRM"),
    "hwloop.loop3": (61, "PRM"),
    "hwloop.loop1": (21, "PRM"),
    "hwloop.nested": (49, "PRM"),
    # Multi-cycle instructions: EE-197 / EE-171 (push/pop multiple n cycles), GCC
    # workaround_rts_anomaly (32-bit multiply 5, LINK 4, UNLINK 3), GNU sim (CSYNC/SSYNC 10,
    # STI 3, TESTSET 2), EE-197 (everything else single-cycle).
    "pushpop.push_1_R77": (1, "EE-197"),
    "pushpop.pop_1_R77": (1, "EE-197"),
    "pushpop.push_2_R76": (2, "EE-197"),
    "pushpop.pop_2_R76": (2, "EE-197"),
    "pushpop.push_2_P54": (2, "EE-197"),
    "pushpop.pop_2_P54": (2, "EE-197"),
    "pushpop.push_4_R74": (4, "EE-197"),
    "pushpop.pop_4_R74": (4, "EE-197"),
    "pushpop.push_6_P50": (6, "EE-197"),
    "pushpop.pop_6_P50": (6, "EE-197"),
    "pushpop.push_8_R70": (8, "EE-197"),
    "pushpop.pop_8_R70": (8, "EE-197"),
    "pushpop.push_6_R75_P53": (6, "EE-197"),
    "pushpop.pop_6_R75_P53": (6, "EE-197"),
    "pushpop.push_14_R70_P50": (14, "EE-197"),
    "pushpop.pop_14_R70_P50": (14, "EE-197"),
    "pushpop.push_1": (1, "EE-197"),
    "pushpop.pop_1": (1, "EE-197"),
    "pushpop.link": (4, "GCC"),
    "pushpop.unlink": (3, "GCC"),
    "multicycle.mul32": (5, "GCC"),
    "multicycle.csync": (10, "GNU sim"),
    "multicycle.ssync": (10, "GNU sim"),
    "multicycle.cli_sti": (4, "GNU sim"),
    "multicycle.testset": (2, "GNU sim"),
    "multicycle.divs_divq": (2, "EE-197"),
    "multicycle.parallel": (1, "PRM"),
    # Kernels with a published count.
    "conv3x3.per_pair": (9, "VSD 2005"),
    "conv3x3.row64": (291, "VSD 2005"),
    "dot_l1.bank_b": (53, "Rowe"),
    "dot_l1.other_subbank": (53, "Rowe"),
    # L1 sub-bank conflict: PRM ch. 6 (same sub-bank serialised), one cycle per bundle as in
    # Rowe's 103 for the cached case (3 + 50 x 2).
    "dot_l1.same_subbank": (103, "PRM, Rowe"),
    "dot_sdram.cached_hot": (103, "Rowe"),
}

PINNED_DOC = os.path.join("docs", "timing.md")


def pinned_in_doc(source_dir):
    """name -> cycles from the table of docs/timing.md "Pinned figures":
    | `name` | cycles | source | ... |"""
    out = {}
    path = os.path.join(source_dir, PINNED_DOC)
    if not os.path.exists(path):
        return None
    section = False
    for line in open(path):
        if line.startswith("#"):
            section = line.strip().lstrip("#").strip().startswith("Pinned figures")
            continue
        m = re.match(r"^\| `([\w.]+)` \| (\d+) \|", line)
        if section and m:
            out[m.group(1)] = int(m.group(2))
    return out


def pinned_rows(name, rows, doc):
    """A literal check for every pinned row of benchmark `name`; a pinned name the benchmark
    did not produce, or a docs/timing.md entry that disagrees, is a failure."""
    by_name = {r.name: r for r in rows}
    out = []
    for key, (cycles, source) in PINNED.items():
        if key.split(".")[0] != name:
            continue
        r = by_name.get(key)
        out.append(Row(key + ".pinned", "literal, %s (docs/timing.md \"Pinned figures\")" % source,
                       cycles, r.measured if r else "no such check"))
        if doc is not None and doc.get(key) != cycles:
            out.append(Row(key + ".doc", "docs/timing.md \"Pinned figures\" lists it", cycles,
                           doc.get(key, "missing")))
    return out


# ------------------------------------------------------------------------------------------
# Build and run.


class RunResult:
    def __init__(self, stdout, stats, trace):
        self.stdout, self.stats, self.trace = stdout, stats, trace


def parse_stats(stderr):
    st = {"stalls": {}}
    for line in stderr.splitlines():
        m = re.match(r"^  (bundles|cycles|issue)\s+(\d+)", line)
        if m:
            st[m.group(1)] = int(m.group(2))
        m = re.match(r"^  stall\s+(\d+)  (.*)$", line)
        if m:
            st["stalls"][m.group(2)] = int(m.group(1))
        m = re.match(r"^  issue \+ stalls\s+(\d+)", line)
        if m:
            st["total"] = int(m.group(1))
        m = re.match(r"^  (dcache bank [AB]|icache)\s+(\d+) hits, (\d+) misses, (\d+) fills, "
                     r"(\d+) write-backs", line)
        if m:
            st[m.group(1)] = tuple(int(m.group(k)) for k in range(2, 6))
    return st


def stats_rows(name, st):
    need = ("bundles", "cycles", "issue", "total")
    if any(k not in st for k in need):
        return [Row(name + ".stats", "--stats printed", "all fields", "missing")]
    stalls = sum(st["stalls"].values())
    return [Row(name + ".stats", "--stats: bundles = issue, issue + stalls = cycles",
                "%d = %d, %d + %d = %d" % (st["bundles"], st["bundles"], st["issue"], stalls,
                                           st["issue"] + stalls),
                "%d = %d, %d + %d = %d" % (st["bundles"], st["issue"], st["issue"], stalls,
                                           st["cycles"]))] + (
        [] if st["total"] == st["cycles"] else
        [Row(name + ".stats_total", "--stats: `issue + stalls` line = cycles", st["cycles"],
             st["total"])])


def build(tc_bin, out_dir, name, label, objects):
    os.makedirs(out_dir, exist_ok=True)
    objs = []
    for src, cflags in objects:
        base = os.path.splitext(src)[0] + ("-" + label if label else "")
        obj = os.path.join(out_dir, base + ".o")
        cmd = [os.path.join(tc_bin, "bfin-elf-gcc"), "-mcpu=bf537", "-I" + HERE] + cflags + [
            "-c", os.path.join(HERE, src), "-o", obj]
        subprocess.run(cmd, check=True)
        objs.append(obj)
    elf = os.path.join(out_dir, name + ("-" + label if label else "") + ".elf")
    subprocess.run([os.path.join(tc_bin, "bfin-elf-ld"), "-T", os.path.join(HERE, "l1.ld"),
                    "-o", elf] + objs, check=True)
    return elf


def run_benchmark(args, P, M, name):
    check, variants = BENCHMARKS[name]
    tc_bin = os.path.join(args.toolchain, "bin")
    out_dir = os.path.join(os.path.abspath(args.build_dir), name)
    results, rows = {}, []
    for label, (objects, sim_args, want_trace) in variants.items():
        elf = build(tc_bin, out_dir, name, label, objects)
        cmd = [args.sim, "--environment", "operating", "--stats"] + sim_args
        trace = None
        if want_trace:
            trace = os.path.join(out_dir, "%s-%s.trace" % (name, label))
            cmd += ["--trace", trace]
        p = subprocess.run(cmd + [elf], capture_output=True, text=True, timeout=300)
        if p.returncode != 0:
            raise RuntimeError("%s: %s exited with %d\n%s" % (name, " ".join(cmd), p.returncode,
                                                              p.stderr))
        st = parse_stats(p.stderr)
        results[label] = RunResult(p.stdout, st, trace)
        rows += stats_rows(name + ("." + label if label else ""), st)
    if isinstance(check, str):
        rows += globals()[check.split(":")[1]](P, results, M)
    else:
        rows += check(P, results)
    return rows + pinned_rows(name, rows, pinned_in_doc(args.source_dir))


def main(argv=None):
    tc_default = os.environ.get("ORGSIM_TOOLCHAIN_DIR") or os.path.join(
        os.path.expanduser("~"), ".cache", "orgsim", "toolchain")
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sim", help="orgsim-run (default <build-dir>/../isa/orgsim-run)")
    ap.add_argument("--build-dir", default=os.path.join(os.getcwd(), "timing-build"),
                    help="where the benchmarks are built")
    ap.add_argument("--toolchain", default=tc_default, help="bfin-elf toolchain prefix")
    ap.add_argument("--source-dir", default=ROOT, help="orgsim source tree (for the constants)")
    ap.add_argument("--bench", action="append", help="benchmark(s) to run (default: all)")
    ap.add_argument("--list", action="store_true", help="list the benchmarks")
    ap.add_argument("--markdown", action="store_true",
                    help="print the results as the table of docs/timing.md")
    args = ap.parse_args(argv)
    if args.list:
        print("\n".join(BENCHMARKS))
        return 0
    if not args.sim:
        ap.error("--sim is required")
    src = args.source_dir
    P = parse_timing_params(os.path.join(src, "isa", "src", "timing_params.h"))
    M = parse_ext_memory(os.path.join(src, "isa", "include", "orgsim", "isa", "ext_memory.h"),
                         os.path.join(src, "isa", "run", "orgsim_run.cc"),
                         os.path.join(src, "isa", "src", "cache.cc"))
    names = []
    for b in args.bench or BENCHMARKS:
        names += [n for n in b.split(",") if n]
    unknown = [n for n in names if n not in BENCHMARKS]
    if unknown:
        ap.error("unknown benchmark(s): %s" % ", ".join(unknown))
    failed = 0
    all_rows = []
    for name in names:
        rows = run_benchmark(args, P, M, name)
        all_rows += rows
        for r in rows:
            failed += not r.ok
            if not args.markdown:
                print("%-4s %-34s expected %-22s measured %-22s %s" % (
                    "ok" if r.ok else "FAIL", r.name, r.expected, r.measured, r.rule))
    if args.markdown:
        print("| benchmark | rule | expected | measured | public figure |")
        print("|---|---|---|---|---|")
        for r in all_rows:
            if r.name.endswith((".stats", ".empty", "_value", ".dcache", ".pinned", ".doc")) or \
                    r.name.startswith("conv3x3.") and r.name[8:] in ("sum", "first", "last"):
                continue
            print("| %s | %s | %s | %s | %s |" % (r.name, r.rule, r.expected, r.measured,
                                                  r.public or ""))
    print("%d checks, %d failed" % (len(all_rows), failed))
    return 1 if failed or not all_rows else 0


if __name__ == "__main__":
    sys.exit(main())
