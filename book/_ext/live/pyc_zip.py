"""Zips of checked bytecode, written under Pyodide in Node at build time.

Run (its source handed to ``pyodide.runPython``) by ``bytecode.mjs``, the live figures'
bytecode, and ``lite_bytecode.mjs``, JupyterLite's kernel's, before their own code, which
then calls these. Each ``.pyc`` is hash-based and checked: Python takes it only for the
very source it was compiled from, and compiles the source as before where anything differs.
"""

import importlib.util
import sys
import zipfile
from importlib._bootstrap_external import _code_to_hash_pyc

STDLIB = "/lib/python312.zip/"
SITE = "/lib/python3.12/site-packages/"
EPOCH = (1980, 1, 1, 0, 0, 0)


def entry(name, date_time=EPOCH):
    """A deflated zip member ``name``."""
    info = zipfile.ZipInfo(name, date_time)
    info.compress_type = zipfile.ZIP_DEFLATED
    return info


def pyc(source, filename):
    """The checked hash-based bytecode of ``source`` (bytes), compiled as ``filename``."""
    code = compile(source, filename, "exec", dont_inherit=True)
    return bytes(_code_to_hash_pyc(code, importlib.util.source_hash(source), checked=True))


def imported_files():
    """The source files of every module imported so far, sorted."""
    return sorted({m.__file__ for m in list(sys.modules.values())
                   if (getattr(m, "__file__", None) or "").endswith(".py")})


def write_stdlib(target, files):
    """Pyodide's standard library into the zip ``target``: each of its files as it is, with
    a ``.pyc`` beside each module among ``files`` (zipimport takes it)."""
    imported = {f[len(STDLIB):] for f in files if f.startswith(STDLIB)}
    with zipfile.ZipFile(STDLIB.rstrip("/")) as source:
        for info in source.infolist():
            data = source.read(info)
            target.writestr(info, data)
            if info.filename in imported:
                target.writestr(entry(info.filename[:-3] + ".pyc", info.date_time),
                                pyc(data, STDLIB + info.filename))
