"""Notebooks for the grader: each run in its own limited subprocess, only its check() calls kept.

:mod:`rocketlib.grade` hands every notebook (``*.ipynb``) of its inputs to :func:`run_notebook`.
The notebook's code cells run in order in a fresh ``python -I`` process, this file run as a
script, in which :func:`~rocketlib.exercises.check` is replaced by a recorder: each call's
exercise id, answer, unit and seed are written, as one JSON line each, to a file the parent
reads afterwards. The child never grades: it has no course key, and the parent grades the
recorded answers itself against the student's own variant (:func:`answers_of` turns the calls
into answers of the answer-file format). In the child, the solvers of the course's assessed
exercises are stubs raising :class:`~rocketlib.exercises.GradedByInstructor`, as in the
student edition, so the notebook cannot ask this copy of rocketlib for their answers.

Why a plain Python process and not a Jupyter kernel: a kernel talks to its client over ZeroMQ
sockets, which a process without a network cannot open, it is two processes to limit instead of
one, and it needs ipykernel and nbclient where the grader runs (Gradescope's image too). The
code cells run with ``exec`` in one namespace, in order, as "Run all" would run them. An error
in a cell is recorded and the next cell runs (as ``nbconvert --allow-errors`` does), so a
broken cell costs only the checks that need it. IPython's own syntax is dropped: a line that
starts with ``%`` or ``!`` (a magic, a shell command) becomes ``pass``, a cell that starts with
``%%`` is skipped; the last expression of a cell is not displayed.

The limits (:class:`Limits`):

* time: the parent stops the child at ``time`` seconds of wall clock (``RLIMIT_CPU`` stops it
  at about as much CPU time), and the calls recorded before then are graded;
* memory: ``RLIMIT_AS``, the address space (an allocation beyond it is a ``MemoryError`` in
  the cell that asked);
* files: the working folder (and ``HOME``, ``TMPDIR``) is a fresh temporary folder, removed
  afterwards; ``RLIMIT_FSIZE`` caps any one file it writes. On Linux 5.13 and later,
  Landlock then confines the child: it may write only inside that folder and read only the
  Python installation, rocketlib and the system's own folders (``/usr``, ``/lib``, ``/etc``,
  ``/dev``, ``/proc``), never the instructor's files (the course key, the other
  submissions); Landlock also refuses TCP connections (kernel 6.7 and later) and signals to
  processes outside the child (6.12). Where the kernel has no Landlock the child can write
  wherever the user running the grader can, and the summary says so;
* network: the child runs under ``unshare -rn --pid --fork --kill-child`` (util-linux, where
  unprivileged user namespaces are allowed), in a network namespace of its own with no
  interface up, and a PID namespace whose processes all die with it. Where ``unshare`` is
  missing or refused (macOS, most Docker containers, Gradescope's too), it runs without, and
  the summary says so;
* processes: ``RLIMIT_NPROC`` allows ``processes`` more than the user already runs (it counts
  every process of the user; the kernel ignores it for root); the child is the leader of a
  session of its own, and the whole session is killed when it ends;
* output: stdout and stderr are read through one pipe, and at more than ``output`` bytes the
  child is stopped; the output itself is not kept.

Nothing the child writes reaches a student: the feedback names a stopped run's reason and an
error's built-in exception type in the parent's words only (a notebook could otherwise print
whatever it read into its own feedback).
"""

from __future__ import annotations

import builtins
import json
import math
import os
import shutil
import signal
import sys
import tempfile
import time
from dataclasses import dataclass
from functools import cache
from pathlib import Path

__all__ = ["Limits", "NotebookRun", "answers_of", "code_cells", "python_source", "run_notebook"]

_MiB = 2**20
_UNSHARE = ("unshare", "-rn", "--pid", "--fork", "--kill-child")


def _require_positive(name, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0 \
            or not math.isfinite(value):
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")


@dataclass(frozen=True)
class Limits:
    """The limits of one notebook's run.

    Attributes
    ----------
    time : float
        Wall-clock seconds the notebook may run [s]; its CPU time is capped about the same.
    memory : int
        Bytes of address space (``RLIMIT_AS``); about 0.3 GiB go to Python, numpy,
        matplotlib and rocketlib before the first cell runs.
    output : int
        Bytes the notebook may print (stdout and stderr together); the recorded calls are
        capped the same.
    file_size : int
        Bytes of any one file it writes (``RLIMIT_FSIZE``).
    processes : int
        Processes (threads count) it may start beyond those the user already runs.
    """

    time: float = 60.0
    memory: int = 2048 * _MiB
    output: int = 1 * _MiB
    file_size: int = 16 * _MiB
    processes: int = 16

    def __post_init__(self):
        for name in ("time", "memory", "output", "file_size", "processes"):
            _require_positive(name, getattr(self, name))


@dataclass(frozen=True)
class NotebookRun:
    """What one notebook's run left: its check() calls and how it ended.

    Attributes
    ----------
    calls : tuple of dict
        The check() calls recorded, in the order they ran: ``exercise``, ``answer``,
        ``unit``, ``seed``, ``cell``, as the child wrote them (untrusted: check every field).
    cells : int
        The code cells the child started.
    stopped : str
        ``""`` when every cell ran; else why the run ended early, in the parent's words.
    errors : tuple
        ``(cell number, exception type, message)`` of each cell that raised, as the child
        reported them (untrusted text: for the instructor's summary, not for feedback).
    unconfined : tuple of str
        The limits this machine could not set (``"network"``, ``"files"``, an rlimit by
        name), for the summary.
    """

    calls: tuple
    cells: int
    stopped: str
    errors: tuple
    unconfined: tuple

    def report(self, name):
        """``(detail, lines)``: the run in a line for the instructor's summary, and in the
        parent's own words for the student's feedback (no text of the notebook's)."""
        detail = [f"{self.cells} cell(s) run, {len(self.calls)} check() call(s) recorded"]
        lines = []
        if self.stopped:
            detail.append(f"stopped: {self.stopped}")
            lines.append(f"{name}: stopped, {self.stopped}; the check() calls before are graded")
        for cell, kind, message in self.errors[:3]:
            detail.append(f"cell {cell} raised {kind}: {message}")
        if len(self.errors) > 3:
            detail.append(f"{len(self.errors) - 3} more cell(s) raised")
        for cell, kind, _ in self.errors:
            number = cell if isinstance(cell, int) and not isinstance(cell, bool) else "?"
            lines.append(f"{name}: cell {number} raised "
                         + (kind if kind in _EXCEPTIONS else "an exception"))
        if self.unconfined:
            detail.append(f"not confined here: {', '.join(self.unconfined)}")
        return "; ".join(detail), lines


def code_cells(path):
    """The code cells' sources of a notebook file, in order.

    Raises
    ------
    ValueError
        For a file that is not JSON or not a notebook (nbformat 4, with a list of cells).
    """
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ValueError(f"not JSON: {error}") from None
    if not isinstance(data, dict) or data.get("nbformat") != 4 \
            or not isinstance(data.get("cells"), list):
        raise ValueError("not a Jupyter notebook (nbformat 4 with a list of cells)")
    sources = []
    for cell in data["cells"]:
        if isinstance(cell, dict) and cell.get("cell_type") == "code":
            source = cell.get("source", "")
            source = "".join(source) if isinstance(source, list) else source
            if not isinstance(source, str):
                raise ValueError("not a Jupyter notebook (a code cell's source is not text)")
            sources.append(source)
    return sources


def python_source(cell):
    """A code cell's source as plain Python: IPython's ``%`` and ``!`` lines become ``pass``,
    a ``%%`` cell magic empties the cell.

    Examples
    --------
    >>> print(python_source("%matplotlib inline\\nx = 1\\nif x:\\n    !ls"))
    pass
    x = 1
    if x:
        pass
    """
    if cell.lstrip().startswith("%%"):
        return ""
    lines = []
    for line in cell.splitlines():
        body = line.lstrip()
        lines.append(line[:len(line) - len(body)] + "pass" if body.startswith(("%", "!"))
                     else line)
    return "\n".join(lines)


@cache
def _unshare_works():
    """Whether ``unshare -rn --pid --fork --kill-child`` runs here (asked once)."""
    import subprocess

    if not sys.platform.startswith("linux") or shutil.which("unshare") is None:
        return False
    try:
        return subprocess.run([*_UNSHARE, "true"], capture_output=True, timeout=10).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False


def _user_processes():
    """How many processes (threads) the user runs, from /proc; None where there is none."""
    uid, count = os.getuid(), 0
    try:
        for entry in os.scandir("/proc"):
            if entry.name.isdigit():
                try:
                    status = Path(entry.path, "status").read_text()
                except OSError:
                    continue
                fields = dict(line.split(":", 1) for line in status.splitlines() if ":" in line)
                if int(fields.get("Uid", "-1").split()[0]) == uid:
                    count += int(fields.get("Threads", "1"))
    except OSError:
        return None
    return count


def _rlimits(limits):
    """The child's rlimits, name -> (soft, hard), which it sets on itself before it reads the
    cells (set by the child, not in a preexec function: the grader may run threads)."""
    cpu = math.ceil(limits.time) + 1
    rlimits = {"RLIMIT_AS": (limits.memory,) * 2, "RLIMIT_CPU": (cpu, cpu + 1),
               "RLIMIT_FSIZE": (limits.file_size,) * 2, "RLIMIT_CORE": (0, 0)}
    nproc = None if os.getuid() == 0 else _user_processes()
    if nproc is not None:
        rlimits["RLIMIT_NPROC"] = (nproc + limits.processes,) * 2
    return rlimits


def _why(returncode, done):
    """Why a run ended early, from its exit status; "" when it finished."""
    if returncode == 0 and done:
        return ""
    if returncode < 0 or returncode > 128:  # a signal (unshare exits 128 + its number)
        number = -returncode if returncode < 0 else returncode - 128
        reason = {signal.SIGXCPU: "it used up its CPU time",
                  signal.SIGXFSZ: "it wrote a file over the size limit",
                  signal.SIGKILL: "it was killed (out of memory?)"}
        try:
            return reason.get(number, f"it ended by {signal.Signals(number).name}")
        except ValueError:
            return f"it ended with status {returncode}"
    return f"it ended with status {returncode} before its last cell"


def run_notebook(cells, *, assessed=(), limits=Limits()):
    """Run a notebook's code cells in a limited subprocess and record its check() calls.

    Parameters
    ----------
    cells : sequence of str
        The code cells' sources, from :func:`code_cells`.
    assessed : sequence of str
        The exercise ids whose solvers the child must not hold.
    limits : Limits
        Time, memory, output, file size and processes.

    Returns
    -------
    NotebookRun
    """
    if not sys.platform.startswith(("linux", "darwin")):
        raise ValueError(f"notebooks are graded on Linux or macOS only, not on {sys.platform}")
    import subprocess  # here, not at the top: grade (and so this module) loads under Pyodide

    root = Path(__file__).resolve().parents[1]  # the rocketlib this grader is, for the child
    unconfined = () if _unshare_works() else ("network",)
    with tempfile.TemporaryDirectory(prefix="rocketlib-notebook-") as temporary:
        work = Path(temporary, "work")
        work.mkdir()
        inputs = Path(temporary, "cells.json")
        inputs.write_text(json.dumps({"cells": list(cells), "assessed": list(assessed),
                                      "rlimits": _rlimits(limits)}))
        env = {"PATH": os.defpath, "HOME": str(work), "TMPDIR": str(work), "LC_ALL": "C.UTF-8",
               "MPLBACKEND": "Agg", "MPLCONFIGDIR": str(work / ".matplotlib"),
               "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
        with open(Path(temporary, "record.jsonl"), "w+b") as record:
            command = [sys.executable, "-I", str(Path(__file__).resolve()), str(root),
                       str(inputs), str(record.fileno())]
            process = subprocess.Popen(
                [*(_UNSHARE if not unconfined else ()), *command], cwd=work, env=env,
                stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                pass_fds=(record.fileno(),), start_new_session=True)
            stopped = _watch(process, limits)
            record.seek(0)
            lines = record.read(limits.output + 1).splitlines()
    events = []
    for line in lines:
        try:
            event = json.loads(line)
        except (UnicodeDecodeError, ValueError):
            continue
        if isinstance(event, dict):
            events.append(event)
    done = any(e.get("event") == "done" for e in events)
    if not any(e.get("event") == "landlock" and e.get("abi") for e in events):
        unconfined += ("files",)
    unconfined += tuple(f"{e.get('name')}" for e in events if e.get("event") == "unlimited"
                        and e.get("name") in ("RLIMIT_AS", "RLIMIT_CPU", "RLIMIT_FSIZE",
                                              "RLIMIT_NPROC"))
    return NotebookRun(
        calls=tuple(e for e in events if e.get("event") == "check"),
        cells=sum(1 for e in events if e.get("event") == "cell"),
        stopped=stopped or _why(process.returncode, done),
        errors=tuple((e.get("cell"), str(e.get("type"))[:80], str(e.get("message"))[:200])
                     for e in events if e.get("event") == "error"),
        unconfined=unconfined)


def _watch(process, limits):
    """Read the child's output until it ends; stop it at the time or output limit."""
    import selectors
    import subprocess

    deadline = time.monotonic() + limits.time
    read = 0
    stopped = ""
    with selectors.DefaultSelector() as selector:
        selector.register(process.stdout, selectors.EVENT_READ)
        while not stopped:
            left = deadline - time.monotonic()
            if left <= 0:
                stopped = f"it ran out of time (the limit is {limits.time:g} s)"
            elif not selector.select(timeout=min(left, 0.2)):
                if process.poll() is not None:  # ended, though something keeps the pipe open
                    break
            else:
                chunk = os.read(process.stdout.fileno(), 65536)
                if not chunk:
                    break
                read += len(chunk)
                if read > limits.output:
                    stopped = f"it printed more than {limits.output:,} bytes"
    if not stopped:
        try:
            process.wait(timeout=max(deadline - time.monotonic(), 0.1))
        except subprocess.TimeoutExpired:
            stopped = f"it ran out of time (the limit is {limits.time:g} s)"
    try:
        os.killpg(process.pid, signal.SIGKILL)  # its session: whatever it started, too
    except (ProcessLookupError, PermissionError):
        pass
    process.wait()
    process.stdout.close()
    return stopped


def _number(value):
    """A finite float, or None."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value) if math.isfinite(value) else None


def answers_of(run, *, exercises):
    """The recorded check() calls as answers of the answer-file format, and what was not.

    Parameters
    ----------
    run : NotebookRun
    exercises : mapping
        Exercise id -> :class:`~rocketlib.exercises.Exercise` (for the parts' names).

    Returns
    -------
    (list of dict, list of str)
        The answers (``exercise``, ``part``, ``value``, ``unit``, and ``seed`` where the
        call gave one), in the order of the calls; and why each call that gave none was
        not taken, in words that repeat nothing the notebook wrote.
    """
    answers, problems = [], []
    for number, call in enumerate(run.calls, start=1):
        exercise = call.get("exercise")
        if not isinstance(exercise, str) or exercise not in exercises:
            problems.append(f"check() call {number}: not an exercise of the book")
            continue
        parts = [p.name for p in exercises[exercise].parts]
        answer, unit = call.get("answer"), call.get("unit")
        if not isinstance(answer, dict) or unit is not None and not isinstance(unit, str):
            problems.append(f"check() call {number} ({exercise}): not an answer check() takes")
            continue
        if "parts" in answer and isinstance(answer["parts"], dict) and unit is None:
            given = answer["parts"].items()
        elif ("number" in answer or "pair" in answer) and len(parts) == 1:
            pair = answer.get("pair")
            given = [(parts[0], [answer.get("number"), unit] if "number" in answer
                      else pair if isinstance(pair, list) and len(pair) == 2 and unit is None
                      else None)]
        else:
            problems.append(f"check() call {number} ({exercise}): not an answer check() takes")
            continue
        for part, item in given:
            value, unit_of = item if isinstance(item, list) and len(item) == 2 else (None, None)
            if part not in parts or _number(value) is None \
                    or unit_of is not None and not isinstance(unit_of, str):
                problems.append(f"check() call {number} ({exercise}): a part that is not a "
                                f"number of {', '.join(parts)}")
                continue
            answer_ = {"exercise": exercise, "part": part, "value": _number(value),
                       "unit": unit_of}
            if call.get("seed") is not None:
                answer_["seed"] = call["seed"]
            answers.append(answer_)
    return answers, problems


# ----- the child: run by path as `python -I grade_notebooks.py ROOT CELLS FD` -----

_EXCEPTIONS = frozenset(name for name, value in vars(builtins).items()
                        if isinstance(value, type) and issubclass(value, BaseException))


def _plain(value):
    """A check() argument as JSON: numbers as floats, a pair, a dict of parts."""
    if isinstance(value, dict):
        return {"parts": {str(k): _plain_item(v) for k, v in value.items()}}
    if isinstance(value, tuple):
        return {"pair": _plain_item(value)}
    return {"number": _plain_number(value)}


def _plain_item(item):
    if isinstance(item, tuple) and len(item) == 2:
        return [_plain_number(item[0]), item[1] if isinstance(item[1], str) else None]
    return [_plain_number(item), None]


def _plain_number(value):
    try:
        return float(value) if not isinstance(value, (str, bytes, bool)) else None
    except (TypeError, ValueError, OverflowError):
        return None


class _Recorded:
    """What the recording check() returns: no verdict (the grader gives it)."""

    correct = complete = None
    unanswered = ()

    def __init__(self, exercise_id):
        self.exercise_id = exercise_id

    def __repr__(self):
        return f"{self.exercise_id}: recorded; graded by your instructor."


_LANDLOCK = {"execute": 1 << 0, "write_file": 1 << 1, "read_file": 1 << 2, "read_dir": 1 << 3}


def _landlock(writable, readable):
    """Confine this process with Landlock: write only under ``writable``, read only there and
    under ``readable``; no TCP, no signals out. Returns the ABI version, 0 where it failed."""
    import ctypes

    if not sys.platform.startswith("linux"):
        return 0
    libc = ctypes.CDLL(None, use_errno=True)
    libc.syscall.restype = ctypes.c_long
    create, add, restrict = 444, 445, 446  # the same numbers on every architecture
    abi = libc.syscall(create, None, ctypes.c_size_t(0), ctypes.c_uint32(1))
    if abi < 1:
        return 0
    every = (1 << 13) - 1 | (1 << 13 if abi >= 2 else 0) | (1 << 14 if abi >= 3 else 0) \
        | (1 << 15 if abi >= 5 else 0)
    file_rights = (_LANDLOCK["execute"] | _LANDLOCK["write_file"] | _LANDLOCK["read_file"]
                   | (1 << 14 if abi >= 3 else 0) | (1 << 15 if abi >= 5 else 0))

    class Ruleset(ctypes.Structure):
        _fields_ = [("fs", ctypes.c_uint64), ("net", ctypes.c_uint64),
                    ("scoped", ctypes.c_uint64)]

    class PathBeneath(ctypes.Structure):
        _pack_ = 1
        _fields_ = [("allowed", ctypes.c_uint64), ("parent_fd", ctypes.c_int32)]

    size = 8 if abi < 4 else 16 if abi < 6 else 24
    ruleset = Ruleset(every, 0b11 if abi >= 4 else 0, 0b11 if abi >= 6 else 0)
    fd = libc.syscall(create, ctypes.byref(ruleset), ctypes.c_size_t(size), ctypes.c_uint32(0))
    if fd < 0:
        return 0
    reading = _LANDLOCK["execute"] | _LANDLOCK["read_file"] | _LANDLOCK["read_dir"]
    rules = [(p, reading) for p in readable] + [(writable, every), ("/dev/null", file_rights)]
    for path, rights in rules:
        try:
            parent = os.open(path, os.O_PATH | os.O_CLOEXEC)
        except OSError:
            continue
        if not os.path.isdir(path):
            rights &= file_rights
        libc.syscall(add, fd, 1, ctypes.byref(PathBeneath(rights, parent)), 0)
        os.close(parent)
    libc.prctl(38, 1, 0, 0, 0)  # PR_SET_NO_NEW_PRIVS, which restrict_self requires
    done = libc.syscall(restrict, fd, 0) == 0
    os.close(fd)
    return abi if done else 0


def _child(root, inputs, record_fd):
    """Run the cells of ``inputs`` with check() recording into ``record_fd``."""
    out = os.fdopen(record_fd, "w", buffering=1, encoding="utf-8")

    def record(**event):
        out.write(json.dumps(event) + "\n")

    import resource

    data = json.loads(Path(inputs).read_text(encoding="utf-8"))
    for name, (soft, hard) in data["rlimits"].items():
        try:
            resource.setrlimit(getattr(resource, name), (soft, hard))
        except (AttributeError, ValueError, OSError):  # e.g. RLIMIT_AS on macOS
            record(event="unlimited", name=name)
    sys.path.insert(0, root)
    import numpy  # noqa: F401  (loaded before the confinement, like rocketlib)

    import rocketlib.exercises
    from rocketlib.exercises import checker, registry

    def stub(**_values):
        raise registry.GradedByInstructor("graded by your instructor")

    for exercise_id in data["assessed"]:
        solver = registry._SOLVERS.get(exercise_id)
        for name, module in list(sys.modules.items()):  # the solver by its own name, too
            if solver is not None and name.startswith("rocketlib.") and module is not None:
                for attribute, value in list(vars(module).items()):
                    if value is solver:
                        setattr(module, attribute, stub)
        registry._SOLVERS[exercise_id] = stub
    registry._solve.cache_clear()
    cell = 0

    def check(exercise_id, answer, unit=None, *, seed=None):
        record(event="check", exercise=exercise_id if isinstance(exercise_id, str) else None,
               answer=_plain(answer), unit=unit if isinstance(unit, str) else None,
               seed=seed if isinstance(seed, int) and not isinstance(seed, bool) else None,
               cell=cell)
        return _Recorded(exercise_id)

    rocketlib.exercises.check = checker.check = check
    readable = {sys.prefix, sys.base_prefix, sys.exec_prefix, sys.base_exec_prefix, root,
                *(p for p in sys.path if p and os.path.isdir(p)),
                "/usr", "/lib", "/lib64", "/etc", "/dev", "/proc", "/sys/devices/system/cpu"}
    record(event="landlock", abi=_landlock(os.getcwd(), sorted(readable)))
    namespace = {"__name__": "__main__", "__builtins__": builtins}
    for cell, source in enumerate(data["cells"], start=1):
        record(event="cell", cell=cell)
        try:
            exec(compile(python_source(source), f"<cell {cell}>", "exec"), namespace)
        except BaseException as error:  # noqa: B036  (SystemExit too: the next cell runs)
            try:
                message = str(error)[:200]
            except Exception:  # noqa: BLE001  (a str() that raises in turn)
                message = ""
            record(event="error", cell=cell, type=type(error).__name__, message=message)
    record(event="done")
    out.close()


if __name__ == "__main__":
    _child(sys.argv[1], sys.argv[2], int(sys.argv[3]))
