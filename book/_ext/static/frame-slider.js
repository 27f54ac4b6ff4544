// The book's static frame slider (pendulum.static_frames.slider_html): an
// <input type=range> that swaps precomputed images and numbers, with no kernel and
// no request (the frames are data: URIs in the page). Inert on pages without a
// [data-frame-slider] element, and safe to load more than once.
(function () {
  function setup(box) {
    if (box.dataset.frameSliderReady) return;
    var data = box.querySelector("script.frame-slider-data");
    var input = box.querySelector("input[type=range]");
    var img = box.querySelector("img.frame-slider-image");
    var value = box.querySelector(".frame-slider-value");
    var readout = box.querySelector(".frame-slider-readout");
    if (!data || !input || !img) return;
    var frames;
    try {
      frames = JSON.parse(data.textContent);
    } catch (e) {
      return;
    }
    box.dataset.frameSliderReady = "1";
    var label = input.getAttribute("aria-label") || "";
    function show() {
      var f = frames[Math.max(0, Math.min(frames.length - 1, parseInt(input.value, 10) || 0))];
      if (!f) return;
      img.src = f.src;
      img.alt = f.alt;
      if (value) value.textContent = f.value;
      if (readout) readout.innerHTML = f.readout;
      input.setAttribute("aria-valuetext", label + " = " + f.value);
    }
    input.addEventListener("input", show);
    input.addEventListener("change", show);
  }
  function all() {
    var boxes = document.querySelectorAll("[data-frame-slider]");
    for (var i = 0; i < boxes.length; i++) setup(boxes[i]);
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", all);
  else all();
})();
