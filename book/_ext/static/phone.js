// Cues for boxes that scroll sideways (listed in _config.yml: html_js_files).
// A table of pendulum.tables, the Explorer's readout or a display equation wider than
// its column gets the class .is-scrollable: the stylesheet then shows the words
// "more columns: scroll sideways" above a table, and a shadow at the edge where more
// lies. On a narrow screen (600 px or less: a phone) a table of five columns or more that
// does not fit its column is stacked row by row instead (.is-stacked; .is-stacked-long, one
// cell per line, when its headers are long); on a wider screen such a table keeps its
// columns and scrolls with the cue, since cards of a dozen cells read worse than a row.
// Re-checked when MathJax has typeset the page, on a resize and when a frame slider
// changes the readout.
(function () {
  var BOXES =
    '.pendulum-table, .frame-slider-readout, .pst-scrollable-table-container, ' +
    'mjx-container[display="true"]';
  function overflows(box) {
    return box.scrollWidth > box.clientWidth + 1;
  }
  var NARROW = window.matchMedia("(max-width: 600px)");
  function mark() {
    document.querySelectorAll(BOXES).forEach(function (box) {
      var table = box.querySelector("table");
      if (box.classList.contains("pendulum-table") && table) {
        box.classList.remove("is-stacked", "is-stacked-long");
        var cols = table.rows.length ? table.rows[0].cells.length : 0;
        if (NARROW.matches && cols >= 5 && overflows(box)) {
          box.classList.add("is-stacked");
          var heads = table.querySelectorAll("thead th");
          var chars = 0;
          heads.forEach(function (th) {
            chars += th.textContent.trim().length;
          });
          if (heads.length && chars / heads.length > 14) box.classList.add("is-stacked-long");
          table.querySelectorAll("tbody td:not(.num)").forEach(function (td) {
            td.classList.toggle("pendulum-cell-wide", td.textContent.trim().length > 24);
          });
        }
      }
      box.classList.toggle("is-scrollable", overflows(box));
    });
  }
  var timer = null;
  function later() {
    if (timer) clearTimeout(timer);
    timer = setTimeout(mark, 60);
  }
  function start() {
    mark();
    if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
      MathJax.startup.promise.then(mark);
    }
  }
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", start);
  } else {
    start();
  }
  window.addEventListener("load", start);
  window.addEventListener("resize", later);
  document.addEventListener("input", later, true);
})();
