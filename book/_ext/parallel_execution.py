"""Execute the notebooks the execution cache lacks, all at once, before Sphinx reads them.

In ``cache`` mode myst-nb runs a notebook when Sphinx reads it, so a fresh clone runs
every notebook one after another (some 70 s of kernels on a two-core machine). Before the
read starts, this extension hands the notebooks that the cache does not hold to
jupyter-cache's own parallel executor (``local-parallel``: a pool of one process per
core, each running its notebook's kernel in the notebook's folder, as myst-nb does). When
myst-nb then reads them it finds them cached and only merges their outputs.

A notebook that fails here is not cached, so myst-nb runs it again and reports its error
the way it always does. With nothing to run (a rebuild after a prose edit) it costs one
cache lookup per notebook.
"""

from __future__ import annotations

import logging
from pathlib import Path

import nbformat
from jupyter_cache import get_cache
from jupyter_cache.executors import load_executor
from sphinx.application import Sphinx
from sphinx.environment import BuildEnvironment
from sphinx.util import logging as sphinx_logging

LOGGER = sphinx_logging.getLogger(__name__)


def _uncached_notebooks(cache, paths: list[Path]) -> list[Path]:
    """The notebooks among ``paths`` whose code the cache holds no run of."""
    missing = []
    for path in paths:
        try:
            cache.match_cache_notebook(nbformat.read(path, as_version=4))
        except KeyError:
            missing.append(path)
    return missing


def execute_in_parallel(app: Sphinx, env: BuildEnvironment, docnames: list[str]) -> None:
    config = env.mystnb_config
    if config.execution_mode != "cache":
        return
    paths = [Path(env.doc2path(name)) for name in docnames]
    notebooks = [path for path in paths if path.suffix == ".ipynb"]
    cache = get_cache(config.execution_cache_path)
    missing = _uncached_notebooks(cache, notebooks)
    if len(missing) < 2:  # nothing to share out: myst-nb runs a single one itself
        return
    LOGGER.info("executing %d notebooks in parallel into %s", len(missing),
                config.execution_cache_path)
    records = [cache.add_nb_to_project(str(path)) for path in missing]
    quiet = logging.getLogger(__name__)  # the pool's own INFO chatter left out, warnings kept
    quiet.setLevel(logging.WARNING)
    executor = load_executor("local-parallel", cache=cache, logger=quiet)
    result = executor.run_and_cache(
        filter_pks=[record.pk for record in records],
        timeout=config.execution_timeout,
        allow_errors=config.execution_allow_errors,
    )
    for uri in result.excepted + result.errored:
        LOGGER.info("%s did not run in parallel: myst-nb runs it again and reports why", uri)


def setup(app: Sphinx) -> dict:
    # after myst-nb's builder-inited handler has set the cache path (env.mystnb_config)
    app.connect("env-before-read-docs", execute_in_parallel)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
