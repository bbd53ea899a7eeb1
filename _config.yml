# Jupyter Book 1.x configuration (see https://jupyterbook.org/en/stable/customize/config.html)
title: Rocket Vehicle Dynamics
author: The rocketlib course authors
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv", "_build", "tests", "benchmarks", "rocketlib", ".pytest_cache", ".hypothesis", ".ruff_cache", "*.egg-info", "README.md", "LICENSE*", "**/.ipynb_checkpoints"]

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
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false

launch_buttons:
  notebook_interface: none

sphinx:
  config:
    numfig: true
    suppress_warnings: []
