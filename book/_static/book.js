/* Figures keep a legible size on a phone.
 *
 * The figures' smallest text is 9 pt at 100 dpi, 12.5 px at their own size
 * (rocketlib.figures); a figure is never shown below 9 / 12.5 = 72 % of that, and where the
 * column is narrower it scrolls sideways inside its own box, with a line under it that says
 * so (book.css, .legible-scroll). Fixes to the theme's and myst-nb's own markup are patches:
 * book/_ext/patches/.
 */
(function () {
  "use strict";

  var SMALLEST_TEXT_PX = 12.5; // 9 pt at 100 dpi, the figures' smallest text
  var LEGIBLE_TEXT_PX = 9;

  function keepLegible(img) {
    if (!img.naturalWidth) return;
    var minimum = Math.ceil(img.naturalWidth * LEGIBLE_TEXT_PX / SMALLEST_TEXT_PX);
    img.style.minWidth = minimum + "px";
    var box = img.parentElement;
    if (!box.classList.contains("legible-scroll")) {
      box = document.createElement("div");
      box.className = "legible-scroll";
      img.parentElement.insertBefore(box, img);
      box.appendChild(img);
    }
    markScrollable(box);
  }

  // A box that scrolls says so under it (an opaque figure hides scroll shadows), and is
  // reachable with the keyboard (Tab, then the arrow keys).
  function markScrollable(box) {
    var hint = box.nextElementSibling;
    if (!(hint && hint.classList.contains("scroll-hint"))) {
      hint = document.createElement("p");
      hint.className = "scroll-hint";
      hint.setAttribute("aria-hidden", "true");
      hint.textContent = "\u21C6 wider than the screen: swipe or scroll sideways";
      box.parentElement.insertBefore(hint, box.nextSibling);
    }
    var scrolls = box.scrollWidth > box.clientWidth + 1;
    hint.hidden = !scrolls;
    if (scrolls) {
      box.setAttribute("tabindex", "0");
      box.setAttribute("role", "group");
      box.setAttribute("aria-label", "figure, wider than the page: scroll sideways");
    } else {
      box.removeAttribute("tabindex");
      box.removeAttribute("role");
      box.removeAttribute("aria-label");
    }
  }

  function legibleFigures() {
    document.querySelectorAll(".bd-content div.cell_output img, .bd-content figure img")
      .forEach(function (img) {
        if (img.complete) keepLegible(img);
        else img.addEventListener("load", function () { keepLegible(img); });
      });
    window.addEventListener("resize", function () {
      document.querySelectorAll(".legible-scroll").forEach(markScrollable);
    });
  }

  if (document.readyState !== "loading") legibleFigures();
  else document.addEventListener("DOMContentLoaded", legibleFigures);
})();
