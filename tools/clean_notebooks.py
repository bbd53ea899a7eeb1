"""Keep committed notebooks free of run-time noise: outputs stay, churn goes.

Jupyter records, for every executed cell, when it started and ended
(``metadata.execution``), and stores the state of every widget it displayed
(``metadata.widgets``, up to a hundred kilobytes per notebook). Neither is
content: both change on every run and make diffs unreadable. nbval compares
the outputs, which this leaves untouched.

Usage (from the project root)::

    python tools/clean_notebooks.py            # clean every notebook in book/
    python tools/clean_notebooks.py --check    # exit 1 if any notebook needs it

``make clean-notebooks`` runs the first; ``make lint`` runs the check.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

_NOTEBOOK_KEYS = ("widgets",)
_CELL_KEYS = ("execution", "ExecuteTime", "collapsed", "scrolled")


def notebooks(root: Path) -> list[Path]:
    """The committed notebooks under ``root``, build and checkpoint copies excluded."""
    return sorted(
        p for p in root.rglob("*.ipynb")
        if "_build" not in p.parts and ".ipynb_checkpoints" not in p.parts
    )


def noise(nb: dict) -> list[str]:
    """What in the notebook ``nb`` is run-time noise, as 'where: key' strings."""
    found = [f"notebook: {key}" for key in _NOTEBOOK_KEYS if key in nb.get("metadata", {})]
    for i, cell in enumerate(nb.get("cells", [])):
        found += [f"cell {i}: {key}" for key in _CELL_KEYS if key in cell.get("metadata", {})]
    return found


def clean(nb: dict) -> dict:
    """Return ``nb`` with the noise removed (in place)."""
    for key in _NOTEBOOK_KEYS:
        nb.get("metadata", {}).pop(key, None)
    for cell in nb.get("cells", []):
        for key in _CELL_KEYS:
            cell.get("metadata", {}).pop(key, None)
    return nb


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only report; exit 1 if dirty")
    parser.add_argument("root", nargs="?", default="book", type=Path)
    args = parser.parse_args()
    dirty = 0
    for path in notebooks(args.root):
        nb = json.loads(path.read_text(encoding="utf-8"))
        found = noise(nb)
        if not found:
            continue
        dirty += 1
        if args.check:
            print(f"{path}: {', '.join(found[:3])}{' ...' if len(found) > 3 else ''}")
        else:
            text = json.dumps(clean(nb), indent=1, ensure_ascii=False) + "\n"
            path.write_text(text, encoding="utf-8")
            print(f"cleaned {path}")
    if args.check and dirty:
        print(f"{dirty} notebook(s) carry run-time metadata: run `make clean-notebooks`")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
