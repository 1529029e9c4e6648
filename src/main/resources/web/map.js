'use strict';
// The live map of the web panel: the world's floor plan in metres (the SVG's user units; world y points up,
// SVG y down, so every y is drawn as -y), the robot, its route and trail, the people walking. It zooms (the
// wheel, the + and − buttons, dragging pans) and its place labels keep one size on the screen at every zoom:
// each is drawn in screen pixels and put where it covers no other label and, where it can, no wall.

const SVG_NS = 'http://www.w3.org/2000/svg';
const LABEL_PX = 12;        // the labels' font size on the screen (legible on a 1280x800 tablet)
const LABEL_CHARS = 16;     // a label wraps its words to lines of about this many characters
const PLACE_R = 0.22;       // a place's dot, in metres
const MAX_ZOOM = 8;         // how far in the map zooms: an eighth of the floor across

const floor = { full: null, box: null, walls: [], labels: [], trail: [] };

function svgEl(name, attrs) {
  const el = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs || {})) el.setAttribute(k, v);
  return el;
}

// ---- the floor plan

/** Draws a world of GET /api/world: walls, places and their labels; the whole floor in view. */
function drawFloor(w) {
  const [x0, y0, x1, y1] = w.bounds;
  const m = 1;
  floor.full = { x: x0 - m, y: -(y1 + m), w: x1 - x0 + 2 * m, h: y1 - y0 + 2 * m };
  floor.box = { ...floor.full };
  $('map').style.aspectRatio = floor.full.w + ' / ' + floor.full.h; // no empty bands above and below the floor
  drawWalls(w.walls);
  drawPlaces(w.places);
  floor.trail = [];
  $('trail').setAttribute('points', '');
  setViewBox();
}

function drawWalls(walls) {
  $('walls').replaceChildren(...walls.map((b) => svgEl('rect', {
    x: -b.width / 2, y: -b.height / 2, width: b.width, height: b.height,
    transform: `translate(${b.cx} ${-b.cy}) rotate(${-b.yaw_deg})`,
  })));
  // Labels are kept off the walls (and the furniture, which the world gives as walls) by their bounding boxes.
  floor.walls = walls.map((b) => {
    const a = b.yaw_deg * Math.PI / 180;
    const hw = Math.abs(Math.cos(a)) * b.width / 2 + Math.abs(Math.sin(a)) * b.height / 2;
    const hh = Math.abs(Math.sin(a)) * b.width / 2 + Math.abs(Math.cos(a)) * b.height / 2;
    return { x: b.cx - hw, y: -b.cy - hh, w: 2 * hw, h: 2 * hh };
  });
}

function drawPlaces(places) {
  const dots = $('places');
  const labels = $('labels');
  dots.replaceChildren();
  labels.replaceChildren();
  floor.labels = [];
  for (const p of places) {
    const g = svgEl('g', { 'data-place': p.name });
    const title = svgEl('title');
    title.textContent = p.label + idWords(p);
    g.append(svgEl('circle', { cx: p.x, cy: -p.y, r: PLACE_R }), title);
    dots.appendChild(g);
    floor.labels.push(makeLabel(p, labels));
  }
}

/** @return a label of a place: a group in screen pixels (a halo behind the lines), measured once */
function makeLabel(p, parent) {
  const g = svgEl('g', { class: 'label', 'data-place': p.name });
  const halo = svgEl('rect', { class: 'halo' });
  const text = svgEl('text', { 'font-size': LABEL_PX + 'px' });
  wrapWords(p.label, idWords(p).trim()).forEach((line, i) => {
    const t = svgEl('tspan', { x: 0, dy: i === 0 ? '1em' : '1.2em' });
    t.textContent = line;
    text.appendChild(t);
  });
  g.append(halo, text);
  parent.appendChild(g);
  const bb = text.getBBox();
  const pad = 2;
  halo.setAttribute('x', bb.x - pad);
  halo.setAttribute('y', bb.y - pad);
  halo.setAttribute('width', bb.width + 2 * pad);
  halo.setAttribute('height', bb.height + 2 * pad);
  return { g, x: p.x, y: -p.y, left: bb.x - pad, top: bb.y - pad, w: bb.width + 2 * pad, h: bb.height + 2 * pad };
}

/** @return " (109)": a place's id, as people find it on the door; nothing when the label says it already */
function idWords(p) {
  return p.id >= 0 && !p.label.includes(String(p.id)) ? ' (' + p.id + ')' : '';
}

/** @return the label's words on short lines, the place's id on the last one when it fits there */
function wrapWords(label, id) {
  const lines = [];
  for (const word of label.split(/\s+/).filter(Boolean)) {
    const last = lines[lines.length - 1];
    if (last !== undefined && (last + ' ' + word).length <= LABEL_CHARS) lines[lines.length - 1] = last + ' ' + word;
    else lines.push(word);
  }
  if (id) {
    const last = lines[lines.length - 1];
    if (last !== undefined && (last + ' ' + id).length <= LABEL_CHARS) lines[lines.length - 1] = last + ' ' + id;
    else lines.push(id);
  }
  return lines;
}

// ---- where the labels go

/** @return how many screen pixels a metre takes now */
function pixelsPerMetre() {
  const ctm = $('map').getScreenCTM();
  return ctm && ctm.a > 0 ? ctm.a : 0;
}

function overlaps(a, b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

function overlapArea(a, b) {
  const w = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x);
  const h = Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0;
}

function within(a, view) {
  return a.x >= view.x && a.y >= view.y && a.x + a.w <= view.x + view.w && a.y + a.h <= view.y + view.h;
}

/**
 * Puts every label beside its place at the current zoom: of the spots around the dot, the first that covers no
 * wall, else the one that covers least; a label with no spot free of other labels is left out (its place still
 * names itself on hover, and zooming in makes room for it).
 */
function layoutLabels() {
  const ppm = pixelsPerMetre();
  if (!ppm || !floor.box) return;
  const taken = [];
  const dots = floor.labels.map((l) => ({ x: l.x - PLACE_R, y: l.y - PLACE_R, w: 2 * PLACE_R, h: 2 * PLACE_R }));
  floor.labels.forEach((label, i) => {
    const others = dots.filter((_, j) => j !== i);
    const spot = bestSpot(label, ppm, taken, others);
    label.g.dataset.shown = spot ? 'true' : 'false';
    label.g.style.display = spot ? '' : 'none';
    if (!spot) return;
    taken.push(spot);
    label.g.setAttribute('transform',
      `translate(${spot.x} ${spot.y}) scale(${1 / ppm}) translate(${-label.left} ${-label.top})`);
  });
}

/** @return the box (in metres) where a label goes, or null when every spot covers another label */
function bestSpot(label, ppm, taken, dots) {
  const w = label.w / ppm;
  const h = label.h / ppm;
  const r = PLACE_R + 3 / ppm;
  const { x, y } = label;
  // Beside the dot, then above or below it: centred first, then slid sideways an eighth at a time, so that a
  // label finds the gap between a wall and a piece of furniture.
  const spots = [[x + r, y - h / 2], [x - r - w, y - h / 2]];
  for (const top of [y - r - h, y + r]) {
    for (let k = 0; k <= 8; k++) spots.push([x - w / 2 + (k % 2 ? 1 : -1) * Math.ceil(k / 2) * w / 8, top]);
  }
  let best = null;
  for (const [sx, sy] of spots) {
    const box = { x: sx, y: sy, w, h };
    if (!within(box, floor.box) || taken.some((t) => overlaps(box, t))) continue;
    const cover = floor.walls.concat(dots).reduce((sum, b) => sum + overlapArea(box, b), 0);
    if (!best || cover < best.cover) best = { box, cover };
    if (cover === 0) break;
  }
  return best && best.box;
}

// ---- zoom and pan

function setViewBox() {
  const b = floor.box;
  $('map').setAttribute('viewBox', [b.x, b.y, b.w, b.h].join(' '));
  $('map').dataset.zoom = (floor.full.w / b.w).toFixed(2);
  layoutLabels();
}

/** Zooms by a factor about a point of the floor (metres, SVG coordinates), between the whole floor and MAX_ZOOM. */
function zoomMap(factor, cx, cy) {
  if (!floor.full) return;
  const f = floor.full;
  const b = floor.box;
  const w = Math.min(f.w, Math.max(f.w / MAX_ZOOM, b.w / factor));
  const h = w * f.h / f.w;
  const px = cx === undefined ? b.x + b.w / 2 : cx;
  const py = cy === undefined ? b.y + b.h / 2 : cy;
  floor.box = clampBox({ x: px - (px - b.x) * w / b.w, y: py - (py - b.y) * h / b.h, w, h });
  setViewBox();
}

/** @return the box moved back inside the floor */
function clampBox(b) {
  const f = floor.full;
  return { x: Math.min(Math.max(b.x, f.x), f.x + f.w - b.w), y: Math.min(Math.max(b.y, f.y), f.y + f.h - b.h),
    w: b.w, h: b.h };
}

/** @return where a point of the screen is on the floor (SVG coordinates) */
function floorPoint(clientX, clientY) {
  const svg = $('map');
  const p = svg.createSVGPoint();
  p.x = clientX;
  p.y = clientY;
  return p.matrixTransform(svg.getScreenCTM().inverse());
}

/** Wires the zoom buttons, the wheel and dragging (once, when the page starts). */
function wireZoom() {
  const svg = $('map');
  $('zoom-in').addEventListener('click', () => zoomMap(1.5));
  $('zoom-out').addEventListener('click', () => zoomMap(1 / 1.5));
  $('zoom-all').addEventListener('click', () => zoomMap(1 / MAX_ZOOM));
  svg.addEventListener('wheel', (e) => {
    e.preventDefault(); // the wheel zooms the map, not the page, while the pointer is on it
    const p = floorPoint(e.clientX, e.clientY);
    zoomMap(e.deltaY < 0 ? 1.25 : 0.8, p.x, p.y);
  }, { passive: false });
  let drag = null;
  svg.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY, box: { ...floor.box } };
    svg.setPointerCapture(e.pointerId);
  });
  svg.addEventListener('pointermove', (e) => {
    const ppm = pixelsPerMetre();
    if (!drag || !ppm) return;
    floor.box = clampBox({ ...drag.box, x: drag.box.x - (e.clientX - drag.x) / ppm,
      y: drag.box.y - (e.clientY - drag.y) / ppm });
    setViewBox();
  });
  svg.addEventListener('pointerup', () => { drag = null; });
  window.addEventListener('resize', layoutLabels); // a metre takes other pixels when the map's size changes
}

// ---- the robot and the people

/** Draws one pose event: the robot, the way it came, the route ahead, the people, the place it drives to. */
function drawPose(p) {
  const robot = $('robot');
  robot.dataset.poses = Number(robot.dataset.poses || 0) + 1; // how often the map moved (the test counts it)
  robot.setAttribute('transform', `translate(${p.x} ${-p.y}) rotate(${-p.yaw_deg})`);
  robot.dataset.x = p.x;
  robot.dataset.y = p.y;
  const last = floor.trail[floor.trail.length - 1];
  if (!last || Math.hypot(last[0] - p.x, last[1] - p.y) > 0.05) {
    floor.trail.push([p.x, p.y]);
    if (floor.trail.length > 4000) floor.trail.shift();
    $('trail').setAttribute('points', floor.trail.map(([x, y]) => x + ',' + -y).join(' '));
  }
  $('route').setAttribute('points', (p.route.length ? [[p.x, p.y], ...p.route] : [])
    .map(([x, y]) => x + ',' + -y).join(' '));
  $('people').replaceChildren(...p.people.map(([x, y]) => svgEl('circle', { cx: x, cy: -y, r: 0.25 })));
  for (const g of $('places').children) {
    g.firstChild.classList.toggle('target', g.dataset.place === p.target);
  }
}

// ---- a fleet

/** Each robot's colour, in the world file's order (told apart also by the name beside it, not by colour alone). */
const FLEET_COLOURS = ['#0b5cad', '#b35900', '#1b7f3b', '#7a3fb0'];

/**
 * Draws every robot of a fleet's pose event: its body and heading, its name, its route ahead, and the request it
 * serves as this user's list shows it (a request the user may not see is not named: the list does not hold it).
 *
 * @param serving the request each robot serves, by robot name, from the user's own list of requests
 */
function drawFleet(robots, serving) {
  const fleet = $('fleet');
  const one = robots.length < 2;
  $('robot').style.display = one ? '' : 'none';
  $('route').style.display = one ? '' : 'none';
  $('trail').style.display = one ? '' : 'none'; // one trail would join the robots' paths into one line
  if (one) {
    fleet.replaceChildren();
    return;
  }
  fleet.replaceChildren(...robots.flatMap((r, i) => {
    const colour = FLEET_COLOURS[i % FLEET_COLOURS.length];
    const route = svgEl('polyline', { class: 'route', stroke: colour, 'data-route': r.name,
      points: (r.route.length ? [[r.x, r.y], ...r.route] : []).map(([x, y]) => x + ',' + -y).join(' ') });
    const g = svgEl('g', { class: 'robot', 'data-robot': r.name, 'data-state': r.state, 'data-x': r.x, 'data-y': r.y });
    const body = svgEl('g', { transform: `translate(${r.x} ${-r.y}) rotate(${-r.yaw_deg})` });
    body.append(svgEl('circle', { r: 0.35, fill: colour }), svgEl('line', { x1: 0, y1: 0, x2: 0.5, y2: 0 }));
    const name = svgEl('text', { x: r.x + 0.45, y: -r.y - 0.45, fill: colour });
    const doing = serving.get(r.name);
    name.textContent = r.name + (doing ? ' · request ' + doing : '') + (r.state === 'BRAKED' ? ' · braked' : '');
    const title = svgEl('title');
    title.textContent = name.textContent + (r.target ? ', driving to ' + r.target : '');
    g.append(body, name, title);
    return [route, g];
  }));
}
