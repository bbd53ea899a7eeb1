/* The toggle of a hidden code cell is named by the text it shows.
 *
 * Fixes: myst-nb writes the toggle of every hidden code cell as
 * <summary aria-label="Toggle hidden content"> while it shows "Show code cell source", so a
 * screen reader speaks a name that differs from the visible one (axe-core, which
 * tests/browser runs on every page: label-content-name-mismatch). This removes the label;
 * the visible text then names the toggle.
 *
 * Upstream: none: not reported (no issue on it found in executablebooks/MyST-NB's
 * tracker); its main branch (1affb26, after v1.4.0) still writes the label
 * (visit_HideCellInput in myst_nb/sphinx_.py).
 *
 * Remove when: the myst-nb the book runs writes that <summary> without an aria-label (or
 * with one that contains the visible text); delete this file and its entry in
 * html_js_files (_config.yml), and tests/browser confirms.
 */
(function () {
  "use strict";

  function nameTogglesByTheirText() {
    document.querySelectorAll('summary[aria-label="Toggle hidden content"]').forEach(
      function (summary) { summary.removeAttribute("aria-label"); });
  }

  if (document.readyState !== "loading") nameTogglesByTheirText();
  else document.addEventListener("DOMContentLoaded", nameTogglesByTheirText);
})();
