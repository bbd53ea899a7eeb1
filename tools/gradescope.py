"""Build a Gradescope autograder for a course: ``make gradescope COURSE=course.toml``.

Run from the repository root::

    python tools/gradescope.py --course course.toml [-o _build/gradescope/autograder.zip]

The zip holds what Gradescope runs and what it needs, at the top level (Gradescope unpacks it
into ``/autograder/source``):

* ``setup.sh``: run once, as root, when Gradescope builds the image: a venv in
  ``/autograder/venv`` and the packages rocketlib needs at run time (its dependencies from
  pyproject.toml and theirs), each pinned by version and sha256 from ``requirements.lock``
  (``pip --require-hashes --no-deps``: a file whose hash differs is refused);
* ``run_autograder``: run for each submission. It reads the student's id from Gradescope's
  ``submission_metadata.json``, grades ``submission/`` with ``python -m rocketlib.grade
  --student ID`` (answer files and notebooks, each notebook in its own limited subprocess)
  and copies that student's Gradescope result to ``results/results.json``. The root is
  ``/autograder`` unless ``AUTOGRADER_ROOT`` names another (and ``AUTOGRADER_PYTHON``
  another Python), so it runs as well on a local tree laid out as Gradescope lays it out;
* ``lib/rocketlib/``: the full library, the solvers of the assessed exercises included;
* ``course.toml`` (name and assessed exercises) and ``course.key``: the course key, read
  from where the course file says (``key_env`` or a ``key_file`` outside the repository),
  never from the repository. The zip therefore holds the key: upload it to Gradescope only.

setup.sh needs Python 3.11 or later (Gradescope's Ubuntu 24.04 base image has 3.12) and
reaches PyPI; it is not run by the tests, which run ``run_autograder`` on a local tree.
"""

import argparse
import json
import re
import shlex
import stat
import sys
import tomllib
import zipfile
from importlib.metadata import PackageNotFoundError, requires
from pathlib import Path

from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

from rocketlib.grade import KEY_ENV, Course

REPOSITORY = Path(__file__).resolve().parents[1]

SETUP = """#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder's image.
set -euo pipefail
apt-get update -q
apt-get install -y -q --no-install-recommends python3 python3-venv
python3 -c 'import sys; sys.exit(sys.version_info < (3, 11) and
    "rocketlib needs Python 3.11 or later: choose the Ubuntu 24.04 base image")'
python3 -m venv /autograder/venv
# every package pinned by version and sha256 (from the book's requirements.lock)
/autograder/venv/bin/python -m pip install --quiet --require-hashes --no-deps --prefer-binary \\
    -r /autograder/source/requirements.txt
PYTHONPATH=/autograder/source/lib /autograder/venv/bin/python -c "import rocketlib.grade"
"""

RUN = """#!/usr/bin/env bash
# Gradescope runs this for each submission: the student's files are in submission/, the
# result goes to results/results.json. AUTOGRADER_ROOT (default /autograder) and
# AUTOGRADER_PYTHON (default its venv's python) let it run on a local tree of that layout.
set -euo pipefail
root="${{AUTOGRADER_ROOT:-/autograder}}"
python="${{AUTOGRADER_PYTHON:-$root/venv/bin/python}}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$root/results"
# the student's id (Gradescope's "{id_field}") and a roster of one
student="$("$python" -I - "$root/submission_metadata.json" "$work/roster.csv" <<'EOF'
import csv, json, sys
users = json.load(open(sys.argv[1], encoding="utf-8")).get("users") or [{{}}]
sid = str(users[0].get({id_field!r}) or "").strip()
with open(sys.argv[2], "w", newline="", encoding="utf-8") as roster:
    csv.writer(roster).writerows([["student_id", "name"], [sid, users[0].get("name", "")]])
print(sid)
EOF
)"
if [ -z "$student" ]; then
    echo '{{"score": 0, "output": "No student id ({id_field}) in the submission '\\
'metadata: ask your instructor."}}' > "$root/results/results.json"
    exit 0
fi
{key_env}="$(cat "$root/source/course.key")" PYTHONPATH="$root/source/lib" "$python" \\
    -m rocketlib.grade --course "$root/source/course.toml" --roster "$work/roster.csv" \\
    --student "$student" --book-version {book_version} {limits}"$root/submission" \\
    -o "$work/grades"
cp "$work/grades/gradescope/$student.json" "$root/results/results.json"
"""


def _lock_entries(lock):
    """Canonical package name -> its block of the lock (requirement line and hashes)."""
    entries, name, block = {}, None, []
    for line in lock.read_text(encoding="utf-8").splitlines():
        if line.lstrip().startswith("#") or not line.strip():
            continue
        if not line[0].isspace():
            if name:
                entries[name] = "\n".join(block)
            name, block = canonicalize_name(re.split(r"[=;\s\[]", line, maxsplit=1)[0]), []
        block.append(line)
    if name:
        entries[name] = "\n".join(block)
    return entries


def runtime_requirements(*, pyproject=REPOSITORY / "pyproject.toml",
                         lock=REPOSITORY / "requirements.lock"):
    """The lock's blocks of rocketlib's run-time dependencies and theirs (extras left out;
    a dependency only some platforms or Pythons need is kept, with the lock's marker)."""
    entries = _lock_entries(lock)
    todo = [Requirement(r) for r in
            tomllib.loads(pyproject.read_text(encoding="utf-8"))["project"]["dependencies"]]
    found = {}
    while todo:
        requirement = todo.pop()
        name = canonicalize_name(requirement.name)
        if name in found:
            continue
        if name not in entries:
            raise ValueError(f"{requirement.name} is not in {lock.name}: run make lock")
        found[name] = entries[name]
        try:
            dependencies = requires(requirement.name) or []
        except PackageNotFoundError:  # not installed here (another platform's): as locked
            continue
        for text in dependencies:
            dependency = Requirement(text)
            if dependency.marker is None or "extra" not in str(dependency.marker):
                todo.append(dependency)
    return [found[name] for name in sorted(found)]


def _add(archive, name, text, executable=False):
    info = zipfile.ZipInfo(name, date_time=(2026, 1, 1, 0, 0, 0))
    info.external_attr = ((stat.S_IFREG | (0o755 if executable else 0o644)) << 16)
    info.compress_type = zipfile.ZIP_DEFLATED
    archive.writestr(info, text)


def build(*, course_file, output, student_id_field="sid", limits=()):
    """Write the autograder zip for ``course_file`` to ``output``; returns its path.

    Parameters
    ----------
    course_file : path
        The course.toml (its key from ``key_env`` or a ``key_file`` outside the repository).
    output : path
        The zip to write.
    student_id_field : str
        The field of Gradescope's user metadata that holds the book's student id: ``"sid"``
        (Gradescope's Student ID) or ``"email"``.
    limits : sequence of str
        Options of ``python -m rocketlib.grade`` for the notebooks' limits, e.g.
        ``("--time-limit", "120")``.
    """
    if student_id_field not in ("sid", "email"):
        raise ValueError(f"student_id_field must be 'sid' or 'email', got {student_id_field!r}")
    course = Course.from_toml(course_file)
    key = course.key()
    version = tomllib.loads((REPOSITORY / "pyproject.toml").read_text())["project"]["version"]
    course_toml = (f"[course]\nname = {json.dumps(course.name)}\n"
                   f"assessed = [{', '.join(map(json.dumps, course.assessed))}]\n"
                   f"key_env = {json.dumps(KEY_ENV)}\n")
    run = RUN.format(id_field=student_id_field, key_env=KEY_ENV,
                     book_version=shlex.quote(version),
                     limits="".join(f"{shlex.quote(o)} " for o in limits))
    output = Path(output)
    output.parent.mkdir(parents=True, exist_ok=True)
    output.unlink(missing_ok=True)
    output.touch(mode=0o600)  # it holds the course key
    with zipfile.ZipFile(output, "w") as archive:
        _add(archive, "setup.sh", SETUP, executable=True)
        _add(archive, "run_autograder", run, executable=True)
        _add(archive, "requirements.txt", "\n".join(runtime_requirements()) + "\n")
        _add(archive, "course.toml", course_toml)
        _add(archive, "course.key", key + "\n")
        package = REPOSITORY / "rocketlib"
        for path in sorted(package.rglob("*.py")):
            if "__pycache__" not in path.parts:
                _add(archive, f"lib/{path.relative_to(REPOSITORY).as_posix()}",
                     path.read_text(encoding="utf-8"))
    return output


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python tools/gradescope.py",
        description="Build a Gradescope autograder zip that grades with python -m rocketlib.grade.")
    parser.add_argument("--course", type=Path, required=True, help="the course.toml")
    parser.add_argument("-o", "--output", type=Path,
                        default=Path("_build/gradescope/autograder.zip"))
    parser.add_argument("--student-id-field", choices=("sid", "email"), default="sid",
                        help="Gradescope's field holding the book's student id (default sid)")
    parser.add_argument("--time-limit", help="seconds per notebook (grader's default if unset)")
    parser.add_argument("--memory-limit", help="MiB per notebook (grader's default if unset)")
    args = parser.parse_args(argv)
    limits = [o for name in ("time_limit", "memory_limit") if getattr(args, name)
              for o in (f"--{name.replace('_', '-')}", getattr(args, name))]
    try:
        path = build(course_file=args.course, output=args.output,
                     student_id_field=args.student_id_field, limits=limits)
    except (OSError, ValueError) as error:
        parser.exit(2, f"gradescope: {error}\n")
    print(f"{path} ({path.stat().st_size / 1e3:.0f} kB): upload it as the autograder of the "
          f"assignment (Ubuntu 24.04 base image). It holds the course key: keep it private.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
