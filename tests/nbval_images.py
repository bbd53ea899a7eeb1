"""pytest plugin for `make nbval`: compare no image output, glued ones included.

nbval skips comparing image/png and image/jpeg outputs (their bytes differ from machine to
machine), but a figure stored with myst-nb's ``glue`` is an image under another MIME type,
application/papermill.record/image/png: skip those too. Text outputs, the glued numbers
among them, are still compared exactly.
"""

from nbval.plugin import IPyNbFile

GLUED_IMAGES = (
    "application/papermill.record/image/png",
    "application/papermill.record/image/jpeg",
)


def pytest_collectstart(collector):
    if isinstance(collector, IPyNbFile):
        collector.skip_compare += GLUED_IMAGES
