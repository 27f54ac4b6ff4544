// The book's static frame slider (pendulum.interactive.static_frames.slider_html): one
// <input type=range> per control, swapping precomputed images and numbers with no
// kernel and no request (the frames are data: URIs in the page). With several
// controls the frames are in row-major order, the first control varying slowest.
// Loaded on every page (_config.yml: html_js_files); inert on pages without a
// [data-frame-slider] element, and safe to load more than once.
(function () {
  function setup(box) {
    if (box.dataset.frameSliderReady) return;
    var data = box.querySelector("script.frame-slider-data");
    var inputs = box.querySelectorAll("input[type=range]");
    var outputs = box.querySelectorAll(".frame-slider-value");
    var img = box.querySelector("img.frame-slider-image");
    var readout = box.querySelector(".frame-slider-readout");
    if (!data || !inputs.length || !img) return;
    var frames;
    try {
      frames = JSON.parse(data.textContent);
    } catch (e) {
      return;
    }
    box.dataset.frameSliderReady = "1";
    function index() {
      var i = 0;
      for (var k = 0; k < inputs.length; k++) {
        var n = (parseInt(inputs[k].max, 10) || 0) + 1;
        var v = Math.max(0, Math.min(n - 1, parseInt(inputs[k].value, 10) || 0));
        i = i * n + v;
      }
      return i;
    }
    function show() {
      var f = frames[index()];
      if (!f) return;
      img.src = f.src;
      img.alt = f.alt;
      if (readout) readout.innerHTML = f.readout;
      for (var k = 0; k < inputs.length; k++) {
        var at = f.at[k];
        if (outputs[k]) outputs[k].textContent = at;
        inputs[k].setAttribute("aria-valuetext", (inputs[k].getAttribute("aria-label") || "") + " = " + at);
      }
    }
    for (var k = 0; k < inputs.length; k++) {
      inputs[k].addEventListener("input", show);
      inputs[k].addEventListener("change", show);
    }
  }
  function all() {
    var boxes = document.querySelectorAll("[data-frame-slider]");
    for (var i = 0; i < boxes.length; i++) setup(boxes[i]);
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", all);
  else all();
})();
