"""The book's JupyterLite kernel: Python takes the bytecode built with the book.

Shipped as ``sitecustomize.py`` inside the standard library that the book hands the
kernel's Python (``lite-stdlib.zip``, made by ``book/_ext/live/lite_bytecode.mjs``). Python
runs it as it starts, before the kernel has installed or imported anything. Under
``site-bytecode/`` that zip holds the bytecode of each module from site-packages that the
kernel's start and the book's notebooks import, compiled from the very files the book
ships, each at the path where Python looks for it (``__pycache__/`` beside its source).

The loader given to the folders on ``sys.path`` (``sys.path_hooks``, as importlib's
documentation describes) reads such a file from the zip, so that the kernel's packages,
installed a moment later, are not compiled from source in the reader's browser; nothing is
written out. Each file is hash-based and checked: Python takes it only for the source it was
compiled from, and compiles as before where the source differs.
"""

import sys
import zipfile
from importlib.machinery import (
    BYTECODE_SUFFIXES,
    EXTENSION_SUFFIXES,
    SOURCE_SUFFIXES,
    ExtensionFileLoader,
    FileFinder,
    SourceFileLoader,
    SourcelessFileLoader,
)

FOLDER = "site-bytecode"  # not a module name: zipimport never takes it for a package
_ARCHIVE = zipfile.ZipFile(__file__.rpartition("/")[0])  # __file__: <the zip>/sitecustomize.py
_MEMBERS = {name[len(FOLDER):]: name for name in _ARCHIVE.namelist()
            if name.startswith(FOLDER + "/") and name.endswith(".pyc")}


class BookBytecodeLoader(SourceFileLoader):
    """A module's source from its file, its bytecode from the zip where the book built one."""

    def get_data(self, path):
        member = _MEMBERS.get(path)
        return _ARCHIVE.read(member) if member else super().get_data(path)


sys.path_hooks.insert(0, FileFinder.path_hook((ExtensionFileLoader, EXTENSION_SUFFIXES),
                                              (BookBytecodeLoader, SOURCE_SUFFIXES),
                                              (SourcelessFileLoader, BYTECODE_SUFFIXES)))
sys.path_importer_cache.clear()
