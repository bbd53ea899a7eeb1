# Publishes the course on GitHub Pages. Every push to main runs the checks and deploys the
# STUDENT edition (no solution in its pages, notebooks or JupyterLite). The instructor edition,
# with every solution, is deployed only when the workflow is run by hand with "edition:
# instructor" chosen. A Pages site is public: read README "Publishing" first (a private
# repository also keeps the instructor edition as an artifact only its collaborators can get).
name: book

on:
  push:
    branches: [main]
  workflow_dispatch:
    inputs:
      edition:
        description: "Which edition to publish. instructor = every solution, on a public site"
        type: choice
        options: [student, instructor]
        default: student

permissions:
  contents: read

concurrency:
  group: pages
  cancel-in-progress: false

jobs:
  build:
    runs-on: ubuntu-24.04
    timeout-minutes: 90
    env:
      # The runner image ships Google Chrome and its matching ChromeDriver; the tests and
      # the PDF printer take them from here (Debian's chromium is the default elsewhere).
      CHROMIUM: /usr/bin/google-chrome
      EDITION: ${{ github.event_name == 'workflow_dispatch' && inputs.edition || 'student' }}
    steps:
      - uses: actions/checkout@v7
      - uses: actions/setup-python@v7
        with:
          python-version: "3.11"
          cache: pip
          cache-dependency-path: requirements.lock
      - uses: actions/setup-node@v7
        with:
          node-version: "24"
      - name: Cache the verified in-browser runtime and the npm tools
        uses: actions/cache@v6
        with:
          path: .cache
          key: cache-${{ hashFiles('book/_ext/live/pins.toml', 'tools/npm/package-lock.json') }}
      - name: ChromeDriver from the runner image
        run: echo "CHROMEDRIVER=$CHROMEWEBDRIVER/chromedriver" >> "$GITHUB_ENV"
      - name: Checks (the same as CI)
        run: make test && make test-live
      - name: Student edition
        if: ${{ env.EDITION == 'student' }}
        run: |
          make book-student
          echo "SITE=_build/student/html" >> "$GITHUB_ENV"
      - name: Instructor edition (chosen by hand)
        if: ${{ env.EDITION == 'instructor' }}
        run: echo "SITE=_build/html" >> "$GITHUB_ENV"
      - name: Instructor edition as an artifact (private repositories only)
        if: ${{ github.event.repository.private }}
        uses: actions/upload-artifact@v7
        with:
          name: instructor-edition
          path: _build/html
          retention-days: 30
      - uses: actions/upload-pages-artifact@v5
        with:
          path: ${{ env.SITE }}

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
        uses: actions/deploy-pages@v5
