"""Fuzz the robot file: mutants of the packaged robots through what a user does next.

Each mutant (fuzz/mutate_toml.py; mutant i of seed s is always the same file) is written to
a file and run through the actions a builder takes after writing a robot file (fuzz/one_mutant.py;
this file runs the mutants in worker processes and writes the tally):

    load         Robot.load (the file's validation and the core's)
    solve        Robot.solve at the stance and at the CLI's default pose (the paper's goal),
                 every correction (`hexapose solve --robot FILE`)
    urdf         robot_to_urdf, parsed back as XML       (`hexapose export urdf`)
    mjcf         robot_to_mjcf compiled by MuJoCo        (`hexapose export mjcf`, SimRobot)
    sim          50 MuJoCo steps standing at the stance  (the experiment's first steps)
    plan         the default scenario at 100 Hz, none and rolling   (`hexapose plan`)
    calibration  the [calibration] mapping of the stance and of the planned motion
    walk         a 1 s tripod walk planned and solved, none and rolling   (`hexapose walk`)

and classified:

    refused   the load raised a HexaposeError: the CLI prints one `hexapose: error:` line
    accepted  loaded; every action gave a result or a HexaposeError (a clean line)
    crashed   some action raised anything else, gave a non-finite result or a model MuJoCo
              refuses, killed its process (a Rust panic that aborts, out of memory, a
              signal) or ran past --timeout (a hang)

Mutants run in-process in worker processes (one per core); a worker that dies is restarted
and the mutant it was running counted as crashed; one that runs a mutant past --timeout is
killed, restarted and the mutant counted as a hang. Workers run under an address-space
limit (--memory-mb), so a runaway allocation fails instead of taking the machine's memory.

Output folder (--out): summary.md (the table, also printed), summary.json, crashes.jsonl
(every crashed mutant: index, class, detail) and crashes/<class>/case-<i>.toml, the first
mutants of each class as reproducers (`hexapose solve --robot crashes/.../case-<i>.toml`,
or `python fuzz/fuzz_robot_file.py --replay FILE` for the traceback of every action).

    python fuzz/fuzz_robot_file.py                     # 100,000 mutants, seed 9, 2 workers
    python fuzz/fuzz_robot_file.py -n 2000 --out /tmp/fuzz
    python fuzz/fuzz_robot_file.py --case 1234         # mutant 1234 of the seed, traceback
    python fuzz/fuzz_robot_file.py --replay FILE.toml
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import multiprocessing
import multiprocessing.connection
import os
import pathlib
import re
import shutil
import signal
import sys
import tempfile
import time
import traceback
from dataclasses import dataclass, field
from typing import Any

from one_mutant import STAGES, Outcome, normalise, base_robots, make_mutant, run_mutant

REPRODUCERS_PER_CLASS = 3
DEFAULT_N = 100_000
DEFAULT_SEED = 9


# worker processes ----------------------------------------------------------------------------

def _worker(conn: Any, stage_slot: Any, done: Any, seed: int, tmp: str, stderr_path: str,
            memory_mb: int) -> None:
    """Run mutants sent as indices until None; answer (index, Outcome) for each."""
    fd = os.open(stderr_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    os.dup2(fd, 2)  # a Rust abort writes its reason here, where the parent finds it
    if memory_mb > 0 and os.name == "posix":
        import resource

        limit = memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    os.environ.setdefault("MUJOCO_GL", "egl")
    os.environ["RUST_BACKTRACE"] = "0"  # the panic's message, not 30 lines of frames
    import hexapose  # noqa: F401 - the import cost is paid once per worker, not per mutant

    bases = base_robots()
    path = pathlib.Path(tmp) / f"mutant-{os.getpid()}.toml"
    conn.send("ready")
    while True:
        i = conn.recv()
        if i is None:
            return
        try:
            data, _ = make_mutant(bases, seed, i)
        except Exception:  # a bug of the fuzzer, not of hexapose: stop the run, loudly
            conn.send((i, traceback.format_exc()))
            return
        path.write_bytes(data)
        conn.send((i, run_mutant(path, stage_slot, done)))


class _Worker:
    def __init__(self, ctx: Any, seed: int, tmp: str, n: int, memory_mb: int) -> None:
        self.stderr_path = os.path.join(tmp, f"worker-{n}.stderr")
        self.conn, child = ctx.Pipe()
        self.stage = ctx.Value("i", 0, lock=False)  # the stage running now
        self.done = ctx.Array("u", len(STAGES), lock=False)  # each stage's outcome so far
        self.process = ctx.Process(target=_worker, daemon=True,
                                   args=(child, self.stage, self.done, seed, tmp, self.stderr_path,
                                         memory_mb))
        self.process.start()
        child.close()
        if self.conn.recv() != "ready":
            raise RuntimeError("worker did not start")
        self.case: int | None = None
        self.started = 0.0

    def send(self, i: int) -> None:
        self.case, self.started = i, time.monotonic()
        self.done[:] = "-" * len(STAGES)
        self.conn.send(i)

    def lost(self, cls: str, detail: str) -> Outcome:
        """The outcome of the mutant that killed or hung this worker: the stages it had
        finished, and `cls` for the one it was in."""
        codes = {"o": "ok", "r": "refused", "s": "skipped", "c": "crashed"}
        stages = {s: codes[c] for s, c in zip(STAGES, self.done) if c in codes}
        stages[STAGES[self.stage.value]] = cls
        return Outcome(kind="crashed", stages=stages, crash=cls, detail=detail)

    def death(self) -> str:
        """Why the process ended: its signal or status and the last line it wrote."""
        self.process.join(5)
        code = self.process.exitcode
        how = (f"killed by {signal.Signals(-code).name}" if code is not None and code < 0
               else f"exited with status {code}")
        try:
            lines = [x.strip() for x in pathlib.Path(self.stderr_path).read_text(errors="replace").splitlines()
                     if x.strip()]
        except OSError:
            lines = []
        # the reason: Rust's "memory allocation of N bytes failed", or the line after
        # "thread ... panicked at FILE:" (the panic message), else the last line written
        reason = lines[-1] if lines else ""
        for k, line in enumerate(lines):
            if line.startswith("memory allocation of") or "fatal" in line.lower():
                reason = line
                break
            if "panicked at" in line:
                reason = line.split("panicked at", 1)[1].strip() + (f" {lines[k + 1]}" if k + 1 < len(lines) else "")
                break
        return how + (f": {reason}" if reason else "")

    def stop(self) -> None:
        if self.process.is_alive():
            self.process.kill()
        self.process.join(5)


# the run -------------------------------------------------------------------------------------

@dataclass
class Tally:
    tried: int = 0
    kinds: collections.Counter = field(default_factory=collections.Counter)
    stages: dict[str, collections.Counter] = field(
        default_factory=lambda: {s: collections.Counter() for s in STAGES})
    crashes: dict[str, list[int]] = field(default_factory=lambda: collections.defaultdict(list))
    unnamed_refusals: list[tuple[int, str]] = field(default_factory=list)


def fuzz(n: int, seed: int, jobs: int, timeout: float, memory_mb: int, out: pathlib.Path,
         progress: bool) -> tuple[Tally, float]:
    bases = base_robots()
    tally = Tally()
    out.mkdir(parents=True, exist_ok=True)
    shutil.rmtree(out / "crashes", ignore_errors=True)
    (out / "crashes").mkdir()
    crash_log = (out / "crashes.jsonl").open("w", encoding="utf-8")
    ctx = multiprocessing.get_context("fork" if sys.platform.startswith("linux") else "spawn")
    tmp = tempfile.mkdtemp(prefix="hexapose-fuzz-", dir="/dev/shm" if os.path.isdir("/dev/shm") else None)
    workers = [_Worker(ctx, seed, tmp, k, memory_mb) for k in range(jobs)]
    start = time.monotonic()
    next_case = 0
    last_report = start

    def record(i: int, o: Outcome) -> None:
        tally.tried += 1
        tally.kinds[o.kind] += 1
        for s in STAGES:
            tally.stages[s][o.stages.get(s, "skipped") if o.stages.get(s, "skipped") in
                            ("ok", "refused", "skipped") else "crashed"] += 1
        if o.kind == "refused" and not o.refusal.startswith(f"{_mutant_label(tmp)}") \
                and len(tally.unnamed_refusals) < 20:
            tally.unnamed_refusals.append((i, o.refusal))
        if o.crash is not None:
            tally.crashes[o.crash].append(i)
            crash_log.write(json.dumps({"case": i, "class": o.crash, "detail": o.detail}) + "\n")
            if len(tally.crashes[o.crash]) <= REPRODUCERS_PER_CLASS:
                data, how = make_mutant(bases, seed, i)
                folder = out / "crashes" / _slug(o.crash)
                folder.mkdir(exist_ok=True)
                (folder / f"case-{i}.toml").write_bytes(data)
                (folder / f"case-{i}.txt").write_text(
                    f"class: {o.crash}\nmutant {i} of seed {seed}: {how}\n\n{o.detail}\n", encoding="utf-8")

    try:
        for w in workers:
            if next_case < n:
                w.send(next_case)
                next_case += 1
        while any(w.case is not None for w in workers):
            busy = [w for w in workers if w.case is not None]
            ready = multiprocessing.connection.wait([w.conn for w in busy], timeout=0.5)
            now = time.monotonic()
            for k, w in enumerate(workers):
                if w.case is None:
                    continue
                outcome: Outcome | None = None
                if w.conn in ready:
                    try:
                        i, outcome = w.conn.recv()
                    except (EOFError, OSError):
                        outcome = None
                    if outcome is None:  # the process died in the middle of the mutant
                        death = w.death()
                        outcome = w.lost(f"{STAGES[w.stage.value]}: process died ({normalise(death)})", death)
                        i = w.case
                        w.stop()
                        workers[k] = w = _Worker(ctx, seed, tmp, k, memory_mb)
                elif now - w.started > timeout:
                    cls = f"{STAGES[w.stage.value]}: hang (over {timeout:g} s)"
                    outcome = w.lost(cls, cls)
                    i = w.case
                    w.stop()
                    workers[k] = w = _Worker(ctx, seed, tmp, k, memory_mb)
                if outcome is None:
                    continue
                if isinstance(outcome, str):
                    raise RuntimeError(f"the fuzzer failed making mutant {i}:\n{outcome}")
                record(i, outcome)
                w.case = None
                if next_case < n:
                    w.send(next_case)
                    next_case += 1
            if progress and now - last_report > 10:
                last_report = now
                rate = tally.tried / (now - start)
                print(f"  {tally.tried:>7} / {n}  {rate:6.1f}/s  refused {tally.kinds['refused']} "
                      f"accepted {tally.kinds['accepted']} crashed {tally.kinds['crashed']}",
                      file=sys.stderr, flush=True)
    finally:
        for w in workers:
            try:
                w.conn.send(None)
            except OSError:
                pass
            w.stop()
        crash_log.close()
        shutil.rmtree(tmp, ignore_errors=True)
    return tally, time.monotonic() - start


def _mutant_label(tmp: str) -> str:
    return tmp  # every worker's mutant file lies in `tmp`; a load error names that file


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "-", text).strip("-")[:80]


def summary_markdown(t: Tally, seconds: float, seed: int, jobs: int) -> str:
    pct = (lambda k: 100.0 * k / t.tried) if t.tried else (lambda k: 0.0)
    lines = [
        f"{t.tried:,} mutants of seed {seed} in {seconds:.0f} s on {jobs} worker(s): "
        f"{t.tried / seconds:.0f} mutants/s",
        "",
        "| outcome | mutants | share |",
        "| --- | ---: | ---: |",
    ]
    for kind in ("refused", "accepted", "crashed"):
        lines.append(f"| {kind} | {t.kinds[kind]:,} | {pct(t.kinds[kind]):.2f} % |")
    lines += ["", "| action | ok | refused | crashed | not run |", "| --- | ---: | ---: | ---: | ---: |"]
    for s in STAGES:
        c = t.stages[s]
        lines.append(f"| {s} | {c['ok']:,} | {c['refused']:,} | {c['crashed']:,} | {c['skipped']:,} |")
    lines += ["", f"{len(t.crashes)} distinct crash classes:", ""]
    if t.crashes:
        lines += ["| class | mutants | first mutant |", "| --- | ---: | ---: |"]
        for cls, cases in sorted(t.crashes.items(), key=lambda kv: -len(kv[1])):
            lines.append(f"| {cls.replace('|', '/')} | {len(cases):,} | {cases[0]} |")
    if t.unnamed_refusals:
        lines += ["", f"{len(t.unnamed_refusals)}+ refusals do not start with the file's name, e.g.:", ""]
        for i, message in t.unnamed_refusals[:5]:
            lines.append(f"- mutant {i}: `{message[:160]}`")
    return "\n".join(lines) + "\n"


DOCS_BEGIN = "<!-- fuzz figures: begin (make fuzz writes this part) -->"
DOCS_END = "<!-- fuzz figures: end -->"


def write_docs(path: pathlib.Path, summary: str) -> None:
    """Replace the text between the markers of `path` with `summary`."""
    text = path.read_text(encoding="utf-8")
    head, begin, rest = text.partition(DOCS_BEGIN)
    _, end, tail = rest.partition(DOCS_END)
    if not begin or not end:
        raise SystemExit(f"{path}: no {DOCS_BEGIN!r} ... {DOCS_END!r} markers")
    path.write_text(f"{head}{DOCS_BEGIN}\n{summary}{DOCS_END}{tail}", encoding="utf-8")


# one mutant by hand --------------------------------------------------------------------------

def replay(path: pathlib.Path) -> int:
    """Run one file through every stage in this process, printing each stage's outcome and
    the traceback of a crash."""
    import hexapose  # noqa: F401

    o = run_mutant(path, verbose=True)
    for s in STAGES:
        print(f"{s:12} {o.stages.get(s, 'skipped')}")
    if o.refusal:
        print(f"refused: {o.refusal}")
    print(f"outcome: {o.kind}")
    return 1 if o.kind == "crashed" else 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=DEFAULT_N, help="mutants to run (default %(default)s)")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED, help="default %(default)s")
    parser.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1),
                        help="worker processes (default %(default)s)")
    parser.add_argument("--timeout", type=float, default=10.0,
                        help="s per mutant before it counts as a hang (default %(default)s)")
    parser.add_argument("--memory-mb", type=int, default=3072,
                        help="address-space limit per worker, MB; 0 for none (default %(default)s)")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("fuzz-out"),
                        help="output folder (default %(default)s)")
    parser.add_argument("--case", type=int, help="write mutant CASE of --seed to --out and replay it")
    parser.add_argument("--replay", type=pathlib.Path, metavar="FILE", help="run one robot file")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    parser.add_argument("--docs", type=pathlib.Path, metavar="FILE",
                        help="also write the summary into FILE, between its fuzz-figures markers")
    args = parser.parse_args()

    try:
        import hexapose  # noqa: F401
    except ImportError as exc:  # the bindings are not built: say so, do not invent numbers
        print(f"fuzz_robot_file: cannot import hexapose ({exc}); run `make build` first", file=sys.stderr)
        return 1
    if args.replay is not None:
        return replay(args.replay)
    if args.case is not None:
        data, how = make_mutant(base_robots(), args.seed, args.case)
        args.out.mkdir(parents=True, exist_ok=True)
        path = args.out / f"case-{args.case}.toml"
        path.write_bytes(data)
        print(f"{path}: mutant {args.case} of seed {args.seed}: {how}")
        return replay(path)

    tally, seconds = fuzz(args.n, args.seed, args.jobs, args.timeout, args.memory_mb, args.out,
                          not args.quiet)
    text = summary_markdown(tally, seconds, args.seed, args.jobs)
    (args.out / "summary.md").write_text(text, encoding="utf-8")
    (args.out / "summary.json").write_text(json.dumps({
        "seed": args.seed, "tried": tally.tried, "seconds": seconds, "jobs": args.jobs,
        "mutants_per_s": tally.tried / seconds if seconds else math.nan,
        "outcomes": dict(tally.kinds), "stages": {s: dict(c) for s, c in tally.stages.items()},
        "crash_classes": {c: {"mutants": len(v), "first": v[:REPRODUCERS_PER_CLASS]}
                          for c, v in tally.crashes.items()},
    }, indent=2) + "\n", encoding="utf-8")
    print(text)
    print(f"crash list and reproducers: {args.out}/crashes.jsonl, {args.out}/crashes/")
    if args.docs is not None:
        write_docs(args.docs, text)
        print(f"updated {args.docs}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
