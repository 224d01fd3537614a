// formation-strategy replay viewer: draws an rcssserver game (fs_view's JSON, format "fs_view/1") on a canvas.
// Coordinates are rcssserver's global frame: metres, origin at the centre, +x to the right goal, +y down.
// URL hash options: #cycle=N (show cycle N, paused), &play=1, &speed=S, &canvas=WxH (fixed canvas size in CSS
// pixels instead of filling the window, for reproducible screenshots), and the toggles &follow= &targets=
// &contexts= &marking= &leaders= &trail= (1 on, 0 off).
// The page writes what it drew into <pre id="fs-state"> (JSON) and document.title, for tests.
"use strict";
(function () {
  const FIELD = { halfLength: 52.5, halfWidth: 34, goalHalfWidth: 7.01, goalDepth: 2.44, penaltyLength: 16.5,
    penaltyHalfWidth: 20.16, goalAreaLength: 5.5, goalAreaHalfWidth: 9.16, centreRadius: 9.15,
    penaltySpot: 11, cornerRadius: 1, margin: 5 };
  const COLORS = { l: "rgb(240,200,20)", lGoalie: "rgb(60,220,120)", r: "rgb(220,40,50)",
    rGoalie: "rgb(170,60,220)", grass: "rgb(40,140,50)", stripe: "rgb(50,146,60)", lines: "rgb(245,245,245)",
    ball: "#ffffff", target: { l: "rgba(255,235,120,0.95)", r: "rgba(255,140,150,0.95)" },
    marking: "rgba(255,90,255,0.9)", leader: "rgba(120,200,255,0.9)" };
  const PLAYER_RADIUS = 1.1, BALL_RADIUS = 0.6, CYCLE_MS = 100;  // rcssserver simulator_step 100 ms

  const $ = (id) => document.getElementById(id);
  const canvas = $("field"), ctx = canvas.getContext("2d");
  let game = null, frame = 0, playing = false, speed = 1, lastTick = 0, accum = 0;
  const opts = { follow: false, targets: true, contexts: false, marking: true, leaders: false, trail: true };
  let view = { scale: 8, ox: 0, oy: 0 };
  let fixedSize = null;  // [w, h] from #canvas=WxH

  function lastAtOrBefore(list, cycle) {  // list sorted by [0] = cycle; binary search
    let lo = 0, hi = list.length - 1, best = -1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (list[mid][0] <= cycle) { best = mid; lo = mid + 1; } else { hi = mid - 1; }
    }
    return best >= 0 ? list[best] : null;
  }

  function frameIndexForCycle(cycle) {
    const f = game.frames;
    for (let i = 0; i < f.length; ++i) if (f[i][0] >= cycle) return i;
    return f.length - 1;
  }

  function resize() {
    const top = $("top").offsetHeight, bottom = $("controls").offsetHeight;
    canvas.width = fixedSize ? fixedSize[0] : Math.max(320, window.innerWidth);
    canvas.height = fixedSize ? fixedSize[1] : Math.max(200, window.innerHeight - top - bottom);
    draw();
  }

  function computeView(ball) {
    const m = FIELD.margin, fw = 2 * (FIELD.halfLength + m), fh = 2 * (FIELD.halfWidth + m);
    let scale = Math.min(canvas.width / fw, canvas.height / fh);
    let cx = 0, cy = 0;
    if (opts.follow && ball) {
      scale *= 2.5;
      const hw = canvas.width / scale / 2, hh = canvas.height / scale / 2;
      const maxX = Math.max(0, FIELD.halfLength + m - hw), maxY = Math.max(0, FIELD.halfWidth + m - hh);
      cx = Math.max(-maxX, Math.min(maxX, ball[0]));
      cy = Math.max(-maxY, Math.min(maxY, ball[1]));
    }
    view = { scale, ox: canvas.width / 2 - cx * scale, oy: canvas.height / 2 - cy * scale };
  }
  // Drawn radius in pixels: 1.1 m, but at least 6 px to be seen and at most 16 px when zoomed in.
  const playerRadius = () => Math.min(16, Math.max(6, PLAYER_RADIUS * view.scale));
  const px = (x) => view.ox + x * view.scale;
  const py = (y) => view.oy + y * view.scale;

  function drawField() {
    const s = view.scale, L = FIELD.halfLength, W = FIELD.halfWidth;
    ctx.fillStyle = "#23262a";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.fillStyle = COLORS.grass;
    ctx.fillRect(px(-L - FIELD.margin), py(-W - FIELD.margin), 2 * (L + FIELD.margin) * s, 2 * (W + FIELD.margin) * s);
    ctx.fillStyle = COLORS.stripe;
    for (let i = 0; i < 10; i += 2) ctx.fillRect(px(-L + i * 10.5), py(-W), 10.5 * s, 2 * W * s);
    ctx.strokeStyle = COLORS.lines;
    ctx.lineWidth = Math.max(1, s / 4);
    const rect = (x0, y0, x1, y1) => ctx.strokeRect(px(Math.min(x0, x1)), py(Math.min(y0, y1)),
      Math.abs(x1 - x0) * s, Math.abs(y1 - y0) * s);
    rect(-L, -W, L, W);
    ctx.beginPath(); ctx.moveTo(px(0), py(-W)); ctx.lineTo(px(0), py(W)); ctx.stroke();
    ctx.beginPath(); ctx.arc(px(0), py(0), FIELD.centreRadius * s, 0, 2 * Math.PI); ctx.stroke();
    ctx.fillStyle = COLORS.lines;
    ctx.beginPath(); ctx.arc(px(0), py(0), 0.3 * s, 0, 2 * Math.PI); ctx.fill();
    for (const side of [-1, 1]) {
      const gx = side * L;
      rect(gx, -FIELD.penaltyHalfWidth, gx - side * FIELD.penaltyLength, FIELD.penaltyHalfWidth);
      rect(gx, -FIELD.goalAreaHalfWidth, gx - side * FIELD.goalAreaLength, FIELD.goalAreaHalfWidth);
      const spot = gx - side * FIELD.penaltySpot;
      ctx.beginPath(); ctx.arc(px(spot), py(0), 0.3 * s, 0, 2 * Math.PI); ctx.fill();
      const half = Math.acos((FIELD.penaltyLength - FIELD.penaltySpot) / FIELD.centreRadius);
      const mid = side > 0 ? Math.PI : 0;
      ctx.beginPath(); ctx.arc(px(spot), py(0), FIELD.centreRadius * s, mid - half, mid + half); ctx.stroke();
      for (const v of [-1, 1]) {
        const start = side > 0 ? (v > 0 ? Math.PI : Math.PI / 2) : (v > 0 ? 1.5 * Math.PI : 0);
        ctx.beginPath(); ctx.arc(px(gx), py(v * W), FIELD.cornerRadius * s, start, start + Math.PI / 2); ctx.stroke();
      }
      ctx.fillStyle = "rgb(60,60,60)";
      const gx0 = Math.min(gx, gx + side * FIELD.goalDepth);
      ctx.fillRect(px(gx0), py(-FIELD.goalHalfWidth), FIELD.goalDepth * s, 2 * FIELD.goalHalfWidth * s);
      rect(gx, -FIELD.goalHalfWidth, gx + side * FIELD.goalDepth, FIELD.goalHalfWidth);
      ctx.fillStyle = COLORS.lines;
    }
  }

  function arrow(x0, y0, x1, y1, color, width, dash) {
    ctx.strokeStyle = color; ctx.fillStyle = color; ctx.lineWidth = width;
    ctx.setLineDash(dash || []);
    ctx.beginPath(); ctx.moveTo(px(x0), py(y0)); ctx.lineTo(px(x1), py(y1)); ctx.stroke();
    ctx.setLineDash([]);
    const a = Math.atan2(y1 - y0, x1 - x0), h = 9;
    ctx.beginPath();
    ctx.moveTo(px(x1), py(y1));
    ctx.lineTo(px(x1) - h * Math.cos(a - 0.4), py(y1) - h * Math.sin(a - 0.4));
    ctx.lineTo(px(x1) - h * Math.cos(a + 0.4), py(y1) - h * Math.sin(a + 0.4));
    ctx.closePath(); ctx.fill();
  }

  function drawPlayer(p, state) {
    const [sideIdx, unum, x, y, body, flags] = p;
    const side = sideIdx === 0 ? "l" : "r";
    const goalie = (flags & 0x8) !== 0, kicking = (flags & 0x2) !== 0;
    const r = playerRadius();
    ctx.fillStyle = goalie ? COLORS[side + "Goalie"] : COLORS[side];
    ctx.beginPath(); ctx.arc(px(x), py(y), r, 0, 2 * Math.PI); ctx.fill();
    ctx.strokeStyle = kicking ? "#ffffff" : "#141414";
    ctx.lineWidth = kicking ? 2.5 : 1;
    ctx.stroke();
    if (body !== null) {
      const a = body * Math.PI / 180;
      ctx.strokeStyle = "#141414"; ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.moveTo(px(x) + r * Math.cos(a), py(y) + r * Math.sin(a));
      ctx.lineTo(px(x) + 1.9 * r * Math.cos(a), py(y) + 1.9 * r * Math.sin(a));
      ctx.stroke();
    }
    if (flags & 0xC0000) {  // rcssserver YELLOW_CARD 0x40000, RED_CARD 0x80000: a card at the upper right
      ctx.fillStyle = (flags & 0x80000) ? "#ff2020" : "#ffe000";
      ctx.fillRect(px(x) + 0.6 * r, py(y) - 1.3 * r, 0.5 * r, 0.7 * r);
    }
    ctx.fillStyle = side === "r" && !goalie ? "#ffffff" : "#000000";
    ctx.font = "bold " + Math.round(r * 1.1) + "px DejaVu Sans, Arial, sans-serif";
    ctx.textAlign = "center"; ctx.textBaseline = "middle";
    ctx.fillText(String(unum), px(x), py(y) + 0.5);
    state.players.push({ id: side + unum, x, y, px: +px(x).toFixed(1), py: +py(y).toFixed(1), goalie });
  }

  function overlayRows(cycle) {
    return game.overlay && game.overlay[String(cycle)] ? game.overlay[String(cycle)] : [];
  }

  function drawOverlays(f, rows, state) {
    const pos = {};
    for (const p of f[3]) pos[(p[0] === 0 ? "l" : "r") + p[1]] = [p[2], p[3]];
    const drawn = { targets: 0, marking: 0, leaders: 0 };
    for (const row of rows) {
      const [side, unum, context, tx, ty, markSide, markUnum, leader] = row;
      const me = pos[side + unum];
      if (!me) continue;
      if (opts.leaders && leader !== null && pos[side + leader]) {
        const l = pos[side + leader];
        arrow(me[0], me[1], l[0], l[1], COLORS.leader, 1.5, [2, 3]);
        ++drawn.leaders;
      }
      if (opts.marking && markUnum !== null && pos[markSide + markUnum]) {
        const m = pos[markSide + markUnum];
        arrow(me[0], me[1], m[0], m[1], COLORS.marking, 2, [6, 4]);
        ++drawn.marking;
      }
      if (opts.targets && tx !== null) {
        ctx.strokeStyle = COLORS.target[side]; ctx.lineWidth = 1.5; ctx.setLineDash([4, 3]);
        ctx.beginPath(); ctx.moveTo(px(me[0]), py(me[1])); ctx.lineTo(px(tx), py(ty)); ctx.stroke();
        ctx.setLineDash([]);
        const k = 5;
        ctx.lineWidth = 2.5;
        ctx.beginPath();
        ctx.moveTo(px(tx) - k, py(ty) - k); ctx.lineTo(px(tx) + k, py(ty) + k);
        ctx.moveTo(px(tx) + k, py(ty) - k); ctx.lineTo(px(tx) - k, py(ty) + k);
        ctx.stroke();
        state.targets.push({ id: side + unum, x: tx, y: ty });
        ++drawn.targets;
      }
      if (opts.contexts && context) {
        ctx.font = "11px DejaVu Sans, Arial, sans-serif"; ctx.textAlign = "center"; ctx.textBaseline = "bottom";
        ctx.fillStyle = "rgba(0,0,0,0.6)";
        const w = ctx.measureText(context).width + 6, r = playerRadius();
        ctx.fillRect(px(me[0]) - w / 2, py(me[1]) - r - 16, w, 14);
        ctx.fillStyle = "#ffd9a0";
        ctx.fillText(context, px(me[0]), py(me[1]) - r - 3);
      }
    }
    state.overlay = drawn;
  }

  function contextSummary(rows) {
    const count = { l: {}, r: {} };
    for (const row of rows) if (row[2]) count[row[0]][row[2]] = (count[row[0]][row[2]] || 0) + 1;
    const parts = [];
    for (const s of ["l", "r"]) {
      const names = Object.keys(count[s]).sort((a, b) => count[s][b] - count[s][a]);
      if (names.length) parts.push(s + ": " + names[0] + (names.length > 1 ? " (+" + (names.length - 1) + ")" : ""));
    }
    return parts.length ? "context " + parts.join(", ") : "";
  }

  function draw() {
    if (!game || game.frames.length === 0) return;
    const f = game.frames[frame];
    const cycle = f[0], ball = [f[1], f[2]];
    computeView(ball);
    drawField();
    const state = { cycle, frame, ball: { x: ball[0], y: ball[1] }, players: [], targets: [] };
    const rows = overlayRows(cycle);
    drawOverlays(f, rows, state);
    for (const p of f[3]) drawPlayer(p, state);
    if (opts.trail) {
      ctx.strokeStyle = "rgba(255,255,255,0.5)"; ctx.lineWidth = 2;
      ctx.beginPath();
      for (let i = Math.max(0, frame - 10); i <= frame; ++i) {
        const g = game.frames[i];
        if (i === Math.max(0, frame - 10)) ctx.moveTo(px(g[1]), py(g[2])); else ctx.lineTo(px(g[1]), py(g[2]));
      }
      ctx.stroke();
    }
    const br = Math.max(3.5, BALL_RADIUS * view.scale);
    ctx.fillStyle = COLORS.ball;
    ctx.beginPath(); ctx.arc(px(ball[0]), py(ball[1]), br, 0, 2 * Math.PI); ctx.fill();
    ctx.strokeStyle = "#000"; ctx.lineWidth = 1; ctx.stroke();
    state.ball.px = +px(ball[0]).toFixed(1);
    state.ball.py = +py(ball[1]).toFixed(1);

    const team = lastAtOrBefore(game.teams, cycle) || [0, "left", "right", 0, 0];
    const pm = lastAtOrBefore(game.playmodes, cycle);
    $("team-l").textContent = team[1];
    $("team-r").textContent = team[2];
    $("score").textContent = team[3] + " : " + team[4];
    $("playmode").textContent = pm ? pm[1] : "";
    $("cycle").textContent = "cycle " + cycle;
    $("context").textContent = contextSummary(rows);
    const msg = lastAtOrBefore(game.messages, cycle);
    $("message").textContent = msg && cycle - msg[0] < 50 ? msg[2] : "";
    $("slider").value = String(frame);
    $("btn-play").innerHTML = playing ? "&#10074;&#10074;" : "&#9654;";
    state.playmode = pm ? pm[1] : "";
    state.score = [team[3], team[4]];
    state.teams = [team[1], team[2]];
    state.canvas = [canvas.width, canvas.height];
    state.canvas_offset = [canvas.offsetLeft, canvas.offsetTop];  // canvas pixel (0,0) in the page
    state.scale = view.scale;
    $("fs-state").textContent = JSON.stringify(state);
    document.title = "fs_view: cycle " + cycle + " (" + (frame + 1) + "/" + game.frames.length + ")";
  }

  function seek(i) {
    frame = Math.max(0, Math.min(game.frames.length - 1, i));
    draw();
  }

  function tick(now) {
    if (playing) {
      accum += (now - lastTick) * speed;
      const steps = Math.floor(accum / CYCLE_MS);
      if (steps > 0) {
        accum -= steps * CYCLE_MS;
        if (frame + steps >= game.frames.length - 1) { playing = false; }
        seek(frame + steps);
      }
    }
    lastTick = now;
    requestAnimationFrame(tick);
  }

  function setPlaying(on) { playing = on; accum = 0; lastTick = performance.now(); draw(); }

  function stepSpeed(dir) {
    const sel = $("speed"), i = Math.max(0, Math.min(sel.options.length - 1, sel.selectedIndex + dir));
    sel.selectedIndex = i;
    speed = parseFloat(sel.value);
  }

  function bindOption(key, id, keyName) {
    const box = $(id);
    box.checked = opts[key];
    box.addEventListener("change", () => { opts[key] = box.checked; draw(); });
    return { key, box, keyName };
  }

  function applyHash() {
    const params = new URLSearchParams(window.location.hash.replace(/^#/, ""));
    for (const key of Object.keys(opts)) {  // &follow=1, &targets=0, &contexts=1, &marking=0, &leaders=1, &trail=0
      if (params.has(key)) { opts[key] = params.get(key) === "1"; $("opt-" + key).checked = opts[key]; }
    }
    const size = /^(\d+)x(\d+)$/.exec(params.get("canvas") || "");
    if (size) { fixedSize = [Math.max(100, +size[1]), Math.max(100, +size[2])]; resize(); }
    if (params.has("speed")) { speed = parseFloat(params.get("speed")) || 1; }
    if (params.has("cycle")) { playing = false; seek(frameIndexForCycle(parseInt(params.get("cycle"), 10) || 0)); }
    if (params.get("play") === "1") setPlaying(true);
    draw();
  }

  function start(data) {
    game = data;
    if (!game || !Array.isArray(game.frames) || game.frames.length === 0) {
      document.title = "fs_view: no frames";
      $("fs-state").textContent = JSON.stringify({ error: "no frames" });
      return;
    }
    $("slider").max = String(game.frames.length - 1);
    $("slider").addEventListener("input", (e) => { seek(parseInt(e.target.value, 10)); });
    $("btn-play").addEventListener("click", () => setPlaying(!playing));
    $("btn-back").addEventListener("click", () => { playing = false; seek(frame - 1); });
    $("btn-fwd").addEventListener("click", () => { playing = false; seek(frame + 1); });
    $("speed").addEventListener("change", (e) => { speed = parseFloat(e.target.value); });
    const toggles = [bindOption("follow", "opt-follow", "f"), bindOption("targets", "opt-targets", "t"),
      bindOption("contexts", "opt-contexts", "c"), bindOption("marking", "opt-marking", "m"),
      bindOption("leaders", "opt-leaders", "l"), bindOption("trail", "opt-trail", "b")];
    if (!game.overlay) for (const id of ["opt-targets", "opt-contexts", "opt-marking", "opt-leaders"])
      $(id).parentElement.style.display = "none";
    window.addEventListener("keydown", (e) => {
      if (e.target.tagName === "SELECT") return;
      const k = e.key;
      if (k === " ") { setPlaying(!playing); }
      else if (k === "ArrowRight") { playing = false; seek(frame + (e.shiftKey ? 10 : 1)); }
      else if (k === "ArrowLeft") { playing = false; seek(frame - (e.shiftKey ? 10 : 1)); }
      else if (k === "PageDown") { seek(frame + 100); }
      else if (k === "PageUp") { seek(frame - 100); }
      else if (k === "Home") { seek(0); }
      else if (k === "End") { seek(game.frames.length - 1); }
      else if (k === "+" || k === "=") { stepSpeed(1); }
      else if (k === "-") { stepSpeed(-1); }
      else {
        const t = toggles.find((o) => o.keyName === k.toLowerCase());
        if (!t) return;
        opts[t.key] = !opts[t.key]; t.box.checked = opts[t.key]; draw();
      }
      e.preventDefault();
    });
    window.addEventListener("resize", resize);
    window.addEventListener("hashchange", applyHash);
    resize();
    applyHash();
    requestAnimationFrame((now) => { lastTick = now; tick(now); });
  }

  const embedded = JSON.parse($("fs-game").textContent);
  if (embedded) {
    start(embedded);
  } else {
    // fs_view serve: the game comes from the same local server.
    fetch("data.json").then((r) => r.json()).then(start).catch((err) => {
      document.title = "fs_view: cannot load data.json";
      $("message").textContent = "cannot load data.json: " + err;
    });
  }
})();
