"""THIRD-PARTY-NOTICES: the licence texts of everything the live runtime ships.

``write_notices`` reads what ``runtime.assemble`` put into ``_static/live/``: every file
of ``pyodide/`` and ``wheels/``. A wheel's licence is taken from the wheel itself: the
licence its metadata states, and the text of each licence file in its ``.dist-info``.
What carries no licence text of its own (Pyodide's runtime, the CPython it compiles,
Emscripten's runtime, OpenBLAS, OpenSSL, ...) is described in ``licenses/components.toml``
and covered by the texts beside it, each with its source. A shipped file covered by
neither stops the build, so nothing ships without its notice. rocketlib is this course's
own (MIT, the repository's LICENSE).
"""

from __future__ import annotations

import re
import tomllib
import zipfile
from email.parser import HeaderParser
from pathlib import Path

HERE = Path(__file__).resolve().parent
LICENSES = HERE / "licenses"
NOTICES = "THIRD-PARTY-NOTICES"
OWN = "rocketlib-"  # the course's own wheel
RULE = "=" * 78
# licence files of a .dist-info that are not named in its metadata (older wheels)
LICENCE_FILE = re.compile(r"(licen[cs]e|copying|notice|authors)", re.IGNORECASE)


class MissingNotice(RuntimeError):
    """A shipped file whose licence is stated nowhere."""


def _components() -> tuple[dict, list[dict]]:
    data = tomllib.loads((LICENSES / "components.toml").read_text(encoding="utf-8"))
    return data["texts"], data["component"]


def _wheel_notice(path: Path) -> tuple[str, str, list[tuple[str, str]]]:
    """Name and version, stated licence, and (name, text) of each licence file of a wheel."""
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
        (meta,) = [n for n in names if n.count("/") == 1 and n.endswith(".dist-info/METADATA")]
        info = meta.rsplit("/", 1)[0]
        headers = HeaderParser().parsestr(z.read(meta).decode("utf-8"))
        declared = headers.get_all("License-File") or []
        files = sorted(n for n in names if n.startswith(info + "/") and (
            any(n.endswith("/" + d) or n == f"{info}/licenses/{d}" for d in declared)
            or LICENCE_FILE.search(n[len(info) + 1:])))
        texts = [(n, z.read(n).decode("utf-8", errors="replace")) for n in files]
    licence = headers.get("License-Expression") or (headers.get("License") or "").strip()
    if not licence or "\n" in licence or len(licence) > 60:  # a whole text, not a name
        classifiers = [c.rsplit(" :: ", 1)[-1] for c in headers.get_all("Classifier") or []
                       if c.startswith("License ::")]
        licence = "; ".join(classifiers) or "stated in its licence files below"
    return f"{headers['Name']} {headers['Version']}", licence, texts


def write_notices(dest: Path) -> Path:
    """Write ``dest/THIRD-PARTY-NOTICES`` for the runtime in ``dest``; return its path.

    Parameters
    ----------
    dest : Path
        The assembled runtime (``_static/live``), with ``pyodide/`` and ``wheels/``.

    Returns
    -------
    Path
        The notices file.

    Raises
    ------
    MissingNotice
        A shipped file is covered neither by licence files of its own nor by
        ``licenses/components.toml``.
    """
    texts, components = _components()
    shipped = sorted(p for d in ("pyodide", "wheels") for p in (dest / d).glob("*") if p.is_file())
    covered = {f for c in components for f in c["files"]}
    sections, contents = [], []
    for component in components:
        contents.append(f"{component['name']}: {component['licence']}")
        body = [f"Shipped files: {', '.join(component['files'])}", "", component["note"]]
        for name in component["texts"]:
            body += ["", f"---- {name} (text from {texts[name]}) ----", "",
                     (LICENSES / name).read_text(encoding="utf-8").rstrip()]
        sections.append((component["name"], component["licence"], body))
    uncovered = []
    for path in shipped:
        if path.name in covered or path.name.startswith(OWN):
            continue
        if path.suffix != ".whl":
            uncovered.append(path.name)
            continue
        name, licence, files = _wheel_notice(path)
        if not files:
            uncovered.append(path.name)
            continue
        contents.append(f"{name}: {licence}")
        body = [f"Shipped file: {path.relative_to(dest).as_posix()}", ""]
        for member, text in files:
            body += [f"---- {member} (in the wheel) ----", "", text.rstrip(), ""]
        sections.append((name, licence, body))
    if uncovered:
        raise MissingNotice(f"no licence text for {', '.join(uncovered)}: add it to "
                            f"{(LICENSES / 'components.toml').relative_to(HERE.parents[2])}")
    head = [
        "THIRD-PARTY NOTICES: the live runtime of the book Rocket Vehicle Dynamics",
        RULE,
        "",
        "The files in this folder (_static/live/) run the book's Python in the reader's",
        "browser. Besides the course's own rocketlib wheel (MIT) and the book's scripts, all",
        "of them are third-party software, shipped unmodified (pyodide-lock.json is trimmed",
        "to the packages shipped; live-stdlib.zip and live-bytecode.zip hold bytecode the",
        "book's build compiled from them). Each section below names the shipped files, their",
        "licence and source, and gives the licence texts: from the shipped wheel itself",
        "where it carries them, else as noted.",
        "",
        "Contents:",
        *[f"  {i}. {line}" for i, line in enumerate(contents, 1)],
    ]
    out = list(head)
    for i, (name, licence, body) in enumerate(sections, 1):
        out += ["", "", RULE, f"{i}. {name} ({licence})", RULE, "", *body]
    path = dest / NOTICES
    path.write_text("\n".join(out).rstrip() + "\n", encoding="utf-8")
    return path
