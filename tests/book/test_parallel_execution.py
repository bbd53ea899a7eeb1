"""book/_ext/parallel_execution.py: the notebooks the cache lacks run before Sphinx reads them."""

from types import SimpleNamespace

import nbformat
import parallel_execution
from jupyter_cache import get_cache


def _notebook(path, source):
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(source)])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    nbformat.write(nb, path)
    return path


def _env(tmp_path, names, mode="cache"):
    config = SimpleNamespace(execution_mode=mode, execution_cache_path=str(tmp_path / "cache"),
                             execution_timeout=60, execution_allow_errors=False)
    return SimpleNamespace(mystnb_config=config, doc2path=lambda name: tmp_path / names[name])


def test_the_uncached_notebooks_are_run_into_the_cache_and_a_failing_one_is_left(tmp_path):
    names = {"a": "a.ipynb", "b": "b.ipynb", "bad": "bad.ipynb", "page": "page.md"}
    _notebook(tmp_path / "a.ipynb", "print(6 * 7)")
    _notebook(tmp_path / "b.ipynb", "import os; print(os.path.basename(os.getcwd()))")
    _notebook(tmp_path / "bad.ipynb", "1 / 0")
    (tmp_path / "page.md").write_text("# not a notebook\n")
    parallel_execution.execute_in_parallel(None, _env(tmp_path, names), list(names))
    cache = get_cache(str(tmp_path / "cache"))
    a = cache.merge_match_into_notebook(nbformat.read(tmp_path / "a.ipynb", as_version=4))[1]
    assert a.cells[0].outputs[0]["text"] == "42\n"
    b = cache.merge_match_into_notebook(nbformat.read(tmp_path / "b.ipynb", as_version=4))[1]
    assert b.cells[0].outputs[0]["text"] == f"{tmp_path.name}\n"  # in the notebook's folder
    assert parallel_execution._uncached_notebooks(cache, [tmp_path / "bad.ipynb"]) == [
        tmp_path / "bad.ipynb"]  # for myst-nb to run and report


def test_nothing_runs_outside_cache_mode(tmp_path):
    _notebook(tmp_path / "a.ipynb", "print(1)")
    _notebook(tmp_path / "b.ipynb", "print(2)")
    names = {"a": "a.ipynb", "b": "b.ipynb"}
    parallel_execution.execute_in_parallel(None, _env(tmp_path, names, mode="off"), list(names))
    assert not (tmp_path / "cache").exists()
