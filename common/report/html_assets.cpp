#include "common/report/html_assets.h"

namespace duo {

const char* report_css() {
  return R"CSS(
:root { color-scheme: dark; --bg: #17191d; --panel: #20232a; --line: #343844; --text: #e4e6eb; --dim: #9aa0ac;
        --accent: #7cc4ff; }
* { box-sizing: border-box; }
body { margin: 0; background: var(--bg); color: var(--text); font: 14px/1.45 system-ui, -apple-system, "Segoe UI",
       Roboto, "DejaVu Sans", sans-serif; }
header { padding: 18px 28px 10px; border-bottom: 1px solid var(--line); background: var(--panel); }
header h1 { margin: 0 0 2px; font-size: 22px; font-weight: 600; }
header .sub { color: var(--dim); }
nav { margin-top: 8px; display: flex; flex-wrap: wrap; gap: 4px 16px; }
nav a { color: var(--accent); text-decoration: none; }
nav a:hover { text-decoration: underline; }
main { padding: 8px 28px 40px; max-width: 1500px; }
h2 { font-size: 17px; font-weight: 600; margin: 26px 0 10px; padding-bottom: 4px;
     border-bottom: 1px solid var(--line); }
h3 { font-size: 14px; font-weight: 600; margin: 18px 0 6px; color: var(--dim); }
figure { margin: 0; }
figcaption { color: var(--dim); margin-top: 4px; }
img { display: block; width: 100%; height: auto; image-rendering: pixelated; background: #000; }
.hint-text { color: var(--dim); font-size: 12.5px; margin: 6px 0; }

/* Image viewer: one pair of images, three modes. */
.modes { display: flex; gap: 6px; margin-bottom: 8px; }
.modes button { background: var(--panel); color: var(--text); border: 1px solid var(--line); border-radius: 4px;
                padding: 4px 12px; font: inherit; cursor: pointer; }
.modes button[aria-pressed="true"] { background: #2f4a66; border-color: var(--accent); }
.stack { position: relative; margin: 0 auto; max-width: min(100%, calc(66vh * var(--aspect, 1.5))); }
.viewer[data-mode="side"] .stack { display: grid; grid-template-columns: 1fr 1fr; gap: 12px; max-width: 100%; }
.viewer:not([data-mode="side"]) .stack { user-select: none; touch-action: none; }
.viewer:not([data-mode="side"]) figure.b { position: absolute; inset: 0; }
.viewer:not([data-mode="side"]) figcaption { position: absolute; top: 8px; margin: 0; padding: 2px 8px;
                                             background: rgba(0, 0, 0, 0.65); color: #fff; border-radius: 3px; }
.viewer:not([data-mode="side"]) figure.a figcaption { left: 8px; }
.viewer:not([data-mode="side"]) figure.b figcaption { right: 8px; }
.viewer[data-mode="swipe"] .stack { cursor: ew-resize; }
.viewer[data-mode="swipe"] figure.b { clip-path: inset(0 0 0 var(--split, 50%)); }
.handle { display: none; position: absolute; top: 0; bottom: 0; left: var(--split, 50%); width: 2px;
          margin-left: -1px; background: #fff; box-shadow: 0 0 3px #000; pointer-events: none; }
.viewer[data-mode="swipe"] .handle { display: block; }
.viewer[data-mode="toggle"] .stack { cursor: pointer; }
.viewer[data-mode="toggle"] figure.b { visibility: hidden; }
.viewer[data-mode="toggle"].show-b figure.b { visibility: visible; }
.viewer input[type="range"] { display: none; width: 100%; margin: 8px 0 0; accent-color: var(--accent); }
.viewer[data-mode="swipe"] input[type="range"] { display: block; }
.viewer .hint-text span { display: none; }
.viewer[data-mode="side"] .hint-text .side, .viewer[data-mode="swipe"] .hint-text .swipe,
.viewer[data-mode="toggle"] .hint-text .toggle { display: inline; }

figure.single { max-width: 900px; }

/* Heat maps and overlays. */
.grid { display: grid; grid-template-columns: repeat(auto-fit, minmax(340px, 1fr)); gap: 18px; }
.strip { display: flex; gap: 6px; overflow-x: auto; } .strip figure { margin: 0; flex: none; } .strip img { width: 160px; height: auto; }
svg.series { width: 100%; max-width: 640px; } svg.series text { fill: var(--text); }
.grid figure { max-width: 760px; }
.grid figcaption.title { color: var(--text); margin: 0 0 4px; font-weight: 600; }
.cbar { height: 12px; margin-top: 6px; border-radius: 2px; }
.cbar-labels { display: flex; justify-content: space-between; color: var(--dim); font-size: 12px;
               font-variant-numeric: tabular-nums; }
.legend { display: flex; flex-wrap: wrap; gap: 4px 16px; margin-top: 6px; color: var(--dim); font-size: 12.5px; }
.swatch { display: inline-block; width: 11px; height: 11px; border-radius: 2px; margin-right: 5px;
          vertical-align: -1px; }

/* Tables. */
.tables { display: flex; flex-wrap: wrap; gap: 0 40px; align-items: flex-start; }
table { border-collapse: collapse; margin: 4px 0 10px; font-variant-numeric: tabular-nums; }
.scroll { overflow-x: auto; max-width: 100%; }
.warn { color: #e69f00; border-left: 3px solid #e69f00; padding: 4px 10px; max-width: 60em; }
th, td { padding: 3px 12px; border-bottom: 1px solid var(--line); text-align: right; white-space: nowrap; }
th { font-weight: 500; color: var(--dim); }
table.kv th, th.row { text-align: left; color: var(--text); }
table.kv th { min-width: 200px; }
tr:hover td, tr:hover th { background: #262a33; }
.hint { text-decoration: underline dotted var(--dim); cursor: help; }
.na { color: var(--dim); }
.prose { display: inline-block; max-width: 36em; white-space: normal; text-align: left; }
code, pre { font: 12.5px/1.4 ui-monospace, "DejaVu Sans Mono", monospace; }
pre { background: var(--panel); padding: 10px; border-radius: 4px; overflow: auto; max-height: 480px; }
details summary { cursor: pointer; color: var(--accent); }
dl.defs { display: grid; grid-template-columns: max-content 1fr; gap: 4px 18px; margin: 0; }
dl.defs dt { font-family: ui-monospace, "DejaVu Sans Mono", monospace; color: var(--accent); }
dl.defs dd { margin: 0; }

/* The speed-vs-error plot. */
svg.plot { width: 100%; max-width: 900px; height: auto; background: var(--panel); border-radius: 4px;
           font: 11px system-ui, "DejaVu Sans", sans-serif; }
svg.plot .frame { fill: none; stroke: var(--line); }
svg.plot .grid { stroke: #2c3039; }
svg.plot .minor { stroke: #5a6070; }
svg.plot .zero { stroke: var(--dim); stroke-dasharray: 4 3; }
svg.plot .tick, svg.plot .legend { fill: var(--dim); }
svg.plot .axis { fill: var(--text); font-size: 12px; }
svg.plot .label { fill: var(--text); }
svg.plot .front { fill: none; stroke: var(--accent); stroke-opacity: 0.85; stroke-width: 2; stroke-linejoin: round; }
svg.plot circle { stroke: #000; stroke-width: 0.8; }
svg.plot circle.on-front { stroke: #fff; stroke-width: 2; }
)CSS";
}

const char* report_js() {
  return R"JS(
"use strict";
document.querySelectorAll(".viewer").forEach(function (viewer) {
  var stack = viewer.querySelector(".stack");
  var range = viewer.querySelector("input[type=range]");
  var dragging = false;
  function setMode(mode) {
    viewer.dataset.mode = mode;
    viewer.querySelectorAll(".modes button").forEach(function (b) {
      b.setAttribute("aria-pressed", String(b.dataset.mode === mode));
    });
  }
  function setSplit(percent) {
    percent = Math.max(0, Math.min(100, percent));
    stack.style.setProperty("--split", percent + "%");
    range.value = String(percent);
  }
  function follow(event) {
    var box = stack.getBoundingClientRect();
    setSplit(100 * (event.clientX - box.left) / box.width);
  }
  viewer.querySelectorAll(".modes button").forEach(function (b) {
    b.addEventListener("click", function () { setMode(b.dataset.mode); });
  });
  range.addEventListener("input", function () { setSplit(Number(range.value)); });
  stack.addEventListener("pointerdown", function (event) {
    if (viewer.dataset.mode === "swipe") {
      dragging = true;
      stack.setPointerCapture(event.pointerId);
      follow(event);
    } else if (viewer.dataset.mode === "toggle") {
      viewer.classList.toggle("show-b");
    }
  });
  stack.addEventListener("pointermove", function (event) { if (dragging) follow(event); });
  stack.addEventListener("pointerup", function () { dragging = false; });
  document.addEventListener("keydown", function (event) {
    if (viewer.dataset.mode === "toggle" && (event.key === " " || event.key === "t")) {
      viewer.classList.toggle("show-b");
      event.preventDefault();
    }
  });
  setMode(viewer.dataset.mode);
  setSplit(50);
});
)JS";
}

}  // namespace duo
