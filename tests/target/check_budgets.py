#!/usr/bin/env python3
"""The Cortex-M7 image budgets (docs/cortex-m7.md), printed and checked:
  - flash (.text + .ARM.exidx + .data's load image) <= 256 KiB and static RAM (.data + .bss +
    .noinit + the stack) <= 128 KiB, from arm-none-eabi-size -A;
  - no ground tool in the image (the turntable calibrator: ChannelEstimator, ModuleCalibrator,
    the observability check, the table kinematics), from the demangled symbols;
  - no allocator or C++ runtime support symbol (malloc, free, calloc, realloc, _sbrk,
    operator new, __cxa_*) in the image, from arm-none-eabi-nm (the only operator delete is the
    platform's trap, platform/cortex-m7/common/src/runtime.cpp);
  - the worst stack of the 100 Hz path <= 8 KiB: from the compiler's per-function frames and
    call graph (-fcallgraph-info=su: the .ci files of every object in the image), completed
    with the disassembly for the functions without one (newlib's libm and libc, libgcc);
    root FirmwareApp::run_cycle, plus its caller's frame and the tick interrupt on top.

  check_budgets.py --elf IMAGE --objects BUILD_DIR [--root SYMBOL ...] [--caller SYMBOL]
                   [--interrupt SYMBOL] [--flash-max B] [--ram-max B] [--stack-max B]

Indirect calls (the task table's function pointers, the hal/seam virtual functions) are
resolved to every function whose address is stored in the image outside the vector table
(vtables, the task table, literal pools), the task functions (--task-pattern) only from the
scheduler that dispatches them (--dispatcher); a path never passes through the same function
twice (the firmware has no recursion: a cycle of direct calls fails the check). The result is
an upper bound: an indirect call is charged its deepest possible target.
"""
import argparse
import glob
import os
import re
import subprocess
import sys

FORBIDDEN = re.compile(r"^(malloc|free|calloc|realloc|_malloc_r|_free_r|_calloc_r|_realloc_r|_sbrk|_sbrk_r|"
                       r"_Znwj|_Znaj|_ZnwjRKSt9nothrow_t|_ZnajRKSt9nothrow_t|__cxa_\w+)$")
GROUND_TOOLS = re.compile(r"hins::calib::(ChannelEstimator|ModuleCalibrator|assess_observability|solve_masked|"
                          r"module_kinematics|TableMotion|turntable)")
EXC_FRAME_FP = 26 * 4 + 4  # the exception entry's extended frame with FP state (26 words), aligned to 8


def run(*cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def sizes(elf):
    sec = {}
    for line in run("arm-none-eabi-size", "-A", elf).splitlines():
        p = line.split()
        if len(p) >= 3 and p[0].startswith("."):
            sec[p[0]] = int(p[1])
    flash = sec.get(".text", 0) + sec.get(".ARM.exidx", 0) + sec.get(".data", 0)
    ram = sec.get(".data", 0) + sec.get(".bss", 0) + sec.get(".noinit", 0) + sec.get(".stack", 0)
    return flash, ram, sec


def symbols(elf):
    funcs = {}  # address (thumb bit cleared) -> name
    defined = set()
    names = {}  # every function symbol -> its address (aliases too: a C1 and a C2 constructor share one)
    for line in run("arm-none-eabi-nm", "--defined-only", elf).splitlines():
        p = line.split()
        if len(p) != 3:
            continue
        addr, kind, name = int(p[0], 16), p[1], p[2]
        defined.add(name)
        if kind in "TtWw":
            funcs.setdefault(addr & ~1, name)
            names[name] = addr & ~1
    return funcs, defined, names


def disassembly(elf):
    """Per function: frame bytes (pushes, vpushes, sub sp) and direct callees, from objdump."""
    frames, calls = {}, {}
    cur = None
    for line in run("arm-none-eabi-objdump", "-d", "--no-show-raw-insn", elf).splitlines():
        m = re.match(r"^[0-9a-f]+ <(.+)>:$", line)
        if m:
            cur = m.group(1)
            frames[cur] = 0
            calls[cur] = set()
            continue
        if cur is None or "\t" not in line:
            continue
        ins = line.split("\t", 1)[1].strip()
        m = re.match(r"(push|stmdb)(\.w)?\s+(sp!,\s*)?\{([^}]*)\}", ins)
        if m:
            regs = 0
            for part in m.group(4).split(","):
                part = part.strip()
                r = re.match(r"r(\d+)-r(\d+)", part)
                regs += int(r.group(2)) - int(r.group(1)) + 1 if r else 1
            frames[cur] += 4 * regs
            continue
        m = re.match(r"vpush\s+\{d(\d+)(?:-d(\d+))?\}", ins)
        if m:
            lo = int(m.group(1))
            hi = int(m.group(2)) if m.group(2) else lo
            frames[cur] += 8 * (hi - lo + 1)
            continue
        m = re.match(r"sub(w|\.w)?\s+sp,\s*(sp,\s*)?#(\d+)", ins)
        if m:
            frames[cur] += int(m.group(3))
            continue
        m = re.match(r"(bl|b|b\.w|blx)\s+[0-9a-f]+ <([^>+]+)>", ins)
        if m and m.group(2) != cur:
            calls[cur].add(m.group(2))
    return frames, calls


def ci_name(title):
    # Inline and comdat functions are titled "SOURCE_FILE:symbol" in the .ci files.
    return re.sub(r"^.*?\.(cpp|cc|c|hpp|h):", "", title)


def callgraph_info(objdir):
    frames, calls = {}, {}
    for path in glob.glob(os.path.join(objdir, "**", "*.ci"), recursive=True):
        for line in open(path, errors="replace"):
            m = re.match(r'node: \{ title: "([^"]+)" label: "(.*?)"', line)
            if m:
                f = re.search(r"\\n(\d+) bytes \(static\)", m.group(2))
                if f:
                    n = ci_name(m.group(1))
                    frames[n] = max(frames.get(n, 0), int(f.group(1)))
                continue
            m = re.match(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"', line)
            if m:
                calls.setdefault(ci_name(m.group(1)), set()).add(ci_name(m.group(2)))
    return frames, calls


def address_taken(elf, funcs):
    """Functions whose address (with the Thumb bit) is stored as a word in the image, outside
    the 48-word vector table."""
    out = os.path.join(os.path.dirname(os.path.abspath(elf)), ".image_for_stack_check.bin")
    subprocess.run(["arm-none-eabi-objcopy", "-O", "binary", elf, out], check=True)
    blob = open(out, "rb").read()
    os.remove(out)
    taken = set()
    for off in range(48 * 4, len(blob) - 3, 2):  # literal pools are word aligned, tables too; half-words cover both
        w = int.from_bytes(blob[off:off + 4], "little")
        if w & 1 and (w & ~1) in funcs:
            taken.add(funcs[w & ~1])
    return taken


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--elf", required=True)
    ap.add_argument("--objects", required=True, help="build folder holding the image's objects and .ci files")
    ap.add_argument("--root", action="append", default=[])
    ap.add_argument("--caller", help="the function that calls the root (its frame is added)")
    ap.add_argument("--interrupt", action="append", default=[], help="handlers that may preempt the path")
    ap.add_argument("--dispatcher", help="the one function that calls the tasks through the task table")
    ap.add_argument("--task-pattern", help="regex of the task functions (indirect targets of the dispatcher only)")
    ap.add_argument("--flash-max", type=int, default=256 * 1024)
    ap.add_argument("--ram-max", type=int, default=128 * 1024)
    ap.add_argument("--stack-max", type=int, default=8 * 1024)
    a = ap.parse_args()
    failures = []

    flash, ram, sec = sizes(a.elf)
    print(f"{os.path.basename(a.elf)}: flash {flash} B ({flash / 1024:.1f} KiB, budget {a.flash_max // 1024} KiB), "
          f"static RAM {ram} B ({ram / 1024:.1f} KiB, budget {a.ram_max // 1024} KiB: "
          f".data {sec.get('.data', 0)} + .bss {sec.get('.bss', 0)} + .noinit {sec.get('.noinit', 0)} + stack {sec.get('.stack', 0)})")
    if flash > a.flash_max:
        failures.append(f"flash {flash} B exceeds {a.flash_max} B")
    if ram > a.ram_max:
        failures.append(f"static RAM {ram} B exceeds {a.ram_max} B")

    funcs, defined, names = symbols(a.elf)
    bad = sorted(s for s in defined if FORBIDDEN.match(s))
    print(f"allocator / C++ runtime symbols: {', '.join(bad) if bad else 'none'}")
    if bad:
        failures.append("forbidden symbols: " + ", ".join(bad))
    ground = sorted({l.split(" ", 2)[2] for l in run("arm-none-eabi-nm", "-C", "--defined-only", a.elf).splitlines()
                     if len(l.split(" ", 2)) == 3 and GROUND_TOOLS.search(l.split(" ", 2)[2])})
    print(f"ground tools (turntable calibrator): {', '.join(ground[:5]) if ground else 'none'}")
    if ground:
        failures.append(f"{len(ground)} ground-tool symbols in a flight image")

    if a.root:
        ci_frames, ci_calls = callgraph_info(a.objects)
        dis_frames, dis_calls = disassembly(a.elf)
        in_image = set(names)
        by_addr = {}
        for n, ad in names.items():
            by_addr.setdefault(ad, []).append(n)
        def disassembled(f):  # objdump labels an address with one of its names
            for alias in by_addr.get(names.get(f), [f]):
                if alias in dis_frames:
                    return alias
            return f
        frame = lambda f: ci_frames[f] if f in ci_frames else dis_frames.get(disassembled(f), 0)
        def callees(f):
            c = ci_calls.get(f) if f in ci_frames else dis_calls.get(disassembled(f), set())
            return {g for g in (c or set()) if g in in_image or g == "__indirect_call"}
        taken = address_taken(a.elf, funcs) - set(a.interrupt)
        tasks = {t for t in taken if a.task_pattern and re.search(a.task_pattern, t)}
        taken_no_tasks = taken - tasks
        print(f"indirect-call targets: {len(taken)} address-taken functions, {len(tasks)} of them tasks "
              f"(called only by {a.dispatcher})")
        unknown = sorted(f for f in in_image if f not in ci_frames and disassembled(f) not in dis_frames)
        if unknown:
            print("functions without a frame size (counted 0):", ", ".join(unknown[:10]))

        # Cycles of direct calls (real recursion) fail the check.
        def direct_cycle():
            state = {}
            def visit(f, path):
                state[f] = 1
                for g in callees(f) - {"__indirect_call"}:
                    if state.get(g) == 1:
                        return path + [g]
                    if g not in state:
                        r = visit(g, path + [g])
                        if r:
                            return r
                state[f] = 2
                return None
            for f in in_image:
                if f not in state:
                    r = visit(f, [f])
                    if r:
                        return r
            return None
        cyc = direct_cycle()
        if cyc:
            failures.append("recursion: " + " -> ".join(cyc))

        memo = {}
        def worst(f, on_path):
            if f in memo:
                return memo[f]
            best, best_path, via_indirect = 0, [], False
            for g in callees(f):
                if g == "__indirect_call":
                    via_indirect = True
                    for t in (taken if f == a.dispatcher else taken_no_tasks):
                        if t in on_path:
                            continue
                        d, p = worst(t, on_path | {t})
                        if d > best:
                            best, best_path = d, ["(indirect) " + t] + p[1:] if p else [t]
                    continue
                if g in on_path:
                    continue
                d, p = worst(g, on_path | {g})
                if d > best:
                    best, best_path = d, p
            res = (frame(f) + best, [f] + best_path)
            if not via_indirect and not any(g in on_path for g in callees(f)):
                memo[f] = res  # independent of the path taken to it
            return res

        total = 0
        for root in a.root:
            d, path = worst(root, {root})
            print(f"worst stack from {root}: {d} B")
            for fn in path:
                print(f"    {frame(fn.replace('(indirect) ', '')):5d}  {fn}")
            total = max(total, d)
        caller = frame(a.caller) if a.caller else 0
        irq = 0
        for h in a.interrupt:
            d, _ = worst(h, {h})
            irq = max(irq, d + EXC_FRAME_FP)
        total += caller + irq
        print(f"100 Hz path: {total} B = path {total - caller - irq} + caller {a.caller} {caller} + "
              f"interrupt {irq} (handler and its {EXC_FRAME_FP}-byte FP exception frame); budget {a.stack_max} B")
        if total > a.stack_max:
            failures.append(f"stack {total} B exceeds {a.stack_max} B")

    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
