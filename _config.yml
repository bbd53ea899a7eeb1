# Jupyter Book 1.x configuration (see https://jupyterbook.org/en/stable/customize/config.html)
title: Rocket Vehicle Dynamics
author: The rocketlib course authors
copyright: "2026"
logo: book/_static/logo.svg
only_build_toc_files: true
exclude_patterns: [".venv", "_build", ".cache", ".github", "tests", "benchmarks", "rocketlib", ".pytest_cache", ".hypothesis", ".ruff_cache", "*.egg-info", "README.md", "LICENSE*", "**/.ipynb_checkpoints"]

# The build executes the notebooks into _build/.jupyter_cache (re-run only when a notebook's
# code changes); book/execution_status.md shows each run. nbval checks the committed outputs.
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
    chapter_numbers: book/_ext  # equations "(13.38)", "(b)" by label; no Sphinx "Fig. 1"
    student_edition: book/_ext  # hide_solutions also removes gated solutions (make book-student)
    unique_scripts: book/_ext  # Sphinx 7.4 writes some inline scripts twice: a console error
    live: book/_ext  # live Figs 13.3, 13.4, 13.8: rocketlib under Pyodide in the browser (book/_ext/live)
    single_page: book/_ext  # `make pdf`: the single-page build renders what the HTML one does
  recursive_update: true  # merge the dicts below into Jupyter Book's (html_theme_options)
  config:
    # The live parts (book/_ext/live): Figs 13.3, 13.4 and 13.8 run in the reader's browser,
    # and each notebook page opens in JupyterLite. `make book LIVE=0` builds without them.
    live_book: true
    numfig: true
    suppress_warnings: []
    html_static_path: [book/_static]
    html_css_files: [book.css, [print.css, {media: print}]]
    # Accessibility and narrow-screen fixes (book/_static/book.js explains them); two of
    # pydata-sphinx-theme's header buttons are overridden in book/_templates.
    html_js_files: [[book.js, {defer: defer}]]
    templates_path: [book/_templates]
    # pydata-sphinx-theme 0.17 puts back a top bar holding a second search button, which
    # sphinx-book-theme leaves out (it has one in the sidebar)
    html_theme_options: {navbar_persistent: []}
    # A first visit (nothing stored yet) follows the reader's system light/dark setting;
    # without this the theme logs "Got invalid theme mode" as a console error.
    html_context: {default_mode: auto}
    # Every solution starts collapsed, with or without `:class: dropdown`.
    togglebutton_selector: ".toggle, .admonition.dropdown, div.solution"
    # Widget cells are tagged remove-output and the page shows a static figure instead, so
    # pages never need the ipywidgets/require.js scripts myst-nb would load from a CDN.
    nb_ipywidgets_js: {}
    # A markdown output (a results table) is rendered with tables, math and roles.
    nb_render_markdown_format: myst
    # API page (book/api.md): numpydoc docstrings, in the order of rocketlib.__all__, types in
    # the descriptions (short signatures), members listed in the page's contents by own name
    napoleon_google_docstring: false
    autodoc_member_order: bysource
    autodoc_typehints: description
    autodoc_typehints_description_target: documented
    toc_object_entries_show_parents: hide
