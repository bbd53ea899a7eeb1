# Publishes the course on GitHub Pages: every push to main runs the checks and deploys the
# HTML book (with its live figures and JupyterLite); run it by hand with "student edition"
# ticked to publish the student edition under /student/ as well.
name: book

on:
  push:
    branches: [main]
  workflow_dispatch:
    inputs:
      student:
        description: "Also publish the student edition (no solutions) under /student/"
        type: boolean
        default: false

permissions:
  contents: read

concurrency:
  group: pages
  cancel-in-progress: false

jobs:
  build:
    runs-on: ubuntu-24.04
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - uses: actions/setup-node@v4
        with:
          node-version: "20"
      - name: Cache the verified in-browser runtime
        uses: actions/cache@v4
        with:
          path: .cache/live
          key: live-${{ hashFiles('book/_ext/live/pins.toml') }}
      - name: Browser for the page tests
        run: sudo apt-get update && sudo apt-get install -y chromium chromium-driver
      - name: Checks (the same as CI)
        run: make test && make test-live
      - name: Student edition
        if: ${{ github.event_name == 'workflow_dispatch' && inputs.student }}
        run: |
          make book-student
          cp -r _build/student/html _build/html/student
      - uses: actions/upload-pages-artifact@v3
        with:
          path: _build/html

  deploy:
    needs: build
    runs-on: ubuntu-24.04
    permissions:
      pages: write
      id-token: write
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
