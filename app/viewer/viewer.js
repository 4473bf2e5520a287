// SPDX-License-Identifier: BSD-3-Clause
// redplan plan viewer (docs/viewer.md): draws the map, the timeline, the requirement table and the
// cost breakdown from the JSON document `redplan view` embeds (cp/plan/plan_view.hpp), links them by
// hover/click highlighting and moves everyone with the time slider. Plain DOM and SVG, no library.
//
// Counted by the tests and usable by a user's script: data-route="AGENT" on each drawn route (a
// mobile agent that moves), data-row="AGENT" on each timeline row, data-requirement="ID" on each
// requirement table row. Other elements carry data-agent / data-leg / data-req / data-loc for the
// highlighting. <html data-viewer-ready="true"> once drawn; data-viewer-error="..." on a script error.
(function () {
  'use strict';
  const root = document.documentElement;
  window.addEventListener('error', (e) => { root.dataset.viewerError = String(e.message || e); });

  const doc = JSON.parse(document.getElementById('plan-data').textContent);
  // The namespace of the inline <svg> elements, as the HTML parser set it.
  const SVG_NS = document.getElementById('map').namespaceURI;

  // ---- small DOM helpers ----------------------------------------------------------------------
  function svg(tag, attrs, parent) {
    const e = document.createElementNS(SVG_NS, tag);
    for (const k in attrs) if (attrs[k] !== undefined && attrs[k] !== null) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function html(tag, attrs, parent, text) {
    const e = document.createElement(tag);
    for (const k in attrs) if (attrs[k] !== undefined && attrs[k] !== null) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }
  function svgText(parent, x, y, text, cls, anchor) {
    const t = svg('text', { x: x, y: y, class: cls, 'text-anchor': anchor || 'start' }, parent);
    t.textContent = text;
    return t;
  }
  function num(x, digits) {
    if (x === null || x === undefined || Number.isNaN(x)) return '–';
    return Number(x).toLocaleString('en-US', { maximumFractionDigits: digits === undefined ? 4 : digits });
  }
  function clock(s) {
    if (s === null || s === undefined) return 'end';
    const sign = s < 0 ? '-' : '';
    s = Math.abs(Math.round(s));
    const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), sec = s % 60;
    return sign + h + ':' + String(m).padStart(2, '0') + ':' + String(sec).padStart(2, '0');
  }

  // ---- the model ------------------------------------------------------------------------------
  const mission = doc.mission, plan = doc.plan, verification = doc.verification;
  const agents = doc.agents.slice();
  const typeOrder = new Map(mission.types.map((t, i) => [t.name, i]));
  agents.sort((a, b) => (b.mobile - a.mobile) || ((typeOrder.get(a.type) ?? 99) - (typeOrder.get(b.type) ?? 99)) ||
    a.name.localeCompare(b.name, 'en', { numeric: true }));
  const agentByName = new Map(agents.map((a) => [a.name, a]));
  const times = new Map(plan.times.map((t) => [t.timepoint, t.time]));
  const legs = plan.legs.map((l, i) => Object.assign({ index: i, members: l.carriers.concat(l.carried) }, l));
  const requirements = doc.requirements;
  const locations = mission.locations;
  const locByName = new Map(locations.map((l) => [l.name, l]));

  let horizon = verification.score.horizon_s || 0;
  for (const a of agents) for (const s of a.stays) horizon = Math.max(horizon, s.arrival, s.departure || 0);
  for (const t of plan.times) horizon = Math.max(horizon, t.time);
  if (!(horizon > 0)) horizon = 1;

  // Colours: mobile agents get saturated hues, immobile ones muted hues, locations pastel ones.
  const GOLDEN = 137.508;
  let mobileIndex = 0, immobileIndex = 0;
  for (const a of agents) {
    if (a.mobile) a.color = 'hsl(' + Math.round((mobileIndex++ * GOLDEN + 210) % 360) + ', 68%, 42%)';
    else a.color = 'hsl(' + Math.round((immobileIndex++ * GOLDEN + 30) % 360) + ', 30%, 52%)';
  }
  const locColor = new Map(locations.map((l, i) => [l.name, 'hsl(' + Math.round((i * GOLDEN + 95) % 360) + ', 55%, 84%)']));

  // Each agent's movements: stay k -> k+1 and the plan leg that lists it (null if none does).
  for (const a of agents) {
    a.moves = [];
    for (let k = 0; k + 1 < a.stays.length; ++k) {
      const s = a.stays[k], n = a.stays[k + 1];
      const dep = s.departure === null ? s.arrival : s.departure;
      let leg = null;
      for (const l of legs) {
        if (l.from === s.location && l.to === n.location && l.members.includes(a.name) &&
            Math.abs(l.departure - dep) < 1e-6 && Math.abs(l.arrival - n.arrival) < 1e-6) { leg = l; break; }
      }
      a.moves.push({ from: s.location, to: n.location, departure: dep, arrival: n.arrival, leg: leg,
        carried: leg ? leg.carried.includes(a.name) : !a.mobile });
    }
  }
  const requirementsOf = new Map(agents.map((a) => [a.name, []]));
  for (const r of requirements) for (const n of r.agents) if (requirementsOf.has(n)) requirementsOf.get(n).push(r);

  // Violations: which elements each one names (cp/plan/plan_view.cpp extracts them).
  const bad = { agents: new Set(), reqs: new Set(), legs: new Set(), locs: new Set(), tps: new Set() };
  const violationsOfReq = new Map();
  for (const v of verification.violations) {
    v.agents.forEach((x) => bad.agents.add(x));
    v.requirements.forEach((x) => {
      bad.reqs.add(String(x));
      if (!violationsOfReq.has(String(x))) violationsOfReq.set(String(x), []);
      violationsOfReq.get(String(x)).push(v);
    });
    v.legs.forEach((x) => bad.legs.add(String(x)));
    v.locations.forEach((x) => bad.locs.add(x));
    v.timepoints.forEach((x) => bad.tps.add(x));
  }

  // ---- tooltip --------------------------------------------------------------------------------
  const tooltip = document.getElementById('tooltip');
  function tip(element, textFn) {
    element.addEventListener('mousemove', (e) => {
      tooltip.textContent = textFn();
      tooltip.hidden = false;
      const x = Math.min(e.clientX + 14, window.innerWidth - tooltip.offsetWidth - 8);
      tooltip.style.left = x + 'px';
      tooltip.style.top = (e.clientY + 14) + 'px';
    });
    element.addEventListener('mouseleave', () => { tooltip.hidden = true; });
  }
  function agentTip(a) {
    const rs = requirementsOf.get(a.name) || [];
    return a.name + ' (' + a.type + (a.mobile ? ', mobile' : ', immobile') + ')\n' +
      a.stays.map((s) => s.location + ' ' + clock(s.arrival) + '–' + clock(s.departure)).join('\n') +
      (rs.length ? '\nserves ' + rs.map((r) => 'r' + r.id).join(', ') : '');
  }
  function legTip(l) {
    return 'leg ' + l.from + ' → ' + l.to + ' [' + clock(l.departure) + ', ' + clock(l.arrival) + ']\ncarriers: ' +
      l.carriers.join(', ') + (l.carried.length ? '\ncarried: ' + l.carried.join(', ') : '');
  }
  function reqTip(r) {
    return 'requirement ' + r.id + ' at ' + r.location + ' [' + r.from + ', ' + r.to + '] = [' +
      clock(times.get(r.from)) + ', ' + clock(times.get(r.to)) + ']\n' +
      (r.functionalities.length ? 'functionalities: ' + r.functionalities.join(', ') + '\n' : '') +
      'agents: ' + (r.agents.join(', ') || 'none') + '\nreliability ' + num(r.reliability ?? r.recomputedReliability, 6);
  }

  // ---- highlighting ---------------------------------------------------------------------------
  // A selection names agents, legs, requirements and locations; an element is lit if it belongs
  // to one of them. `rows` are agents whose row/route/marker is lit without their legs and stays.
  const empty = () => ({ agents: new Set(), rows: new Set(), legs: new Set(), reqs: new Set(), locs: new Set() });
  let pinned = null;
  function selectAgent(name) {
    const s = empty();
    s.agents.add(name);
    for (const r of requirementsOf.get(name) || []) s.reqs.add(String(r.id));
    // a rider lights the legs that carry it, and so its carriers' routes
    const a = agentByName.get(name);
    for (const m of (a ? a.moves : [])) {
      if (!m.carried || !m.leg) continue;
      s.legs.add(String(m.leg.index));
      m.leg.carriers.forEach((c) => s.rows.add(c));
    }
    return s;
  }
  function selectLeg(l) {
    const s = empty();
    s.legs.add(String(l.index));
    l.members.forEach((m) => s.rows.add(m));
    s.locs.add(l.from); s.locs.add(l.to);
    return s;
  }
  function selectRequirement(r) {
    const s = empty();
    s.reqs.add(String(r.id));
    r.agents.forEach((m) => s.rows.add(m));
    s.locs.add(r.location);
    return s;
  }
  function selectLocation(name) {
    const s = empty();
    s.locs.add(name);
    for (const r of requirements) if (r.location === name) s.reqs.add(String(r.id));
    for (const a of agents) if (a.stays.some((st) => st.location === name)) s.rows.add(a.name);
    return s;
  }
  function selectViolation(v) {
    const s = empty();
    v.agents.forEach((x) => s.agents.add(x));
    v.requirements.forEach((x) => s.reqs.add(String(x)));
    v.legs.forEach((x) => s.legs.add(String(x)));
    v.locations.forEach((x) => s.locs.add(x));
    return s;
  }
  const lightable = [];
  function lightableElement(e) { e.setAttribute('data-hl-able', ''); lightable.push(e); return e; }
  function lit(e, s) {
    const d = e.dataset;
    const own = d.route || d.row || d.agent;
    if (own && (s.agents.has(own) || ((d.route || d.row || d.marker || d.label) && s.rows.has(own)))) return true;
    if (d.leg !== undefined && s.legs.has(d.leg)) return true;
    if (d.legs && d.legs.split(' ').some((x) => s.legs.has(x))) return true;
    const req = d.requirement ?? d.req;
    if (req !== undefined && s.reqs.has(req)) return true;
    if (d.loc !== undefined && s.locs.has(d.loc)) return true;
    return false;
  }
  function show(s) {
    const any = s && (s.agents.size + s.rows.size + s.legs.size + s.reqs.size + s.locs.size) > 0;
    document.body.classList.toggle('focus', !!any);
    for (const e of lightable) e.classList.toggle('hl', !!any && lit(e, s));
  }
  function interactive(e, selectFn, tipFn) {
    lightableElement(e);
    e.style.cursor = 'pointer';
    e.addEventListener('mouseenter', () => { if (!pinned) show(selectFn()); });
    e.addEventListener('mouseleave', () => { if (!pinned) show(null); });
    e.addEventListener('click', (ev) => {
      ev.stopPropagation();
      pinned = pinned && pinned.element === e ? null : { element: e, selection: selectFn() };
      show(pinned ? pinned.selection : null);
    });
    if (tipFn) tip(e, tipFn);
    return e;
  }
  document.body.addEventListener('click', () => { pinned = null; show(null); });

  // ---- header ---------------------------------------------------------------------------------
  document.title = 'redplan plan: ' + mission.name;
  document.getElementById('title').textContent = mission.name || 'mission';
  const badges = document.getElementById('badges');
  const status = String(plan.status);
  const statusClass = { optimal: 'good', feasible: 'neutral', infeasible: 'bad', unknown: 'bad' }[status] || 'neutral';
  const restrictions = plan.restrictions || [];
  html('span', { class: 'badge ' + statusClass, id: 'status' }, badges,
    status + (restrictions.length ? ' (' + restrictions.length + ' restriction' + (restrictions.length === 1 ? '' : 's') + ')' : ''));
  // A status "under restriction" claims optimality (or infeasibility) only among the plans the
  // search's restrictions leave: say which, as the plan file records them, and the psi caps.
  if (restrictions.length || plan.caps) {
    const box = document.getElementById('restrictions');
    box.hidden = false;
    if (plan.caps) {
      html('div', { id: 'caps' }, box, 'caps: psi_mobile ' + plan.caps.psi_mobile + ', psi_immobile ' +
        plan.caps.psi_immobile + ' (optimal means optimal within these)');
    }
    if (restrictions.length) {
      html('div', {}, box, 'The status and the bound hold only among the plans these restrictions leave:');
      const list = html('ul', { id: 'restriction-list' }, box);
      for (const r of restrictions) {
        const li = html('li', { 'data-restriction': r.id }, list);
        html('b', {}, li, r.id);
        li.appendChild(document.createTextNode(r.text ? ': ' + r.text : ''));
      }
    }
  }
  const nViol = verification.violations.length;
  // A run without a plan (infeasible, limit) writes no assignment: nothing to verify, the page shows the mission.
  const noAssignment = plan.times.length === 0 && legs.length === 0 && requirements.every((r) => !r.inPlan);
  html('span', { class: 'badge ' + (noAssignment ? 'neutral' : verification.valid ? 'good' : 'bad'), id: 'verdict' }, badges,
    noAssignment ? 'no plan: the mission is shown' : verification.valid ? 'verified: valid'
      : 'INVALID: ' + nViol + ' violation' + (nViol === 1 ? '' : 's'));
  document.getElementById('files').textContent = 'mission ' + mission.file + ' · plan ' + (plan.file || '(not written)') +
    (plan.generator ? ' · made by ' + plan.generator : '') + ' · ' + agents.length + ' agents, ' + legs.length +
    ' legs, ' + requirements.length + ' requirements, horizon ' + clock(horizon);

  // ---- violations list ------------------------------------------------------------------------
  if (nViol > 0) {
    document.getElementById('violations').hidden = false;
    const list = document.getElementById('violation-list');
    verification.violations.forEach((v, i) => {
      const li = html('li', { 'data-violation': String(i) }, list);
      html('span', { class: 'kind' }, li, v.kind);
      li.appendChild(document.createTextNode(v.message));
      li.addEventListener('mouseenter', () => { if (!pinned) show(selectViolation(v)); });
      li.addEventListener('mouseleave', () => { if (!pinned) show(null); });
      li.addEventListener('click', (ev) => {
        ev.stopPropagation();
        pinned = pinned && pinned.element === li ? null : { element: li, selection: selectViolation(v) };
        show(pinned ? pinned.selection : null);
      });
    });
  }

  // ---- cost breakdown -------------------------------------------------------------------------
  (function drawCost() {
    const table = document.getElementById('cost');
    const c = plan.cost, v = verification.score, w = plan.weights;
    const head = html('tr', {}, table);
    html('th', {}, head, '');
    html('th', { class: 'num' }, head, 'plan file');
    html('th', { class: 'num' }, head, 'verifier');
    function row(label, fileValue, mine, digits, cls) {
      const tr = html('tr', cls ? { class: cls } : {}, table);
      html('td', {}, tr, label);
      html('td', { class: 'num' }, tr, c ? num(fileValue, digits) : '–');
      html('td', { class: 'num' }, tr, mine === undefined ? '' : num(mine, digits));
    }
    row('SAT (fulfilment)', c && c.sat, v.sat, 4);
    row('SAF (safety)', c && c.saf, v.saf, 6);
    row('E [kWh]', c && c.energy_kwh, v.energy_kwh, 3);
    row('E_max [kWh]' + (v.e_max_derived ? ' (derived)' : ' (given)'), c && c.e_max_kwh, v.e_max_kwh, 3);
    row('α·E/E_max (α = ' + num(w.alpha) + ')', c && w.alpha * c.energy_kwh / c.e_max_kwh, w.alpha * v.energy_kwh / v.e_max_kwh, 4, 'sep');
    row('β·SAT (β = ' + num(w.beta) + ')', c && w.beta * c.sat, w.beta * v.sat, 4);
    row('ε·SAF (ε = ' + num(w.epsilon) + ')', c && w.epsilon * c.saf, w.epsilon * v.saf, 4);
    row('cost', c && c.cost, v.cost, 4, 'sep');
    row('bound', c && c.bound, undefined, 4);
    const gap = c && c.gap !== null && c.gap !== undefined ? num(100 * c.gap, 3) + ' %' : '–';
    const tr = html('tr', {}, table);
    html('td', {}, tr, 'gap');
    html('td', { class: 'num' }, tr, gap);
    html('td', {}, tr, '');
    const st = html('tr', { class: 'sep' }, table);
    html('td', {}, st, 'status');
    html('td', { class: 'num', colspan: '2' }, st, status + (plan.statistics.time_s ? ' after ' + num(plan.statistics.time_s, 1) +
      ' s, ' + num(plan.statistics.nodes, 0) + ' nodes' : ''));
  })();

  // ---- map ------------------------------------------------------------------------------------
  const mapSvg = document.getElementById('map');
  const MAP_W = Math.max(400, mapSvg.clientWidth || 800);
  const latlong = locations.filter((l) => l.kind === 'latlong');
  const meanLat = latlong.length ? latlong.reduce((s, l) => s + l.latitude, 0) / latlong.length : 0;
  // Lat/long: equirectangular around the mean latitude (the missions span a few km to a few
  // hundred km, where this is close to true shape); cartesian: x, y as given, y up.
  function project(l) {
    if (l.kind === 'latlong') return [l.longitude * Math.cos(meanLat * Math.PI / 180), l.latitude];
    return [l.x, l.y];
  }
  document.getElementById('map-kind').textContent = mission.coordinates === 'latlong'
    ? '(latitude/longitude, equirectangular about ' + num(meanLat, 2) + '°)'
    : mission.coordinates === 'cartesian' ? '(cartesian x/y, metres)' : '(mixed coordinates: each kind projected on its own)';
  const shown = locations.filter((l) => l.used);
  const placed = shown.length ? shown : locations;
  const raw = placed.map(project);
  let x0 = Math.min(...raw.map((p) => p[0])), x1 = Math.max(...raw.map((p) => p[0]));
  let y0 = Math.min(...raw.map((p) => p[1])), y1 = Math.max(...raw.map((p) => p[1]));
  if (!(x1 > x0)) { x0 -= 1; x1 += 1; }
  if (!(y1 > y0)) { y0 -= 1; y1 += 1; }
  const PAD = 56;
  // The map takes the height its locations need at the panel's width, within bounds.
  const MAP_H = Math.round(Math.max(320, Math.min(560, (MAP_W - 2 * PAD) * (y1 - y0) / (x1 - x0) + 2 * PAD)));
  mapSvg.setAttribute('viewBox', '0 0 ' + MAP_W + ' ' + MAP_H);
  mapSvg.style.height = MAP_H + 'px';
  const scale = Math.min((MAP_W - 2 * PAD) / (x1 - x0), (MAP_H - 2 * PAD) / (y1 - y0));
  const ox = (MAP_W - scale * (x1 - x0)) / 2, oy = (MAP_H - scale * (y1 - y0)) / 2;
  const pos = new Map();
  for (const l of locations) {
    const p = project(l);
    pos.set(l.name, [ox + (p[0] - x0) * scale, MAP_H - (oy + (p[1] - y0) * scale)]);
  }
  // Scale bar for cartesian maps (metres are known); lat/long maps show degrees in the caption.
  if (mission.coordinates === 'cartesian') {
    const target = 120 / scale, p10 = Math.pow(10, Math.floor(Math.log10(target)));
    const len = [1, 2, 5, 10].map((f) => f * p10).filter((v) => v <= target).pop() || p10;
    const g = svg('g', {}, mapSvg);
    svg('line', { x1: 14, y1: MAP_H - 14, x2: 14 + len * scale, y2: MAP_H - 14, stroke: '#555', 'stroke-width': 2 }, g);
    svgText(g, 14, MAP_H - 20, num(len, 0) + ' m', 'axis-label');
  }
  const routeLayer = svg('g', { id: 'routes' }, mapSvg);
  const locLayer = svg('g', { id: 'locations' }, mapSvg);
  const markerLayer = svg('g', { id: 'markers' }, mapSvg);

  // Locations: co-located ones (b1 at base1) share one dot and one label.
  const groups = new Map();
  for (const l of locations) {
    if (!l.used && shown.length) continue;
    const p = pos.get(l.name), key = Math.round(p[0]) + ',' + Math.round(p[1]);
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(l);
  }
  for (const group of groups.values()) {
    const p = pos.get(group[0].name);
    group.forEach((l, i) => {
      const dot = svg('circle', { cx: p[0], cy: p[1], r: 7 - 2 * Math.min(i, 2), class: 'loc-dot' + (l.used ? '' : ' unused'),
        'data-loc': l.name }, locLayer);
      if (bad.locs.has(l.name)) dot.classList.add('bad');
      interactive(dot, () => selectLocation(l.name), () => locationTip(l));
    });
    const label = svgText(locLayer, p[0] + 10, p[1] - 9, group.map((l) => l.name).join(' / '), 'loc-label');
    label.setAttribute('data-loc', group[0].name);
    interactive(label, () => { const s = selectLocation(group[0].name); group.forEach((l) => s.locs.add(l.name)); return s; },
      () => group.map(locationTip).join('\n\n'));
  }
  function locationTip(l) {
    const where = l.kind === 'latlong' ? 'lat ' + num(l.latitude, 5) + '°, long ' + num(l.longitude, 5) + '°'
      : 'x ' + num(l.x, 1) + ' m, y ' + num(l.y, 1) + ' m';
    const rs = requirements.filter((r) => r.location === l.name);
    return l.name + ' (' + where + ')' + (rs.length ? '\nrequirements: ' + rs.map((r) => 'r' + r.id).join(', ') : '');
  }

  // Routes: one group per mobile agent that moves; parallel moves are offset sideways so each
  // agent's line stays visible. Carried agents ride as dots on their carrier's segment.
  const movers = agents.filter((a) => a.mobile && a.moves.length > 0);
  const offsetOf = new Map(movers.map((a, i) => [a.name, (i - (movers.length - 1) / 2) * 4]));
  function segment(from, to, offset) {
    const p = pos.get(from), q = pos.get(to);
    if (!p || !q) return null;
    const dx = q[0] - p[0], dy = q[1] - p[1], len = Math.hypot(dx, dy) || 1;
    const nx = -dy / len * offset, ny = dx / len * offset;
    return { x1: p[0] + nx, y1: p[1] + ny, x2: q[0] + nx, y2: q[1] + ny, ux: dx / len, uy: dy / len };
  }
  for (const a of movers) {
    const g = svg('g', { class: 'route', 'data-route': a.name }, routeLayer);
    lightableElement(g);
    if (bad.agents.has(a.name)) g.classList.add('bad');
    for (const m of a.moves) {
      const s = segment(m.from, m.to, offsetOf.get(a.name));
      if (!s) continue;
      const line = svg('line', { x1: s.x1, y1: s.y1, x2: s.x2, y2: s.y2, stroke: a.color,
        'data-leg': m.leg ? String(m.leg.index) : null, 'data-agent': a.name }, g);
      if (m.leg && bad.legs.has(String(m.leg.index))) line.classList.add('bad');
      if (m.leg) interactive(line, () => selectLeg(m.leg), () => legTip(m.leg));
      else interactive(line, () => selectAgent(a.name), () => agentTip(a));
      // direction arrow at 60 % of the way
      const ax = s.x1 + (s.x2 - s.x1) * 0.6, ay = s.y1 + (s.y2 - s.y1) * 0.6;
      svg('path', { d: 'M' + (ax + s.ux * 6) + ',' + (ay + s.uy * 6) + ' L' + (ax - s.ux * 4 - s.uy * 4) + ',' + (ay - s.uy * 4 + s.ux * 4) +
        ' L' + (ax - s.ux * 4 + s.uy * 4) + ',' + (ay - s.uy * 4 - s.ux * 4) + ' Z', fill: a.color, class: 'arrow' }, g);
      if (m.leg && m.leg.carriers[0] === a.name) {
        m.leg.carried.forEach((c, i) => {
          const t = 0.22 + 0.045 * i, rider = agentByName.get(c);
          const dot = svg('circle', { cx: s.x1 + (s.x2 - s.x1) * t, cy: s.y1 + (s.y2 - s.y1) * t, r: 3.2, class: 'cargo',
            fill: rider ? rider.color : '#888', 'data-agent': c, 'data-carried': c, 'data-leg': String(m.leg.index) }, g);
          interactive(dot, () => selectAgent(c), () => c + ' carried by ' + m.leg.carriers.join(', ') + '\n' + legTip(m.leg));
        });
      }
    }
  }

  // Position markers, moved by the time slider.
  const markers = new Map();
  for (const a of agents) {
    const c = svg('circle', { r: a.mobile ? 6 : 3.2, fill: a.color, class: 'marker' + (a.mobile ? '' : ' immobile'),
      'data-agent': a.name, 'data-marker': a.name }, markerLayer);
    interactive(c, () => selectAgent(a.name), () => agentTip(a));
    markers.set(a.name, c);
  }
  function whereAt(a, t) {
    for (let k = 0; k < a.stays.length; ++k) {
      const s = a.stays[k];
      const dep = s.departure === null ? Infinity : s.departure;
      if (t >= s.arrival - 1e-9 && t <= dep + 1e-9) return { at: s.location };
      const m = a.moves[k];
      if (m && t > dep && t < m.arrival) {
        return { from: m.from, to: m.to, f: (t - m.departure) / Math.max(1e-9, m.arrival - m.departure), move: m };
      }
    }
    return { at: a.stays.length ? a.stays[a.stays.length - 1].location : null };
  }

  // ---- timeline -------------------------------------------------------------------------------
  const tl = document.getElementById('timeline');
  const TL_W = Math.max(700, tl.clientWidth || 1300);
  const LABEL_W = 118, RIGHT = 16, AXIS_H = 30, ROW_H = 17;
  const plotW = TL_W - LABEL_W - RIGHT;
  const tx = (t) => LABEL_W + (Math.max(0, Math.min(horizon, t)) / horizon) * plotW;
  // Requirement lanes: intervals packed greedily so overlapping ones get their own lane.
  const reqLanes = [];
  const reqSorted = requirements.filter((r) => times.has(r.from) && times.has(r.to))
    .sort((p, q) => times.get(p.from) - times.get(q.from));
  const laneOf = new Map();
  for (const r of reqSorted) {
    const start = tx(times.get(r.from)), labelEnd = start + 8 + 7 * ('r' + r.id + ' ' + r.location).length;
    const end = Math.max(tx(times.get(r.to)), labelEnd);
    let lane = reqLanes.findIndex((e) => e < start - 2);
    if (lane < 0) { lane = reqLanes.length; reqLanes.push(0); }
    reqLanes[lane] = end;
    laneOf.set(r, lane);
  }
  const REQ_H = 16, reqTop = AXIS_H, rowsTop = reqTop + Math.max(1, reqLanes.length) * REQ_H + 10;
  const TL_H = rowsTop + agents.length * ROW_H + 8;
  tl.setAttribute('viewBox', '0 0 ' + TL_W + ' ' + TL_H);
  tl.setAttribute('height', TL_H);

  // axis: ticks at a round step giving about ten labels
  const steps = [60, 300, 600, 900, 1800, 3600, 7200, 10800, 21600, 43200, 86400, 172800, 604800];
  const step = steps.find((s) => horizon / s <= 12) || steps[steps.length - 1];
  const gridLayer = svg('g', {}, tl);
  for (let t = 0; t <= horizon + 1e-9; t += step) {
    svg('line', { x1: tx(t), x2: tx(t), y1: AXIS_H - 6, y2: TL_H, class: 'grid-line' }, gridLayer);
    svgText(gridLayer, tx(t), 12, clock(t).replace(/:00$/, ''), 'axis-label', 'middle');
  }
  svgText(gridLayer, 4, 12, 'h:mm', 'axis-label');
  // timepoints, grouped when several share a time
  const tpAt = new Map();
  for (const t of plan.times) {
    const key = Math.round(tx(t.time));
    if (!tpAt.has(key)) tpAt.set(key, []);
    tpAt.get(key).push(t);
  }
  for (const [x, group] of tpAt) {
    const line = svg('line', { x1: x, x2: x, y1: 16, y2: TL_H, class: 'tp-line' }, gridLayer);
    if (group.some((t) => bad.tps.has(t.timepoint))) line.classList.add('bad');
    const names = group.map((t) => t.timepoint).join(',');
    const nearEnd = x + 6 * names.length > TL_W - 4;
    const label = svgText(gridLayer, nearEnd ? x - 2 : x + 2, 25, names, 'tp-label', nearEnd ? 'end' : 'start');
    tip(line, () => group.map((t) => t.timepoint + ' = ' + clock(t.time) + ' (' + num(t.time, 1) + ' s)').join('\n'));
    tip(label, () => group.map((t) => t.timepoint + ' = ' + clock(t.time) + ' (' + num(t.time, 1) + ' s)').join('\n'));
  }
  // requirement intervals
  const reqLayer = svg('g', { id: 'requirement-lanes' }, tl);
  for (const r of reqSorted) {
    const y = reqTop + laneOf.get(r) * REQ_H;
    const x1 = tx(times.get(r.from)), x2 = tx(times.get(r.to));
    const bar = svg('rect', { x: x1, y: y + 1, width: Math.max(2, x2 - x1), height: REQ_H - 3, rx: 2, class: 'req-bar',
      'data-req': String(r.id) }, reqLayer);
    if (bad.reqs.has(String(r.id))) bar.classList.add('bad');
    interactive(bar, () => selectRequirement(r), () => reqTip(r));
    svgText(reqLayer, x1 + 3, y + REQ_H - 4, 'r' + r.id + ' ' + r.location, 'req-label');
  }
  // one row per agent
  const rowY = new Map();
  const rowLayer = svg('g', { id: 'rows' }, tl);
  agents.forEach((a, i) => {
    const y = rowsTop + i * ROW_H;
    rowY.set(a.name, y);
    const g = svg('g', { class: 'row', 'data-row': a.name }, rowLayer);
    lightableElement(g);
    svg('rect', { x: 0, y: y, width: TL_W, height: ROW_H, class: 'row-bg' + (i % 2 ? ' alt' : '') }, g);
    const label = svgText(g, LABEL_W - 8, y + ROW_H - 5, a.name, 'row-label', 'end');
    label.setAttribute('data-agent', a.name);
    label.setAttribute('data-label', a.name);
    if (bad.agents.has(a.name)) label.classList.add('bad');
    interactive(label, () => selectAgent(a.name), () => agentTip(a));
    svg('rect', { x: 4, y: y + 4, width: 8, height: ROW_H - 8, fill: a.color, rx: a.mobile ? 1 : 4 }, g);
    // stays, coloured by location
    a.stays.forEach((s) => {
      const x1 = tx(s.arrival), x2 = tx(s.departure === null ? horizon : s.departure);
      const rect = svg('rect', { x: x1, y: y + 2, width: Math.max(1, x2 - x1), height: ROW_H - 4, class: 'stay',
        fill: locColor.get(s.location) || '#ddd', 'data-agent': a.name, 'data-loc': s.location }, g);
      interactive(rect, () => selectAgent(a.name), () => a.name + ' at ' + s.location + ' ' + clock(s.arrival) + '–' +
        clock(s.departure));
      if (x2 - x1 > 7 * s.location.length + 6) svgText(g, x1 + 3, y + ROW_H - 5, s.location, 'stay-label');
    });
    // legs: own colour when moving itself, the carrier's (dashed) when carried
    a.moves.forEach((m) => {
      const x1 = tx(m.departure), x2 = tx(m.arrival);
      const carrier = m.carried && m.leg ? agentByName.get(m.leg.carriers[0]) : null;
      const rect = svg('rect', { x: x1, y: y + 4, width: Math.max(1.5, x2 - x1), height: ROW_H - 8,
        class: 'leg-bar' + (m.carried ? ' carried' : ''), fill: carrier ? carrier.color : a.color,
        stroke: carrier ? carrier.color : a.color, 'data-agent': a.name, 'data-leg': m.leg ? String(m.leg.index) : null }, g);
      if (!m.leg || bad.legs.has(String(m.leg.index))) rect.classList.add('bad');
      if (m.leg) interactive(rect, () => selectLeg(m.leg), () => legTip(m.leg));
      else interactive(rect, () => selectAgent(a.name), () => a.name + ' moves ' + m.from + ' → ' + m.to + ' on no leg');
      if (carrier && x2 - x1 > 60) svgText(g, x1 + 3, y + ROW_H - 5, 'on ' + carrier.name, 'stay-label');
    });
    // the requirements it serves: a frame over the interval
    for (const r of requirementsOf.get(a.name) || []) {
      if (!times.has(r.from) || !times.has(r.to)) continue;
      const x1 = tx(times.get(r.from)), x2 = tx(times.get(r.to));
      const mark = svg('rect', { x: x1, y: y + 1, width: Math.max(1, x2 - x1), height: ROW_H - 2, class: 'req-mark',
        'data-req': String(r.id) }, g);
      if (bad.reqs.has(String(r.id)) && bad.agents.has(a.name)) mark.classList.add('bad');
      interactive(mark, () => selectRequirement(r), () => reqTip(r));
    }
  });
  // couplings: each leg with several members joins their rows at its departure
  const couplingLayer = svg('g', { id: 'couplings' }, tl);
  for (const l of legs) {
    const ys = l.members.filter((m) => rowY.has(m)).map((m) => rowY.get(m) + ROW_H / 2);
    if (ys.length < 2) continue;
    const carrier = agentByName.get(l.carriers[0]);
    const x = tx(l.departure) + 1;
    const line = svg('line', { x1: x, x2: x, y1: Math.min(...ys), y2: Math.max(...ys), class: 'coupling',
      stroke: carrier ? carrier.color : '#555', 'data-leg': String(l.index) }, couplingLayer);
    interactive(line, () => selectLeg(l), () => legTip(l));
    for (const yy of ys) {
      const c = svg('circle', { cx: x, cy: yy, r: 2, fill: carrier ? carrier.color : '#555', 'data-leg': String(l.index) }, couplingLayer);
      lightableElement(c);
    }
  }
  const cursor = svg('line', { x1: LABEL_W, x2: LABEL_W, y1: 16, y2: TL_H, class: 'cursor' }, tl);

  // ---- requirement table ----------------------------------------------------------------------
  const tbody = document.querySelector('#requirements tbody');
  const reqRows = new Map();
  for (const r of requirements) {
    const tr = html('tr', { 'data-requirement': String(r.id) }, tbody);
    if (bad.reqs.has(String(r.id))) tr.classList.add('bad');
    html('td', {}, tr, 'r' + r.id + (r.start ? ' (start)' : '') + (r.unknown ? ' (not in mission)' : ''));
    html('td', { 'data-loc': r.location }, tr, r.location);
    const when = (tp) => (times.has(tp) ? clock(times.get(tp)) : '–');
    html('td', {}, tr, r.from + '–' + r.to + '  [' + when(r.from) + ', ' + when(r.to) + ']');
    html('td', {}, tr, r.functionalities.concat(r.counts.map((c) => c.type + ' ' + c.min + (c.max !== c.min ? '..' + c.max : '')))
      .join(', '));
    const td = html('td', {}, tr);
    for (const n of r.agents) {
      const a = agentByName.get(n);
      const chip = html('span', { class: 'agent-chip', 'data-agent': n, style: 'background:' + (a ? a.color : '#888') }, td, n);
      interactive(chip, () => selectAgent(n), () => (a ? agentTip(a) : n));
    }
    const rel = r.inPlan ? r.reliability ?? r.recomputedReliability : null;
    html('td', { class: 'num' }, tr, num(rel, 6));
    html('td', { class: r.satisfied ? 'yes' : 'no' }, tr, r.satisfied ? 'yes' : 'no');
    html('td', { class: 'issues' }, tr, (violationsOfReq.get(String(r.id)) || []).map((v) => v.message).join('\n'));
    interactive(tr, () => selectRequirement(r), null);
    reqRows.set(r, tr);
  }

  // ---- time slider ----------------------------------------------------------------------------
  const slider = document.getElementById('slider');
  const nowBox = document.getElementById('now');
  function setTime(t) {
    document.getElementById('slider-time').textContent = 't = ' + clock(t) + ' (' + num(t, 0) + ' s)';
    document.getElementById('now-time').textContent = clock(t);
    cursor.setAttribute('x1', tx(t));
    cursor.setAttribute('x2', tx(t));
    // who is where: agents at one location are laid out in a small grid beside it
    const atLoc = new Map();
    const moving = [];
    for (const a of agents) {
      const w = whereAt(a, t);
      if (w.at) {
        if (!atLoc.has(w.at)) atLoc.set(w.at, []);
        atLoc.get(w.at).push(a);
      } else {
        moving.push([a, w]);
      }
    }
    for (const [loc, list] of atLoc) {
      const p = pos.get(loc);
      list.forEach((a, i) => {
        const c = markers.get(a.name);
        if (!p) { c.setAttribute('visibility', 'hidden'); return; }
        c.setAttribute('visibility', 'visible');
        const col = i % 8, rowN = Math.floor(i / 8);
        c.setAttribute('cx', p[0] - 24 + col * 8);
        c.setAttribute('cy', p[1] + 16 + rowN * 8);
      });
    }
    const travelling = new Map();
    for (const [a, w] of moving) {
      const carrierName = w.move.leg ? w.move.leg.carriers[0] : a.name;
      const s = segment(w.from, w.to, offsetOf.get(carrierName) || 0);
      const c = markers.get(a.name);
      if (!s) { c.setAttribute('visibility', 'hidden'); continue; }
      const k = travelling.get(carrierName) || 0;
      travelling.set(carrierName, k + 1);
      const shift = a.name === carrierName ? 0 : 5 + 4 * k;
      c.setAttribute('visibility', 'visible');
      c.setAttribute('cx', s.x1 + (s.x2 - s.x1) * w.f - s.ux * shift);
      c.setAttribute('cy', s.y1 + (s.y2 - s.y1) * w.f - s.uy * shift);
    }
    // the side panel: active requirements, then who is moving, then who is where
    nowBox.textContent = '';
    const active = requirements.filter((r) => times.has(r.from) && times.get(r.from) <= t && t <= times.get(r.to));
    for (const [r, tr] of reqRows) tr.classList.toggle('active', active.includes(r));
    const line = (label, chips) => {
      const div = html('div', {}, nowBox);
      html('b', {}, div, label + ' ');
      for (const [text, a, sel] of chips) {
        const chip = html('span', { class: 'agent-chip', style: 'background:' + (a ? a.color : '#5c6bc0') }, div, text);
        chip.addEventListener('mouseenter', () => { if (!pinned) show(sel()); });
        chip.addEventListener('mouseleave', () => { if (!pinned) show(null); });
      }
    };
    if (active.length) line('requirements:', active.map((r) => ['r' + r.id + ' ' + r.location, null, () => selectRequirement(r)]));
    for (const [a, w] of moving) {
      if (!a.mobile && w.move.leg) continue;  // riders are listed with their carrier
      const riders = w.move.leg ? w.move.leg.carried : [];
      line(w.from + ' → ' + w.to + ':', [[a.name, a, () => selectAgent(a.name)]].concat(
        riders.map((n) => [n, agentByName.get(n), () => selectAgent(n)])));
    }
    for (const [loc, list] of atLoc) line(loc + ':', list.map((a) => [a.name, a, () => selectAgent(a.name)]));
  }
  slider.max = '1000';
  slider.addEventListener('input', () => setTime(horizon * Number(slider.value) / 1000));
  let timer = null;
  document.getElementById('play').addEventListener('click', (ev) => {
    ev.stopPropagation();
    if (timer) { clearInterval(timer); timer = null; return; }
    if (Number(slider.value) >= 1000) slider.value = '0';
    timer = setInterval(() => {
      slider.value = String(Math.min(1000, Number(slider.value) + 2));
      setTime(horizon * Number(slider.value) / 1000);
      if (Number(slider.value) >= 1000) { clearInterval(timer); timer = null; }
    }, 40);
  });
  // Start where the most happens: the first moment with someone on a leg, else 0.
  const firstMove = Math.min(...legs.map((l) => (l.departure + l.arrival) / 2), Infinity);
  const t0 = Number.isFinite(firstMove) ? firstMove : 0;
  slider.value = String(Math.round(1000 * t0 / horizon));
  setTime(horizon * Number(slider.value) / 1000);

  // A link can open the page on a pinned selection and a time:
  // plan.html#agent=SherpaTT%230&t=3600 (or requirement=ID, leg=INDEX, location=NAME).
  function applyFragment() {
    const params = new URLSearchParams(location.hash.replace(/^#/, ''));
    let sel = null;
    const r = requirements.find((x) => String(x.id) === params.get('requirement'));
    const l = legs[Number(params.get('leg'))];
    if (agentByName.has(params.get('agent'))) sel = selectAgent(params.get('agent'));
    else if (r) sel = selectRequirement(r);
    else if (params.has('leg') && l) sel = selectLeg(l);
    else if (locByName.has(params.get('location'))) sel = selectLocation(params.get('location'));
    pinned = sel ? { element: null, selection: sel } : null;
    show(sel);
    const t = Number(params.get('t'));
    if (params.has('t') && Number.isFinite(t)) {
      const clamped = Math.max(0, Math.min(horizon, t));
      slider.value = String(Math.round(1000 * clamped / horizon));
      setTime(clamped);
    }
  }
  if (location.hash.length > 1) applyFragment();
  window.addEventListener('hashchange', applyFragment);

  root.dataset.viewerReady = 'true';
})();
