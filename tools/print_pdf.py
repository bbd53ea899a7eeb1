"""Print the single-page HTML book to one PDF with Debian's headless Chromium.

Run from the repository root after a single-page build (``make pdf``, ``make pdf-student``)::

    python tools/print_pdf.py SINGLEHTML_DIR OUTPUT.pdf [--open-solutions]

It serves SINGLEHTML_DIR on 127.0.0.1, opens its index.html in headless Chromium through
chromedriver, waits until MathJax has typeset every equation and every image has loaded,
makes a title page and a table of contents (the theme's, linked) of the page's top, with
``--open-solutions`` opens every collapsed solution (the instructor's edition; the student
edition has none to open), and prints with the DevTools command ``Page.printToPDF``: A4,
page numbers in the footer, the PDF outline from the headings. Print styles are in
book/_static/print.css. Jupyter Book's own ``pdfhtml`` builder is not used: it downloads a
browser (pyppeteer), which cannot happen here.
"""

import argparse
import base64
import datetime
import http.server
import re
import shutil
import sys
import threading
from functools import partial
from pathlib import Path

import chromium  # tools/chromium.py, beside this script

WAIT_UNTIL_RENDERED = """
const done = arguments[arguments.length - 1];
const startup = window.MathJax && window.MathJax.startup;
Promise.resolve(startup && startup.promise)
  .then(() => document.fonts.ready)
  .then(() => Promise.all([...document.images].map((img) => img.complete
      || new Promise((resolve) => { img.onload = img.onerror = resolve; }))))
  .then(() => done(null), (error) => done(String(error)));
"""

# Collapsed solutions (sphinx-togglebutton) open; the toggles of hidden code cells go, with
# the code they hide (the set-up the page shows collapsed).
OPEN_SOLUTIONS = """
document.querySelectorAll('.toggle-hidden').forEach((e) => e.classList.remove('toggle-hidden'));
document.querySelectorAll('button.toggle-button').forEach((b) => b.remove());
"""

# sphinx-book-theme already prints the book's title and its table of contents (with the
# parts' captions) at the top of a single page (#jb-print-docs-body): add the edition, the
# authors and the date under the title, and make them a title page (print.css, .book-pdf).
FRONT_MATTER = """
const [edition, author, date] = arguments;
const front = document.querySelector('#jb-print-docs-body');
if (!front) return 0;
document.documentElement.classList.add('book-pdf');
const title = front.querySelector('h1');
const lines = document.createElement('div');
lines.className = 'book-pdf-title-lines';
for (const text of [edition, author, date]) {
  if (!text) continue;
  const p = document.createElement('p');
  p.textContent = text;
  lines.appendChild(p);
}
title.after(lines);
return front.querySelectorAll('#jb-print-toc li').length;
"""


# Page.printToPDF's options: A4, page numbers in the footer, the outline from the headings.
A4 = {
    "paperWidth": 8.27, "paperHeight": 11.69,  # A4 [in]
    "marginTop": 0.7, "marginBottom": 0.7, "marginLeft": 0.7, "marginRight": 0.7,
    "printBackground": True,
    "displayHeaderFooter": True,
    "headerTemplate": "<span></span>",
    "footerTemplate": ('<div style="font-size:8px;width:100%;text-align:center;">'
                       '<span class="pageNumber"></span></div>'),
    "generateDocumentOutline": True,
    "generateTaggedPDF": True,
}


def print_documents(documents):
    """Print standalone HTML files (no server, no network) to PDFs, in one browser.

    Parameters
    ----------
    documents : iterable of (path, path, bool)
        (HTML file, PDF to write, whether the footer numbers the pages: a file of one-page
        handouts has no use for it). The HTML brings its own styles; its CSS ``@page`` size
        and margins win over A4's (``preferCSSPageSize``).
    """
    driver = chromium.start(window=(1280, 1000))
    try:
        driver.set_script_timeout(60)
        for source, output, page_numbers in documents:
            options = {**A4, "preferCSSPageSize": True, "displayHeaderFooter": page_numbers}
            driver.get(Path(source).resolve().as_uri())
            error = driver.execute_async_script(WAIT_UNTIL_RENDERED)
            if error:
                raise RuntimeError(f"{source} did not render: {error}")
            pdf = driver.execute_cdp_cmd("Page.printToPDF", options)
            Path(output).parent.mkdir(parents=True, exist_ok=True)
            Path(output).write_bytes(base64.b64decode(pdf["data"]))
    finally:
        driver.quit()


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def single_page(html_dir):
    """The name of the book's one page in ``html_dir``, placed beside its _static/.

    With an external table of contents the root document is book/intro, and index.html
    only redirects there; but the page's links are written for the output folder itself.
    """
    index = html_dir / "index.html"
    if not index.exists():
        raise ValueError(f"html_dir must hold a single-page build (index.html), got {html_dir}")
    redirect = re.search(r'http-equiv="Refresh" content="0; url=([^"]+)"', index.read_text())
    if not redirect:
        return "index.html"
    shutil.copyfile(html_dir / redirect.group(1), html_dir / "book.html")
    return "book.html"


def print_pdf(html_dir, output, *, open_solutions, author, edition=""):
    """Print ``html_dir``/index.html to ``output``; return the number of contents entries."""
    html_dir, output = Path(html_dir), Path(output)
    page = single_page(html_dir)
    httpd = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), partial(QuietHandler, directory=str(html_dir)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    driver = chromium.start(window=(1280, 1000))
    try:
        driver.set_script_timeout(300)
        driver.get(f"http://127.0.0.1:{httpd.server_port}/{page}")
        driver.execute_script("document.documentElement.dataset.theme = 'light'")
        error = driver.execute_async_script(WAIT_UNTIL_RENDERED)
        if error:
            raise RuntimeError(f"the page did not render: {error}")
        if open_solutions:
            driver.execute_script(OPEN_SOLUTIONS)
        entries = driver.execute_script(FRONT_MATTER, edition, author,
                                        datetime.date.today().strftime("%B %Y"))
        if not entries:
            raise RuntimeError("no table of contents found (#jb-print-toc)")
        pdf = driver.execute_cdp_cmd("Page.printToPDF", A4)
    finally:
        driver.quit()
        httpd.shutdown()
        httpd.server_close()
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_bytes(base64.b64decode(pdf["data"]))
    return entries


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("html_dir", help="folder of a single-page HTML build")
    parser.add_argument("output", help="the PDF to write")
    parser.add_argument("--open-solutions", action="store_true",
                        help="print collapsed solutions open (instructor's edition)")
    parser.add_argument("--edition", default="", help="a line under the title")
    args = parser.parse_args(argv)
    import yaml

    config = yaml.safe_load(Path("_config.yml").read_text())
    entries = print_pdf(args.html_dir, args.output, open_solutions=args.open_solutions,
                        author=config["author"], edition=args.edition)
    print(f"{args.output}: {entries} entries in its contents")
    return 0


if __name__ == "__main__":
    sys.exit(main())
