// covernet dashboard: folds the ground station's event stream into the state
// it draws. Live: /events (server-sent events) sends a snapshot, then every
// event; a reconnect gets a fresh snapshot. Replay: /api/events holds the
// whole recorded stream and a slider picks the instant. applyEvent mirrors
// core::DashboardState::apply (common/core/dashboard/dashboard_state.cpp).
'use strict';

const TRACK_POINTS = 200;
const LINK_HISTORY_POINTS = 300;  // DashboardState::kLinkHistoryPoints
const SVG_NS = 'http://www.w3.org/2000/svg';

function emptyState(mode) {
  return { mode, seq: 0, t: 0, finished: false, mission: null, agents: {}, counters: {},
           mscr: null, mscr_history: [], blocks: [], links: {}, link_quality: {}, link_quality_history: {}, drops: [],
           coverage: null, coverage_history: [], point_coverage: null, lost: [], latest: {} };
}

function applyEvent(state, ev) {
  state.seq = ev.seq;
  state.t = Math.max(state.t, ev.t);
  switch (ev.kind) {
    case 'mission':
      state.mission = ev.mission || null;
      state.coverage_history = []; state.lost = [];
      break;
    case 'telemetry': {
      const a = state.agents[ev.agent] || (state.agents[ev.agent] = { track: [] });
      a.role = ev.role || ''; a.activity = ev.activity || ''; a.segment = ev.segment || null;
      if (a.segment) a.track.push([a.segment.t0, a.segment.from[0], a.segment.from[1]]);
      if (a.track.length > TRACK_POINTS) a.track.shift();
      break;
    }
    case 'counters': state.counters[ev.agent] = ev.counters || {}; break;
    case 'mscr':
      state.mscr = { t: ev.t, mscr: ev.mscr, r: ev.r || [], delivered: ev.delivered };
      state.mscr_history.push([ev.t, ev.mscr, ...(ev.r || [])]);
      break;
    case 'block': state.blocks.push([ev.col, ev.row, ev.t]); break;
    case 'link': state.links[ev.a + '|' + ev.b] = { a: ev.a, b: ev.b, up: ev.up, t: ev.t }; break;
    case 'link_quality': {
      const key = ev.a + '|' + ev.b;
      const q = Object.assign({}, ev); delete q.seq; delete q.kind;
      state.link_quality[key] = q;
      const h = state.link_quality_history[key] || (state.link_quality_history[key] = []);
      h.push([ev.t, ev.packet_loss ?? null, ev.delay_p50 ?? null, ev.delay_p95 ?? null]);
      if (h.length > LINK_HISTORY_POINTS) h.shift();
      break;
    }
    case 'drop': {
      const d = Object.assign({}, ev); delete d.seq; delete d.kind;
      state.drops.push(d);
      break;
    }
    case 'coverage':
      state.coverage = { t: ev.t, h: ev.h || [], observations: ev.observations || 0 };
      state.coverage_history.push([ev.t, ...(ev.h || [])]);
      break;
    case 'points': state.point_coverage = { t: ev.t, c: ev.c || [] }; break;
    case 'camera_lost': state.lost.push({ camera: ev.camera, t: ev.t }); break;
    case 'end': state.finished = true; break;
    default: {
      // A kind this page does not fold (a later build's): kept as the latest of its kind.
      const copy = Object.assign({}, ev); delete copy.seq; delete copy.kind;
      state.latest[ev.kind] = copy;
    }
  }
}

// Position of a motion segment at t, clamped to its span (MotionSegment::position_at).
function positionAt(seg, t) {
  if (!seg) return null;
  const t1 = seg.t1 === null ? Infinity : seg.t1;
  if (!(t1 > seg.t0) || t <= seg.t0) return seg.from;
  if (t >= t1) return seg.to;
  const f = (t - seg.t0) / (t1 - seg.t0);
  return [0, 1, 2].map(i => seg.from[i] + f * (seg.to[i] - seg.from[i]));
}

function el(name, attrs, parent) {
  const e = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function text(id, value) { const e = document.getElementById(id); if (e) e.textContent = value; return e; }

// Light yellow (sensed early) to dark blue (sensed late).
function shade(f) {
  const c0 = [255, 237, 160], c1 = [37, 52, 148];
  const c = c0.map((v, i) => Math.round(v + f * (c1[i] - v)));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}

const ROLE_COLOUR = { sn: '#d9480f', gn: '#1971c2', gateway: '#5f3dc4', ground_station: '#2b8a3e', uav: '#1971c2' };

function totals(counters) {
  const sum = { generated: 0, delivered: 0, duplicates_dropped: 0, retransmissions: 0, rejected: 0 };
  const reasons = {};
  for (const c of Object.values(counters)) {
    for (const k of Object.keys(sum)) sum[k] += c[k] || 0;
    for (const [r, n] of Object.entries(c.rejections || {})) reasons[r] = (reasons[r] || 0) + n;
  }
  sum.reasons = reasons;
  return sum;
}

// A panel's SVG, emptied, and the mission if it is of `kind` (else m is null).
function clearedPanel(id, state, kind) {
  const svg = document.getElementById(id);
  svg.replaceChildren();
  const m = state.mission;
  return { svg, m: m && m.kind === kind ? m : null };
}

function drawMap(state, t) {
  const { svg, m } = clearedPanel('map', state, 'area');
  if (!m) return;
  const side = m.side, n = 1 << m.depth, cell = side / n;
  const pad = side * 0.04;
  svg.setAttribute('viewBox', `${-pad} ${-pad} ${side * 1.4 + 2 * pad} ${side + 2 * pad}`);
  // Field y grows upwards; SVG y grows downwards.
  const world = el('g', { transform: `translate(0 ${side}) scale(1 -1)` }, svg);
  el('rect', { x: 0, y: 0, width: side, height: side, fill: '#fafafa', stroke: '#333', 'stroke-width': side / 400 }, world);
  const blocks = el('g', { id: 'blocks' }, world);
  const span = Math.max(t, 1e-9);
  for (const [col, row, bt] of state.blocks) {
    if (bt > t) continue;
    el('rect', { x: col * cell, y: row * cell, width: cell, height: cell, fill: shade(Math.min(bt / span, 1)),
                 class: 'block' }, blocks);
  }
  // The coarser levels' grid: thicker lines for coarser levels.
  const grid = el('g', { stroke: '#555', fill: 'none' }, world);
  for (let level = 1; level <= m.depth; ++level) {
    const k = 1 << level, w = side / 1000 * (m.depth - level + 1), step = side / k;
    for (let i = 1; i < k; ++i) {
      if (level > 1 && i % 2 === 0) continue;  // drawn by a coarser level
      el('line', { x1: i * step, y1: 0, x2: i * step, y2: side, 'stroke-width': w, 'stroke-opacity': 0.5 }, grid);
      el('line', { x1: 0, y1: i * step, x2: side, y2: i * step, 'stroke-width': w, 'stroke-opacity': 0.5 }, grid);
    }
  }
  const where = {};
  for (const a of m.agents) {
    if (a.display) where[a.id] = a.display;
    const live = state.agents[a.id];
    if (live && live.segment) where[a.id] = positionAt(live.segment, t);
  }
  // GN communication range.
  const ranges = {};
  for (const l of m.links) if (l.range !== null) ranges[l.b] = l.range;
  for (const a of m.agents) {
    if (a.role === 'gn' && where[a.id] && ranges[a.id]) {
      el('circle', { cx: where[a.id][0], cy: where[a.id][1], r: ranges[a.id], fill: '#1971c2', 'fill-opacity': 0.06,
                     stroke: '#1971c2', 'stroke-dasharray': `${side / 100} ${side / 100}`, 'stroke-width': side / 500,
                     class: 'gn-range' }, world);
    }
  }
  // Tracks: the recent segment starts, then where the agent is now.
  for (const [id, a] of Object.entries(state.agents)) {
    const pts = a.track.filter(p => p[0] <= t).map(p => `${p[1]},${p[2]}`);
    if (where[id]) pts.push(`${where[id][0]},${where[id][1]}`);
    if (pts.length > 1) {
      el('polyline', { points: pts.join(' '), fill: 'none', stroke: ROLE_COLOUR[a.role] || '#888',
                       'stroke-width': side / 400, 'stroke-opacity': 0.6, class: 'track' }, world);
    }
  }
  // Links up (solid) or down (dashed red); unknown ones are not drawn. An up
  // link with measured packet loss is coloured from green (none) to red
  // (half or more lost) and drawn thinner the more it loses.
  for (const l of m.links) {
    const key = l.a + '|' + l.b;
    const s = state.links[key];
    if (!s || s.t > t || !where[l.a] || !where[l.b]) continue;
    const q = state.link_quality[key];
    const loss = q && q.t <= t ? q.packet_loss : null;
    const attrs = { x1: where[l.a][0], y1: where[l.a][1], x2: where[l.b][0], y2: where[l.b][1],
                    stroke: s.up ? lossColour(loss) : '#c92a2a',
                    'stroke-width': s.up ? side / 250 * (loss === null || loss === undefined ? 1 : 1 - Math.min(loss, 0.6)) : side / 500,
                    'stroke-dasharray': s.up ? 'none' : `${side / 80} ${side / 120}`,
                    class: 'link ' + (s.up ? 'up' : 'down'), 'data-link': key };
    if (loss !== null && loss !== undefined) attrs['data-loss'] = String(loss);
    el('line', attrs, world);
  }
  for (const a of m.agents) {
    const p = where[a.id];
    const g = el('g', { class: 'agent', 'data-agent': a.id, 'data-role': a.role }, world);
    if (!p) continue;
    g.setAttribute('transform', `translate(${p[0]} ${p[1]})`);
    el('circle', { r: side / 80, fill: ROLE_COLOUR[a.role] || '#888', stroke: '#fff', 'stroke-width': side / 600 }, g);
    const label = el('text', { x: side / 60, y: -side / 60, transform: 'scale(1 -1)', 'font-size': side / 32 }, g);
    label.textContent = a.id;
  }
}

// Scatter mission: the candidate grid, each drone's home, where it is and the
// target it flies to, and per recorded drop its target, its true landing
// (numbered by sensor) and the line between them.
function drawScatterMap(state, t) {
  const { svg, m } = clearedPanel('scatter-map', state, 'scatter');
  if (!m) return;
  const pts = m.candidates.concat(m.agents.filter(a => a.home).map(a => a.home));
  const xs = pts.map(p => p[0]), ys = pts.map(p => p[1]);
  const pad = Math.max(m.spacing, 0.5);
  const x0 = Math.min(...xs) - pad, x1 = Math.max(...xs) + pad, y0 = Math.min(...ys) - pad, y1 = Math.max(...ys) + pad;
  const size = Math.max(x1 - x0, y1 - y0);
  svg.setAttribute('viewBox', `${x0} ${-y1} ${x1 - x0} ${y1 - y0}`);
  const world = el('g', { transform: 'scale(1 -1)' }, svg);  // field y grows upwards
  const r = size / 90, stroke = size / 500;
  const label = (g, x, y, s, cls) => {
    // Inline style: the page's `.agent text` rule is sized for the area map.
    const e = el('text', { x, y: -y, transform: 'scale(1 -1)', style: `font-size: ${size / 36}px`, class: cls || '' }, g);
    e.textContent = s;
  };
  for (const c of m.candidates) el('circle', { cx: c[0], cy: c[1], r: r * 0.6, fill: '#adb5bd', class: 'candidate' }, world);
  for (const a of m.agents) {
    if (!a.home) continue;
    el('rect', { x: a.home[0] - r, y: a.home[1] - r, width: 2 * r, height: 2 * r, fill: 'none', stroke: '#1971c2',
                 'stroke-width': stroke, class: 'home' }, world);
  }
  const drops = state.drops.filter(d => d.t <= t);
  for (const d of drops) {
    el('line', { x1: d.target[0], y1: d.target[1], x2: d.landed[0], y2: d.landed[1], stroke: '#868e96',
                 'stroke-width': stroke, 'stroke-dasharray': `${size / 150} ${size / 200}` }, world);
    const k = r * 0.9;
    el('path', { d: `M ${d.target[0] - k} ${d.target[1] - k} L ${d.target[0] + k} ${d.target[1] + k} ` +
                    `M ${d.target[0] - k} ${d.target[1] + k} L ${d.target[0] + k} ${d.target[1] - k}`,
                 stroke: '#c92a2a', 'stroke-width': stroke * 2, class: 'target' }, world);
    const g = el('g', { class: 'landing', 'data-sensor': String(d.sensor) }, world);
    el('circle', { cx: d.landed[0], cy: d.landed[1], r, fill: '#e8590c', stroke: '#fff', 'stroke-width': stroke }, g);
    label(g, d.landed[0] + r, d.landed[1] + r, String(d.sensor + 1));
  }
  for (const a of m.agents) {
    if (a.role !== 'uav') continue;
    const live = state.agents[a.id];
    const p = live && live.segment ? positionAt(live.segment, t) : a.home;
    if (live && live.activity === 'to target' && live.segment && t < (live.segment.t1 ?? Infinity)) {
      const to = live.segment.to;
      el('circle', { cx: to[0], cy: to[1], r: r * 1.8, fill: 'none', stroke: '#c92a2a', 'stroke-width': stroke,
                     class: 'current-target' }, world);
    }
    if (live) {
      const tr = live.track.filter(q => q[0] <= t).map(q => `${q[1]},${q[2]}`);
      if (p) tr.push(`${p[0]},${p[1]}`);
      if (tr.length > 1) {
        el('polyline', { points: tr.join(' '), fill: 'none', stroke: ROLE_COLOUR.uav, 'stroke-width': stroke,
                         'stroke-opacity': 0.4, class: 'track' }, world);
      }
    }
    if (!p) continue;
    const g = el('g', { class: 'agent', 'data-agent': a.id, 'data-role': a.role,
                        transform: `translate(${p[0]} ${p[1]})` }, world);
    el('path', { d: `M 0 ${1.6 * r} L ${1.4 * r} ${-r} L ${-1.4 * r} ${-r} Z`, fill: ROLE_COLOUR.uav, stroke: '#fff',
                 'stroke-width': stroke }, g);
    label(g, 1.6 * r, 1.6 * r, a.id);
  }
}

// Cumulative delta against the number of sensors recorded.
function drawDeltaChart(state, t) {
  const { svg, m } = clearedPanel('delta-chart', state, 'scatter');
  if (!m) return;
  const W = 400, H = 180, L = 36, B = 18;
  svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
  const drops = state.drops.filter(d => d.t <= t);
  const all = state.drops.map(d => d.cumulative_delta);
  const ymax = Math.max(1e-9, ...all);
  const n = Math.max(m.sensors, 1);
  const x = i => L + (W - L - 8) * i / n, y = v => (H - B) - (H - B - 8) * v / ymax;
  el('line', { x1: L, y1: y(0), x2: W - 5, y2: y(0), stroke: '#999' }, svg);
  el('line', { x1: L, y1: y(0), x2: L, y2: 5, stroke: '#999' }, svg);
  const lab = (x0, y0, s) => { const e = el('text', { x: x0, y: y0, 'font-size': 10 }, svg); e.textContent = s; };
  lab(2, y(0) + 4, '0'); lab(2, y(ymax) + 4, ymax.toPrecision(3));
  lab(W - 70, H - 4, `${n} sensors`);
  if (drops.length === 0) return;
  let d = `M ${x(0)} ${y(0)}`;
  drops.forEach((q, i) => { d += ` L ${x(i + 1)} ${y(q.cumulative_delta)}`; });
  el('path', { d, fill: 'none', stroke: '#111', 'stroke-width': 2, class: 'delta-line' }, svg);
  drops.forEach((q, i) => el('circle', { cx: x(i + 1), cy: y(q.cumulative_delta), r: 2.5, fill: '#e8590c' }, svg));
}

function drawScatterNumbers(state, t) {
  const m = state.mission;
  if (!m || m.kind !== 'scatter') return;
  const drops = state.drops.filter(d => d.t <= t);
  const last = drops[drops.length - 1];
  const cum = last ? last.cumulative_delta : 0;
  const c = text('scatter-delta', cum.toFixed(4)); c.dataset.value = String(cum);
  const n = text('scatter-drops', String(drops.length)); n.dataset.value = String(drops.length);
  text('scatter-planned', String(m.sensors));
  text('scatter-method', m.method);
  const table = document.getElementById('drop-table');
  table.replaceChildren();
  const head = document.createElement('tr');
  for (const h of ['sensor', 'drone', 'target', 'landed', 'δ', 'Σδ']) {
    const th = document.createElement('th'); th.textContent = h; head.appendChild(th);
  }
  table.appendChild(head);
  const xy = p => `(${p[0].toFixed(2)}, ${p[1].toFixed(2)})`;
  for (const d of drops) {
    const tr = document.createElement('tr');
    tr.className = 'drop-row';
    tr.dataset.sensor = String(d.sensor);
    tr.dataset.landedX = String(d.landed[0]); tr.dataset.landedY = String(d.landed[1]);
    tr.dataset.delta = String(d.delta); tr.dataset.cumulative = String(d.cumulative_delta);
    for (const v of [String(d.sensor + 1), d.drone, `#${d.target_index} ${xy(d.target)}`, xy(d.landed),
                     d.delta.toFixed(4), d.cumulative_delta.toFixed(4)]) {
      const td = document.createElement('td'); td.textContent = v; tr.appendChild(td);
    }
    table.appendChild(tr);
  }
}

// Ropeway mission, in plan view: the monitoring points coloured by C_u
// against their quota, the ropes between merged points, each camera where it
// is now (its rope drawn red and the camera crossed once it is declared dead).
function quotaShare(c, quota, tolerance) {
  if (c >= quota - tolerance) return 1;
  return quota > 0 ? Math.max(0, Math.min(1, c / quota)) : 1;
}
function shareColour(f) { return `hsl(${Math.round(120 * f)}, 75%, ${f >= 1 ? 38 : 48}%)`; }

function lostBy(state, t) {
  const dead = {};
  for (const l of state.lost) if (l.t <= t) dead[l.camera] = l.t;
  return dead;
}

function drawRopewayMap(state, t) {
  const { svg, m } = clearedPanel('ropeway-map', state, 'ropeway');
  if (!m) return;
  const pts = m.points.concat(m.merged);
  const xs = pts.map(p => p[0]), ys = pts.map(p => p[1]);
  const w0 = Math.max(...xs) - Math.min(...xs), h0 = Math.max(...ys) - Math.min(...ys);
  // Room for the cameras' sensing circles around the outermost merged points.
  const size = Math.max(w0, h0, 1), pad = Math.max(size * 0.06, m.range || 0);
  const x0 = Math.min(...xs) - pad, x1 = Math.max(...xs) + pad, y0 = Math.min(...ys) - pad, y1 = Math.max(...ys) + pad;
  svg.setAttribute('viewBox', `${x0} ${-y1} ${x1 - x0} ${y1 - y0}`);
  const world = el('g', { transform: 'scale(1 -1)' }, svg);  // field y grows upwards
  const r = size / 110, stroke = size / 600;
  const dead = lostBy(state, t);
  const fs = size / 40;
  const label = (g, x, y, s) => {
    const e = el('text', { x, y: -y, transform: 'scale(1 -1)', style: `font-size: ${fs}px` }, g);
    e.textContent = s;
  };
  // Cameras on neighbouring ropes often pass close by: each label goes on the
  // first side of its camera where it covers no label placed before it.
  const placed = [];
  const labelSide = (p, s) => {
    const w = s.length * 0.6 * fs;
    const sides = [[1.8 * r, 1.2 * r], [1.8 * r, -1.2 * r - fs], [-1.8 * r - w, 1.2 * r], [-1.8 * r - w, -1.2 * r - fs]];
    const free = ([x, y]) => placed.every(b => p[0] + x + w <= b[0] || b[2] <= p[0] + x ||
                                               p[1] + y + fs <= b[1] || b[3] <= p[1] + y);
    const [x, y] = sides.find(free) || sides[0];
    placed.push([p[0] + x, p[1] + y, p[0] + x + w, p[1] + y + fs]);
    return [x, y];
  };
  for (const rope of m.ropes) {
    const a = m.merged[rope.a], b = m.merged[rope.b], gone = rope.camera in dead;
    el('line', { x1: a[0], y1: a[1], x2: b[0], y2: b[1], stroke: gone ? '#c92a2a' : '#868e96',
                 'stroke-width': stroke * 2, 'stroke-dasharray': gone ? `${size / 80} ${size / 120}` : 'none',
                 class: 'rope' + (gone ? ' dead' : ''), 'data-camera': rope.camera }, world);
  }
  for (const q of m.merged) {
    el('rect', { x: q[0] - r * 0.8, y: q[1] - r * 0.8, width: 1.6 * r, height: 1.6 * r, fill: 'none', stroke: '#495057',
                 'stroke-width': stroke, class: 'merged' }, world);
  }
  const c = state.point_coverage ? state.point_coverage.c : null;
  m.points.forEach((p, u) => {
    const quota = m.quotas[u], cu = c ? c[u] : 0;
    const f = c ? quotaShare(cu, quota, m.quota_tolerance || 0) : 0;
    const e = el('circle', { cx: p[0], cy: p[1], r, fill: c ? shareColour(f) : '#ced4da', stroke: '#fff',
                             'stroke-width': stroke, class: 'point' + (f >= 1 ? ' achieved' : ''),
                             'data-point': String(u), 'data-coverage': String(cu), 'data-quota': String(quota) }, world);
    const tip = el('title', {}, e); tip.textContent = `point ${u}: C_u ${cu.toFixed(3)}, quota ${quota}`;
  });
  for (const a of m.agents) {
    if (a.role !== 'rope_camera') continue;
    const live = state.agents[a.id];
    const p = live && live.segment ? positionAt(live.segment, t) : null;
    const gone = a.id in dead;
    const g = el('g', { class: 'agent camera' + (gone ? ' dead' : ''), 'data-agent': a.id, 'data-role': a.role }, world);
    if (!p) continue;
    g.setAttribute('transform', `translate(${p[0]} ${p[1]})`);
    if (!gone) {
      el('circle', { r: m.range, fill: '#1971c2', 'fill-opacity': 0.05, stroke: '#1971c2', 'stroke-opacity': 0.25,
                     'stroke-width': stroke, class: 'camera-range' }, g);
    }
    el('path', { d: `M 0 ${1.6 * r} L ${1.4 * r} ${-r} L ${-1.4 * r} ${-r} Z`, fill: gone ? '#868e96' : '#1971c2',
                 stroke: '#fff', 'stroke-width': stroke }, g);
    if (gone) {
      const k = 2 * r;
      el('path', { d: `M ${-k} ${-k} L ${k} ${k} M ${-k} ${k} L ${k} ${-k}`, stroke: '#c92a2a', 'stroke-width': stroke * 4,
                   class: 'dead-mark' }, g);
    }
    const name = a.id + (gone ? ' (dead)' : '');
    const [lx, ly] = labelSide(p, name);
    label(g, lx, ly, name);
  }
}

const H_COLOUR = ['#111', '#2b8a3e', '#1971c2', '#e8590c', '#c92a2a'];

// H1..H5 against sim time; a dotted line where a camera was declared dead.
function drawHChart(state, t) {
  const { svg, m } = clearedPanel('h-chart', state, 'ropeway');
  if (!m) return;
  const W = 400, H = 180, L = 30, B = 18;
  svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
  const rows = state.coverage_history.filter(r => r[0] <= t);
  const tmax = Math.max(t, 1);
  const ymax = Math.max(1, ...rows.flatMap(r => r.slice(1)));
  const x = v => L + (W - L - 5) * v / tmax, y = v => (H - B) - (H - B - 5) * v / ymax;
  el('line', { x1: L, y1: y(0), x2: W - 5, y2: y(0), stroke: '#999' }, svg);
  el('line', { x1: L, y1: y(0), x2: L, y2: y(ymax), stroke: '#999' }, svg);
  const lab = (x0, y0, s, colour) => {
    const e = el('text', { x: x0, y: y0, 'font-size': 10, fill: colour || '#222' }, svg); e.textContent = s;
  };
  lab(2, y(0) + 4, '0'); lab(2, y(ymax) + 4, ymax.toFixed(1));
  lab(W - 60, H - 4, `${tmax.toFixed(0)} s`);
  for (let i = 0; i < 5; ++i) lab(L + 8 + i * 34, H - 4, `H${i + 1}`, H_COLOUR[i]);  // below the axis
  for (const l of state.lost) {
    if (l.t > t) continue;
    el('line', { x1: x(l.t), y1: y(0), x2: x(l.t), y2: y(ymax), stroke: '#c92a2a', 'stroke-dasharray': '2 3',
                 class: 'loss-line' }, svg);
  }
  if (rows.length === 0) return;
  for (let s = 5; s >= 1; --s) {
    let d = `M ${x(rows[0][0])} ${y(rows[0][s])}`;
    for (const r of rows) d += ` H ${x(r[0])} V ${y(r[s])}`;
    d += ` H ${x(t)}`;
    el('path', { d, fill: 'none', stroke: H_COLOUR[s - 1], 'stroke-width': s === 1 ? 2 : 1.2, class: `h-line h${s}` }, svg);
  }
}

function drawRopewayNumbers(state, t) {
  const m = state.mission;
  if (!m || m.kind !== 'ropeway') return;
  const row = state.coverage_history.filter(r => r[0] <= t).pop();
  for (let i = 1; i <= 5; ++i) {
    const v = row ? row[i] : 0;
    const e = text(`ropeway-h${i}`, v.toFixed(4)); e.dataset.value = String(v);
  }
  // Replay folds only the events up to t, so what is folded is what held at t.
  const c = state.point_coverage ? state.point_coverage.c : [];
  const achieved = c.filter((cu, u) => cu >= m.quotas[u] - (m.quota_tolerance || 0)).length;
  const a = text('ropeway-achieved', String(achieved)); a.dataset.value = String(achieved);
  text('ropeway-points', String(m.points.length));
  const obs = state.coverage ? state.coverage.observations : 0;
  const o = text('ropeway-observations', String(obs)); o.dataset.value = String(obs);
  const dead = Object.entries(lostBy(state, t));
  const l = text('ropeway-lost', dead.length ? dead.map(([cam, lt]) => `${cam} at ${lt.toFixed(1)} s`).join(', ') : 'none');
  l.dataset.value = String(dead.length);
}

function drawChart(state, t) {
  const svg = document.getElementById('chart');
  svg.replaceChildren();
  const W = 400, H = 180, L = 30, B = 18;
  svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
  const rows = state.mscr_history.filter(r => r[0] <= t);
  const tmax = Math.max(t, 1);
  const x = v => L + (W - L - 5) * v / tmax, y = v => (H - B) - (H - B - 5) * v;
  el('line', { x1: L, y1: y(0), x2: W - 5, y2: y(0), stroke: '#999' }, svg);
  el('line', { x1: L, y1: y(0), x2: L, y2: y(1), stroke: '#999' }, svg);
  for (const v of [0, 0.5, 1]) {
    const lab = el('text', { x: 2, y: y(v) + 4, 'font-size': 10 }, svg); lab.textContent = v.toFixed(1);
  }
  const lab = el('text', { x: W - 60, y: H - 4, 'font-size': 10 }, svg); lab.textContent = `${tmax.toFixed(0)} s`;
  if (rows.length === 0) return;
  const series = rows[0].length - 1;
  for (let s = series; s >= 1; --s) {
    // Steps: a value holds until the next row.
    let d = `M ${x(0)} ${y(0)}`;
    for (const r of rows) d += ` H ${x(r[0])} V ${y(r[s])}`;
    d += ` H ${x(t)}`;
    el('path', { d, fill: 'none', stroke: s === 1 ? '#111' : `hsl(${(s - 2) * 70}, 60%, 50%)`,
                 'stroke-width': s === 1 ? 2 : 1, class: s === 1 ? 'mscr-line' : 'ratio-line' }, svg);
  }
}

function drawNumbers(state, t) {
  const m = state.mscr_history.filter(r => r[0] <= t).pop();
  const mscr = m ? m[1] : 0;
  const e = text('mscr-value', mscr.toFixed(4)); e.dataset.value = String(mscr);
  document.getElementById('ratios').textContent = m ? m.slice(2).map((r, i) => `r${i + 1} ${r.toFixed(3)}`).join('  ') : '';
  const sum = totals(state.counters);
  const put = (id, v) => { const c = text(id, String(v)); c.dataset.value = String(v); };
  put('counter-generated', sum.generated);
  put('counter-delivered', sum.delivered);
  put('counter-duplicates', sum.duplicates_dropped);
  put('counter-retransmissions', sum.retransmissions);
  put('counter-rejected', sum.rejected);
  // Per reason (forged_ack, unknown_sender, ...): what the agents turned away.
  const reasons = Object.entries(sum.reasons).sort().map(([r, n]) => `${r} ${n}`).join(', ');
  const why = text('counter-rejections', reasons);
  if (why) why.dataset.value = JSON.stringify(sum.reasons);
  const table = document.getElementById('buffered');
  table.replaceChildren();
  const ids = state.mission ? state.mission.agents.map(a => a.id) : Object.keys(state.counters);
  for (const id of ids) {
    const c = state.counters[id];
    const tr = document.createElement('tr');
    const th = document.createElement('th'); th.textContent = id;
    const td = document.createElement('td'); td.textContent = c ? String(c.held) : '–';
    td.dataset.agent = id;
    tr.append(th, td); table.appendChild(tr);
  }
  text('sim-time', t.toFixed(1));
  text('mission-name', state.mission ? state.mission.name : '');
}

// Green for no loss, through yellow, to red at 50 % loss or more; grey: not measured.
function lossColour(loss) {
  if (loss === null || loss === undefined) return '#2b8a3e';
  const f = Math.min(loss / 0.5, 1);
  return `hsl(${Math.round(130 * (1 - f))}, 70%, 38%)`;
}

const fmt = (v, digits) => v === null || v === undefined ? '–' : Number(v).toFixed(digits);
let selectedLink = null;  // the link whose loss and delay the chart shows (default: the lossiest)

// Each link's measured figures, one row per link (data-* carry the numbers for tests).
function drawLinkTable(state, t) {
  const table = document.getElementById('link-table');
  table.replaceChildren();
  const m = state.mission;
  if (!m || m.kind !== 'area') return;
  const head = document.createElement('tr');
  for (const h of ['link', 'packets sent', 'dropped', 'loss', 'bundles sent', 'retrans.', 'dup.', 'held', 'peak', 'delay p50', 'p95']) {
    const th = document.createElement('th'); th.textContent = h; head.appendChild(th);
  }
  table.appendChild(head);
  for (const l of m.links) {
    const key = l.a + '|' + l.b;
    const q = state.link_quality[key];
    const tr = document.createElement('tr');
    tr.className = 'link-row' + (key === chartLink(state) ? ' selected' : '');
    tr.dataset.link = key;
    const cells = [`${l.a}→${l.b}`];
    if (q) {
      for (const k of ['packets_sent', 'packets_dropped', 'packet_loss', 'bundles_sent', 'retransmissions', 'duplicates',
                       'held', 'peak_held', 'delay_p50', 'delay_p95']) {
        tr.dataset[k.replace(/_(.)/g, (_, c) => c.toUpperCase())] = q[k] === null || q[k] === undefined ? '' : String(q[k]);
      }
      cells.push(fmt(q.packets_sent, 0), fmt(q.packets_dropped, 0),
                 q.packet_loss === null || q.packet_loss === undefined ? '–' : (100 * q.packet_loss).toFixed(1) + ' %',
                 String(q.bundles_sent), String(q.retransmissions), String(q.duplicates), String(q.held),
                 String(q.peak_held), fmt(q.delay_p50, 1), fmt(q.delay_p95, 1));
    }
    for (const c of cells) { const td = document.createElement('td'); td.textContent = c; tr.appendChild(td); }
    tr.addEventListener('click', () => { selectedLink = key; redraw(); });
    table.appendChild(tr);
  }
}

function chartLink(state) {
  if (selectedLink && state.link_quality_history[selectedLink]) return selectedLink;
  let best = null, worst = -1;
  for (const [key, q] of Object.entries(state.link_quality)) {
    const loss = q.packet_loss ?? 0;
    if (best === null || loss > worst) { best = key; worst = loss; }
  }
  return best;
}

// The chosen link's packet loss (red, 0..1 on the left) and bundle delay p50/p95 (blue, right) against sim time.
function drawLinkChart(state, t) {
  const svg = document.getElementById('link-chart');
  svg.replaceChildren();
  const key = chartLink(state);
  const W = 400, H = 140, L = 30, R = 40, B = 18;
  svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
  text('link-chart-name', key ? key.replace('|', '→') : 'no link measured yet');
  if (!key) return;
  const rows = (state.link_quality_history[key] || []).filter(r => r[0] <= t);
  const tmax = Math.max(t, 1);
  const dmax = Math.max(1e-9, ...rows.map(r => r[3] ?? 0));
  const x = v => L + (W - L - R) * v / tmax, yl = v => (H - B) - (H - B - 5) * v, yd = v => (H - B) - (H - B - 5) * v / dmax;
  el('line', { x1: L, y1: yl(0), x2: W - R, y2: yl(0), stroke: '#999' }, svg);
  const lab = (x0, y0, s, c) => { const e = el('text', { x: x0, y: y0, 'font-size': 10, fill: c || '#333' }, svg); e.textContent = s; };
  lab(2, yl(1) + 8, '100%', '#c92a2a'); lab(2, yl(0), '0', '#c92a2a');
  lab(W - R + 2, yd(dmax) + 8, `${dmax.toFixed(0)} s`, '#1971c2');
  lab(W - R - 30, H - 4, `${tmax.toFixed(0)} s`);
  const line = (col, y, stroke, cls, dash) => {
    const pts = rows.filter(r => r[col] !== null && r[col] !== undefined).map(r => `${x(r[0])},${y(r[col])}`);
    if (pts.length > 0) {
      el('polyline', { points: pts.join(' '), fill: 'none', stroke, 'stroke-width': 1.5, class: cls,
                       'stroke-dasharray': dash || 'none' }, svg);
    }
  };
  line(1, yl, '#c92a2a', 'loss-line');
  line(2, yd, '#1971c2', 'delay-p50-line', '4 3');
  line(3, yd, '#1971c2', 'delay-p95-line');
}

let state = emptyState('live');
let dirty = false;
function viewTime() { return replay ? replay.t : state.t; }
function render() {
  dirty = false;
  const t = viewTime();
  document.body.dataset.mission = state.mission ? state.mission.kind : '';
  drawMap(state, t);
  drawChart(state, t);
  drawNumbers(state, t);
  drawLinkTable(state, t);
  drawLinkChart(state, t);
  drawScatterMap(state, t);
  drawDeltaChart(state, t);
  drawScatterNumbers(state, t);
  drawRopewayMap(state, t);
  drawHChart(state, t);
  drawRopewayNumbers(state, t);
}
function redraw() { if (!dirty) { dirty = true; requestAnimationFrame(render); } }

function setStatus(cls, label) {
  const s = document.getElementById('status');
  s.className = 'status ' + cls; s.textContent = label;
  document.body.dataset.status = cls;
}

// Live: a snapshot, then events; EventSource reconnects on its own and the
// server starts every connection with a fresh snapshot.
function live() {
  const source = new EventSource('events');
  source.addEventListener('snapshot', e => {
    state = JSON.parse(e.data);
    setStatus(state.finished ? 'over' : 'live', state.finished ? 'mission over' : 'live');
    redraw();
  });
  source.onmessage = e => {
    const ev = JSON.parse(e.data);
    if (ev.seq <= state.seq) return;  // already in the snapshot
    applyEvent(state, ev);
    // How many events arrived after the snapshot: tests tell a live stream from a late snapshot.
    document.body.dataset.streamed = String(Number(document.body.dataset.streamed || 0) + 1);
    if (state.finished) setStatus('over', 'mission over');
    redraw();
  };
  source.onerror = () => {
    // The ground station is gone (mission over) or restarting: keep what we
    // have on screen; EventSource retries.
    setStatus(state.finished ? 'over' : 'lost', state.finished ? 'mission over (station closed)' : 'reconnecting');
  };
}

// Replay: the recorded events, sorted by time; the slider folds a prefix.
let replay = null;
async function startReplay() {
  const events = await (await fetch('api/events')).json();
  events.sort((a, b) => a.t - b.t || a.seq - b.seq);
  const end = events.length ? events[events.length - 1].t : 0;
  replay = { events, applied: 0, t: end, playing: false };
  setStatus('replay', 'replay');
  document.getElementById('replay').hidden = false;
  const slider = document.getElementById('slider');
  slider.max = String(end); slider.value = String(end);
  const seek = t => {
    if (t < replay.t || replay.applied === 0) { state = emptyState('replay'); replay.applied = 0; }
    replay.t = t;
    while (replay.applied < events.length && events[replay.applied].t <= t) applyEvent(state, events[replay.applied++]);
    slider.value = String(t);
    redraw();
  };
  slider.addEventListener('input', () => seek(Number(slider.value)));
  const button = document.getElementById('play');
  let last = 0;
  const tick = now => {
    if (!replay.playing) return;
    const speed = Number(document.getElementById('speed').value);
    const next = Math.min(end, replay.t + (last ? (now - last) / 1000 * speed : 0));
    last = now;
    seek(next);
    if (next >= end) { replay.playing = false; button.textContent = 'play'; return; }
    requestAnimationFrame(tick);
  };
  button.addEventListener('click', () => {
    replay.playing = !replay.playing;
    button.textContent = replay.playing ? 'pause' : 'play';
    if (replay.playing) { if (replay.t >= end) seek(0); last = 0; requestAnimationFrame(tick); }
  });
  state = emptyState('replay');
  seek(end);
}

fetch('api/state').then(r => r.json()).then(s => {
  if (s.mode === 'replay') startReplay(); else live();
}).catch(() => live());
