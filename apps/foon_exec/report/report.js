// foon_exec --report: the replay (embedded into report.html at build time).
//
// #replay-data holds one replay per trial:
//   {"seed", "width_px", "height_px", "stride",
//    "steps": [{"index", "action", "start_s", "end_s"}],
//    "groups": [GROUP, ...], "frames": [[t_s, group index, ...], ...]}
// A GROUP is a list of primitives made by draw_scene (scene_snapshot.hpp),
// in pixels: ["p", [x0, y0, ...], closed, round, fill, stroke, width],
// ["d", x, y, radius, fill], ["t", x, y, text, font_px, bold, fill, max_width].
// This script only paints them: what a scene looks like is decided in C++,
// once, for the snapshots, the video and this replay alike.
(function () {
  "use strict";
  var root = document.documentElement;
  var dataElement = document.getElementById("replay-data");
  var replays = dataElement ? JSON.parse(dataElement.textContent) : [];
  var canvas = document.getElementById("replay-canvas");
  if (!replays.length || !canvas) {
    root.setAttribute("data-replay", "none");
    return;
  }
  var ctx = canvas.getContext("2d");
  var slider = document.getElementById("replay-slider");
  var button = document.getElementById("replay-play");
  var label = document.getElementById("replay-time");
  var speed = document.getElementById("replay-speed");
  var menu = document.getElementById("replay-trial");

  function paintPath(item) {
    var p = item[1];
    if (p.length < 2) return;
    ctx.beginPath();
    ctx.moveTo(p[0], p[1]);
    for (var i = 2; i + 1 < p.length; i += 2) ctx.lineTo(p[i], p[i + 1]);
    if (item[2]) ctx.closePath();
    if (item[4]) {
      ctx.fillStyle = item[4];
      ctx.fill();
    }
    if (item[5]) {
      ctx.strokeStyle = item[5];
      ctx.lineWidth = item[6];
      ctx.lineCap = item[3] ? "round" : "butt";
      ctx.lineJoin = item[3] ? "round" : "miter";
      ctx.stroke();
    }
  }
  function paintDot(item) {
    if (!item[4]) return;
    ctx.beginPath();
    ctx.arc(item[1], item[2], item[3], 0, 2 * Math.PI);
    ctx.fillStyle = item[4];
    ctx.fill();
  }
  function paintText(item) {
    if (!item[6]) return;
    ctx.font = (item[5] ? "bold " : "") + item[4] + "px sans-serif";
    ctx.fillStyle = item[6];
    // The box was measured with Cairo's font: the browser's may be wider, so squeeze into it.
    if (item[7] > 0) ctx.fillText(item[3], item[1], item[2], item[7]);
    else ctx.fillText(item[3], item[1], item[2]);
  }
  function paint(group) {
    group.forEach(function (item) {
      if (item[0] === "p") paintPath(item);
      else if (item[0] === "d") paintDot(item);
      else if (item[0] === "t") paintText(item);
    });
  }

  var replay = null, frame = 0, playing = false, simTime = 0, last = null;
  function select(index) {
    replay = replays[index];
    canvas.width = replay.width_px;
    canvas.height = replay.height_px;
    slider.max = String(replay.frames.length - 1);
    frame = 0;
    simTime = replay.frames[0][0];
    draw();
  }
  function stepAt(t) {
    for (var i = 0; i < replay.steps.length; i++)
      if (t >= replay.steps[i].start_s && t <= replay.steps[i].end_s) return replay.steps[i];
    return null;
  }
  function draw() {
    var f = replay.frames[frame], t = f[0];
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    var painted = 0;
    for (var k = 1; k < f.length; k++) {
      paint(replay.groups[f[k]]);
      painted += replay.groups[f[k]].length;
    }
    canvas.setAttribute("data-painted", String(painted));  // primitives of this frame (for tests)
    var step = stepAt(t), end = replay.frames[replay.frames.length - 1][0];
    slider.value = String(frame);
    label.textContent = "t = " + t.toFixed(1) + " s of " + end.toFixed(1) + " s" +
        (step ? ", step " + step.index + " " + step.action : "");
  }
  function tick(now) {
    if (!playing) return;
    if (last !== null) simTime += (now - last) / 1000 * parseFloat(speed.value);
    last = now;
    var frames = replay.frames;
    while (frame + 1 < frames.length && frames[frame + 1][0] <= simTime) frame++;
    draw();
    if (frame + 1 >= frames.length) {
      playing = false;
      button.textContent = "play";
      return;
    }
    window.requestAnimationFrame(tick);
  }
  button.addEventListener("click", function () {
    playing = !playing;
    button.textContent = playing ? "pause" : "play";
    if (playing) {
      if (frame + 1 >= replay.frames.length) frame = 0;
      simTime = replay.frames[frame][0];
      last = null;
      window.requestAnimationFrame(tick);
    }
  });
  slider.addEventListener("input", function () {
    frame = parseInt(slider.value, 10);
    simTime = replay.frames[frame][0];
    last = null;
    draw();
  });
  if (menu) {
    menu.addEventListener("change", function () {
      playing = false;
      button.textContent = "play";
      select(parseInt(menu.value, 10));
    });
  }
  select(0);
  root.setAttribute("data-replay", "ready");
})();
