# Jupyter Book 1.x configuration (see https://jupyterbook.org/en/stable/customize/config.html)
title: Rocket Vehicle Dynamics
author: The rocketlib course authors
copyright: "2026"
logo: book/_static/logo.svg
only_build_toc_files: true
exclude_patterns: [".venv", "_build", ".cache", ".github", "tests", "benchmarks", "rocketlib", ".pytest_cache", ".hypothesis", ".ruff_cache", "*.egg-info", "README.md", "LICENSE*", "**/.ipynb_checkpoints"]

# The build executes the notebooks into _build/.jupyter_cache (re-run only when a notebook's
# code changes; those the cache lacks run side by side first: book/_ext/parallel_execution.py);
# book/execution_status.md shows each run. nbval checks the committed outputs.
execute:
  execute_notebooks: cache
  timeout: 300
  raise_on_error: true

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - deflist
    - dollarmath
    - substitution

html:
  favicon: book/_static/logo.svg
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false

launch_buttons:
  notebook_interface: none

sphinx:
  extra_extensions:
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
    - sphinx_exercise
    - sphinx-mathjax-offline  # MathJax 3 copied into _build/html/_static/mathjax: no CDN
  local_extensions:
    parallel_execution: book/_ext  # a fresh build runs its uncached notebooks side by side
    chapter_numbers: book/_ext  # equations "(13.38)", "(b)" by label; no Sphinx "Fig. 1"
    search_numbers: book/_ext  # the search finds "13.26": dotted numbers kept whole
    reader_notebooks: book/_ext  # _build/notebooks: the pages as plain notebooks, for the download buttons
    live: book/_ext  # live Figs 13.3, 13.4, 13.8: rocketlib under Pyodide in the browser (book/_ext/live)
    # book/_ext/patches: workarounds of upstream bugs, each file headed by what it fixes, the
    # upstream issue and when it can go (tests/book/test_patches.py checks)
    unique_scripts: book/_ext/patches  # Sphinx 7.4 writes some inline scripts twice: a console error
    single_page: book/_ext/patches  # `make pdf`: the single-page build renders what the HTML one does
    gated_solutions: book/_ext/patches  # hide_solutions also removes gated solutions (make book-student)
    no_thebe: book/_ext/patches  # Jupyter Book always loads sphinx-thebe: its files and Binder config left out
    toc_toggle_names: book/_ext/patches  # the sidebar's show/hide toggles named, for screen readers
  recursive_update: true  # merge the dicts below into Jupyter Book's (html_theme_options)
  config:
    # The live parts (book/_ext/live): Figs 13.3, 13.4 and 13.8 run in the reader's browser,
    # and each notebook page opens in JupyterLite. `make book LIVE=0` builds without them.
    live_book: true
    numfig: true
    suppress_warnings: []
    html_static_path: [book/_static, book/_ext/patches/static]
    html_css_files: [book.css, [print.css, {media: print}]]
    # book.js: figures legible on a phone; hidden-cell-label.js (book/_ext/patches/static):
    # the patch that names myst-nb's hidden-cell toggles by their text, for screen readers
    html_js_files: [[book.js, {defer: defer}], [hidden-cell-label.js, {defer: defer}]]
    # Two of pydata-sphinx-theme's header buttons overridden, for screen readers: patches
    templates_path: [book/_ext/patches/templates]
    # Two settings below are patches too, headed like the files in book/_ext/patches (and
    # checked alike).
    #
    # Fixes: pydata-sphinx-theme 0.17 sets navbar_persistent to its search button whenever
    # the book does not set it, over sphinx-book-theme's empty default, so every page gets
    # back a top bar (#pst-header) holding a second search button (the sidebar has one) and
    # a second sidebar toggle; with the setting that bar is empty.
    # Upstream: executablebooks/sphinx-book-theme#986 ("Mostly empty navbar displayed by
    # default (with only a duplicate of the search bar in it)"), open; its fix,
    # executablebooks/sphinx-book-theme#987, is open too.
    # Remove when: a sphinx-book-theme release shows no top bar unless asked (#987); drop
    # the setting and look at a page.
    html_theme_options: {navbar_persistent: []}
    # Fixes: on a first visit (nothing stored yet) pydata-sphinx-theme sets the page's mode
    # to default_mode, an empty string unless the book sets it, and then logs "Got invalid
    # theme mode: . Resetting to auto." as a console error, which tests/browser allows on no
    # page. With auto, a first visit follows the reader's system light/dark setting.
    # Upstream: pydata/pydata-sphinx-theme#1635 ("Arriving on certain pages sometimes
    # triggers the light theme"), the same message, closed in 2024 as fixed; yet layout.html
    # still falls back to the empty default_mode in 0.17.1 and on main (fe3f573).
    # Remove when: the theme's own default_mode is "auto" (or it accepts an empty one); drop
    # the setting and let tests/browser check the console of a first visit.
    html_context: {default_mode: auto}
    # Every solution starts collapsed, with or without `:class: dropdown`.
    togglebutton_selector: ".toggle, .admonition.dropdown, div.solution"
    # Widget cells are tagged remove-output and the page shows a static figure instead, so
    # pages never need the ipywidgets/require.js scripts myst-nb would load from a CDN.
    nb_ipywidgets_js: {}
    # A markdown output (a results table) is rendered with tables, math and roles.
    nb_render_markdown_format: myst
    # API pages (book/api.md, book/api/): numpydoc docstrings, in the order of the source, types
    # in the descriptions (short signatures), members listed in the page's contents by own name
    napoleon_google_docstring: false
    autodoc_member_order: bysource
    autodoc_typehints: description
    autodoc_typehints_description_target: documented
    toc_object_entries_show_parents: hide
