"""The GitHub Pages workflow: what it publishes, and on what it runs.

actionlint (`make lint`) checks the workflow's syntax; these check its choices: the student
edition by default, the instructor edition only when chosen by hand, actions on majors that run
on a Node.js GitHub still supports, and the runner image's own Chrome.
"""

import re
from pathlib import Path

import pytest

yaml = pytest.importorskip("yaml")  # PyYAML is not in Pyodide (make unit-pyodide)

WORKFLOW = Path(__file__).resolve().parents[2] / ".github" / "workflows" / "book.yml"
FLOW = yaml.safe_load(WORKFLOW.read_text(encoding="utf-8"))
BUILD = FLOW["jobs"]["build"]
STEPS = BUILD["steps"] + FLOW["jobs"]["deploy"]["steps"]
# The first major of each action that runs on Node 24 (GitHub retired Node 20 from its runners
# in 2026).
NODE_24_MAJORS = {
    "actions/checkout": 5, "actions/setup-python": 6, "actions/setup-node": 5,
    "actions/cache": 5, "actions/upload-artifact": 6, "actions/upload-pages-artifact": 5,
    "actions/deploy-pages": 5,
}


def _uses():
    for step in STEPS:
        if "uses" in step:
            name, _, version = step["uses"].partition("@")
            yield name, version


def test_every_action_runs_on_a_supported_node():
    for name, version in _uses():
        assert name in NODE_24_MAJORS, f"{name}: which major runs on Node 24?"
        major = int(re.match(r"v(\d+)", version)[1])
        assert major >= NODE_24_MAJORS[name], f"{name}@{version} runs on Node 20"
    node = next(s for s in STEPS if s.get("uses", "").startswith("actions/setup-node"))
    assert int(str(node["with"]["node-version"])) >= 22


def test_the_student_edition_is_published_unless_the_instructor_edition_is_chosen():
    # on a push the edition is "student"; a hand-run chooses, with student as the default
    trigger = FLOW.get("on", FLOW.get(True))  # YAML 1.1 reads the key `on` as True
    choice = trigger["workflow_dispatch"]["inputs"]["edition"]
    assert choice["default"] == "student"
    assert choice["options"] == ["student", "instructor"]
    assert BUILD["env"]["EDITION"].endswith("|| 'student' }}")
    site = {s["name"]: s for s in BUILD["steps"] if "name" in s}
    assert "_build/student/html" in site["Student edition"]["run"]
    assert site["Student edition"]["if"] == "${{ env.EDITION == 'student' }}"
    assert site["Instructor edition (chosen by hand)"]["if"] == (
        "${{ env.EDITION == 'instructor' }}")
    upload = next(s for s in BUILD["steps"]
                  if s.get("uses", "").startswith("actions/upload-pages-artifact"))
    assert upload["with"]["path"] == "${{ env.SITE }}"
    # the instructor's artifact is uploaded only where the repository is private
    artifact = next(s for s in BUILD["steps"]
                    if s.get("uses", "").startswith("actions/upload-artifact"))
    assert artifact["if"] == "${{ github.event.repository.private }}"


def test_chrome_comes_from_the_runner_image_and_caches_are_kept():
    text = WORKFLOW.read_text(encoding="utf-8")
    assert "apt-get install" not in text  # on ubuntu-24.04 that gets snap transition stubs
    assert BUILD["env"]["CHROMIUM"] == "/usr/bin/google-chrome"
    python = next(s for s in STEPS if s.get("uses", "").startswith("actions/setup-python"))
    assert python["with"]["cache"] == "pip"
    cache = next(s for s in STEPS if s.get("uses", "").startswith("actions/cache"))
    assert cache["with"]["path"] == ".cache"
