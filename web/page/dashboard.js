// coral dashboard: arena, sniffer, platform and learning curves, live by server-sent events.
'use strict';
const SVG = 'http://www.w3.org/2000/svg';
const PALETTE = ['#2e7d32', '#1565c0', '#c62828', '#ef6c00', '#6a1b9a', '#00838f'];
// Robot i's colour: the six above for a small team; from 7 robots, hues spread by the golden
// angle with lightness alternating, so that 64 robots (and neighbours in number) differ.
const robotColour = (i, n) => (n <= PALETTE.length ? PALETTE[i % PALETTE.length]
  : 'hsl(' + ((i * 137.508) % 360).toFixed(1) + ',' + [75, 90, 55][Math.floor(i / 3) % 3] + '%,' + [42, 30, 55][i % 3] + '%)');
const TAKEOVER = '#ff8c00';
const ACT_COLORS = { request: '#1565c0', agree: '#2e7d32', inform: '#00838f', refuse: '#c62828',
  failure: '#c62828', 'not-understood': '#ef6c00', cancel: '#6a1b9a' };
const state = { arena: null, trails: {}, messages: [], seen: new Set(), platform: null };

const $ = (id) => document.getElementById(id);
function el(tag, attrs = {}, text) {
  const node = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (text !== undefined) node.textContent = text;
  return node;
}
function html(tag, attrs = {}, text) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (text !== undefined) node.textContent = text;
  return node;
}
const shortName = (name) => (name || '?').split('@')[0];
async function getJson(path) {
  const response = await fetch(path, { cache: 'no-store' });
  if (!response.ok) throw new Error(path + ': ' + response.status + ' ' + (await response.text()));
  return response.json();
}

// ---- arena ----
function drawArena() {
  const canvas = $('arena'), g = canvas.getContext('2d');
  const w = canvas.width, h = canvas.height, pad = 20;
  g.clearRect(0, 0, w, h);
  const frame = state.arena;
  if (!frame) { g.fillStyle = '#6b7585'; g.fillText('no arena frames yet', pad, pad + 10); return; }
  const b = frame.bounds, sx = (w - 2 * pad) / (b.max_x - b.min_x), sy = (h - 2 * pad) / (b.max_y - b.min_y);
  const X = (x) => pad + (x - b.min_x) * sx, Y = (y) => h - pad - (y - b.min_y) * sy;  // y up
  g.strokeStyle = '#eceff3'; g.lineWidth = 1;
  for (let i = 0; i <= 8; i++) {
    const gx = pad + i * (w - 2 * pad) / 8, gy = pad + i * (h - 2 * pad) / 8;
    g.beginPath(); g.moveTo(gx, pad); g.lineTo(gx, h - pad); g.moveTo(pad, gy); g.lineTo(w - pad, gy); g.stroke();
  }
  g.strokeStyle = '#8a94a3'; g.strokeRect(pad, pad, w - 2 * pad, h - 2 * pad);
  const many = frame.robots.length > 8;  // labels: the robot's number only (the table has the rest)
  const takenOver = new Set(frame.robots.filter((r) => r.took_over && r.goal).map((r) => r.goal));
  for (const goal of frame.goals) {
    g.beginPath(); g.arc(X(goal.x), Y(goal.y), Math.max(6, goal.radius * sx), 0, 2 * Math.PI);
    g.fillStyle = goal.covered ? 'rgba(46,125,50,.25)' : 'rgba(239,108,0,.15)'; g.fill();
    g.strokeStyle = goal.covered ? '#2e7d32' : '#ef6c00'; g.setLineDash([3, 3]); g.stroke(); g.setLineDash([]);
    if (takenOver.has(goal.id)) {  // allocated again after a robot was lost
      g.strokeStyle = TAKEOVER; g.lineWidth = 3; g.beginPath();
      g.arc(X(goal.x), Y(goal.y), Math.max(6, goal.radius * sx) + 4, 0, 2 * Math.PI); g.stroke(); g.lineWidth = 1;
    }
    if (!many) { g.fillStyle = '#6b7585'; g.font = '11px system-ui'; g.fillText(goal.id, X(goal.x) + 9, Y(goal.y) - 8); }
  }
  const goalsById = new Map(frame.goals.map((goal) => [goal.id, goal]));
  const n = frame.robots.length, r = many ? 5 : 8;
  frame.robots.forEach((robot, i) => {
    const color = robot.color || robotColour(i, n);
    const killed = robot.state === 'KILLED';
    const target = !killed && robot.goal && goalsById.get(robot.goal);
    if (target) {  // the goal the broker allocated it
      g.strokeStyle = color; g.setLineDash([2, 4]); g.beginPath();
      g.moveTo(X(robot.x), Y(robot.y)); g.lineTo(X(target.x), Y(target.y)); g.stroke(); g.setLineDash([]);
    }
    const trail = state.trails[robot.id] || [];
    g.strokeStyle = color; g.globalAlpha = 0.35; g.lineWidth = 2; g.beginPath();
    trail.forEach(([x, y], k) => (k ? g.lineTo(X(x), Y(y)) : g.moveTo(X(x), Y(y)))); g.stroke();
    g.globalAlpha = 1; g.lineWidth = 1;
    if (killed) {  // a black × where it stopped
      g.strokeStyle = '#000'; g.lineWidth = 3; g.beginPath();
      g.moveTo(X(robot.x) - r, Y(robot.y) - r); g.lineTo(X(robot.x) + r, Y(robot.y) + r);
      g.moveTo(X(robot.x) - r, Y(robot.y) + r); g.lineTo(X(robot.x) + r, Y(robot.y) - r); g.stroke(); g.lineWidth = 1;
    } else {
      g.beginPath(); g.arc(X(robot.x), Y(robot.y), r, 0, 2 * Math.PI); g.fillStyle = color; g.fill();
      if (robot.took_over) { g.strokeStyle = TAKEOVER; g.lineWidth = 3; g.stroke(); g.lineWidth = 1; }
      if (robot.heading !== undefined && !many) {
        const a = robot.heading * Math.PI / 180;
        g.strokeStyle = '#fff'; g.lineWidth = 2; g.beginPath(); g.moveTo(X(robot.x), Y(robot.y));
        g.lineTo(X(robot.x) + 8 * Math.cos(a), Y(robot.y) - 8 * Math.sin(a)); g.stroke(); g.lineWidth = 1;
      }
    }
    g.fillStyle = '#1d2430'; g.font = many ? '600 9px system-ui' : '600 11px system-ui';
    g.fillText(many ? robot.id.replace(/^robot/, '') : robot.id + ' · ' + robot.state, X(robot.x) + r + 2, Y(robot.y) + 4);
  });
}
function showRobots() {
  const body = $('robots').tBodies[0];
  body.replaceChildren();
  (state.arena ? state.arena.robots : []).forEach((robot, i) => {
    const row = html('tr', { 'data-robot': robot.id, 'data-x': robot.x, 'data-y': robot.y, 'data-state': robot.state });
    if (robot.took_over) row.dataset.tookOver = 'true';
    const colour = robot.color || robotColour(i, state.arena.robots.length);
    const name = html('td'); name.append(html('span', { class: 'swatch', style: 'background:' + colour }), robot.id);
    const st = html('td'); st.append(html('span', { class: 'state ' + robot.state }, robot.state));
    if (robot.goal) { row.dataset.goal = robot.goal; st.append(' → ' + robot.goal); }
    row.append(name, html('td', {}, shortName(robot.agent)), st,
      html('td', { class: 'num' }, robot.x.toFixed(1)), html('td', { class: 'num' }, robot.y.toFixed(1)));
    body.append(row);
  });
}
function onArena(frame) {
  state.arena = frame;
  for (const robot of frame.robots) {
    const trail = state.trails[robot.id] || (state.trails[robot.id] = []);
    trail.push([robot.x, robot.y]); if (trail.length > 150) trail.shift();
  }
  $('arena-title').textContent = frame.title || '';
  drawArena(); showRobots();
}

// ---- sniffer ----
function addOption(select, value) {
  if (!value || [...select.options].some((o) => o.value === value)) return;
  select.append(html('option', { value }, select.id === 'filter-agent' ? shortName(value) : value));
}
function onMessage(row) {
  if (state.seen.has(row.seq)) return;
  state.seen.add(row.seq); state.messages.push(row);
  if (state.messages.length > 2000) state.seen.delete(state.messages.shift().seq);
  addOption($('filter-agent'), row.sender); row.receivers.forEach((r) => addOption($('filter-agent'), r));
  addOption($('filter-conversation'), row.conversation_id);
  scheduleSequence();
}
let sequencePending = false;
function scheduleSequence() {
  if (!sequencePending) { sequencePending = true; requestAnimationFrame(() => { sequencePending = false; drawSequence(); }); }
}
function drawSequence() {
  const agent = $('filter-agent').value, conversation = $('filter-conversation').value;
  const rows = state.messages.filter((m) => (!conversation || m.conversation_id === conversation) &&
    (!agent || m.sender === agent || m.receivers.includes(agent))).slice(-300);
  $('message-count').textContent = rows.length + ' of ' + state.messages.length + ' messages';
  const agents = [];
  for (const m of rows) for (const a of [m.sender, ...m.receivers]) if (!agents.includes(a)) agents.push(a);
  const svg = $('sequence'), colW = 150, top = 40, rowH = 26, left = 80;
  const width = Math.max(left * 2 + colW * Math.max(agents.length - 1, 1), 400), height = top + rowH * rows.length + 20;
  svg.setAttribute('width', width); svg.setAttribute('height', height); svg.replaceChildren();
  const xOf = (a) => left + agents.indexOf(a) * colW;
  agents.forEach((a) => {
    svg.append(el('line', { class: 'lifeline', x1: xOf(a), y1: top, x2: xOf(a), y2: height }));
    const head = el('g', { class: 'head' });
    const label = shortName(a);
    head.append(el('rect', { x: xOf(a) - 68, y: 6, width: 136, height: 22 }),
      el('text', { x: xOf(a), y: 21, 'text-anchor': 'middle' }, label.length > 22 ? label.slice(0, 21) + '…' : label));
    svg.append(head);
  });
  rows.forEach((m, i) => {
    const y = top + 18 + i * rowH, color = ACT_COLORS[m.performative] || '#555';
    const group = el('g', { class: 'msg', 'data-performative': m.performative, 'data-conversation': m.conversation_id });
    group.append(el('title', {}, m.performative + ' ' + shortName(m.sender) + ' → ' + m.receivers.map(shortName).join(', ') +
      '\nconversation ' + m.conversation_id + '\n' + m.content));
    for (const r of m.receivers) {
      const x1 = xOf(m.sender), x2 = xOf(r), dir = x2 >= x1 ? 1 : -1;
      group.append(el('line', { x1, y1: y, x2: x2 - dir * 6, y2: y, stroke: color, 'stroke-width': 1.6 }),
        el('path', { d: `M${x2},${y} l${-dir * 8},-4 v8 z`, fill: color }));
      group.append(el('text', { x: (x1 + x2) / 2, y: y - 4, 'text-anchor': 'middle', fill: color },
        m.performative + (m.content ? ' ' + (m.content.length > 18 ? m.content.slice(0, 17) + '…' : m.content) : '')));
    }
    svg.append(group);
  });
  if ($('follow').checked) $('sequence-scroll').scrollTop = height;
}

// ---- platform ----
function onPlatform(view) {
  state.platform = view;
  $('platform-name').textContent = view.name ? 'platform ' + view.name : 'no platform attached';
  $('routed').textContent = view.messages_routed + ' messages routed';
  const list = $('containers'); list.replaceChildren();
  for (const c of view.containers) {
    const item = html('li', { 'data-container': c.name }); item.append(html('b', {}, c.name));
    const agents = html('ul');
    for (const a of c.agents) { const li = html('li'); li.append(html('span', {}, shortName(a.name)), ' ' + a.state); agents.append(li); }
    item.append(agents); list.append(item);
  }
  const body = $('df').tBodies[0]; body.replaceChildren();
  for (const entry of view.df) for (const s of entry.services.length ? entry.services : [{ name: '', type: '' }]) {
    const row = html('tr'); row.append(html('td', {}, shortName(entry.agent)), html('td', {}, s.name), html('td', {}, s.type)); body.append(row);
  }
  if (!view.df.length) {
    const row = html('tr');
    row.append(html('td', { class: 'empty', colspan: 3 }, 'no registrations'));
    body.append(row);
  }
}

// ---- learning curves ----
function drawCurves(data) {
  const svg = $('curves'), W = 560, H = 300, L = 56, R = 12, T = 12, B = 34;
  svg.replaceChildren(); $('curve-legend').replaceChildren();
  const runs = data.runs.filter((r) => r.points.length);
  if (!runs.length) { svg.append(el('text', { x: W / 2, y: H / 2, 'text-anchor': 'middle' }, 'no run folders (coral web --runs DIR…)')); }
  let maxX = 1, minY = Infinity, maxY = -Infinity;
  for (const r of runs) for (const p of r.points) { maxX = Math.max(maxX, p.block); minY = Math.min(minY, p.mean - p.std); maxY = Math.max(maxY, p.mean + p.std); }
  if (!runs.length) { minY = 0; maxY = 1; }
  if (minY === maxY) { minY -= 1; maxY += 1; }
  const X = (x) => L + x / maxX * (W - L - R), Y = (y) => H - B - (y - minY) / (maxY - minY) * (H - T - B);
  for (let i = 0; i <= 5; i++) {
    const v = minY + i * (maxY - minY) / 5;
    svg.append(el('line', { class: 'gridline', x1: L, x2: W - R, y1: Y(v), y2: Y(v) }), el('text', { x: L - 6, y: Y(v) + 4, 'text-anchor': 'end' }, v.toPrecision(3)));
  }
  svg.append(el('line', { class: 'axis', x1: L, x2: W - R, y1: H - B, y2: H - B }), el('line', { class: 'axis', x1: L, x2: L, y1: T, y2: H - B }),
    el('text', { x: (L + W) / 2, y: H - 6, 'text-anchor': 'middle' }, 'block'), el('text', { x: 12, y: H / 2, transform: `rotate(-90 12 ${H / 2})`, 'text-anchor': 'middle' }, 'return'));
  for (let i = 0; i <= Math.min(maxX, 6); i++) { const v = Math.round(i * maxX / Math.min(maxX, 6)); svg.append(el('text', { x: X(v), y: H - B + 14, 'text-anchor': 'middle' }, v)); }
  runs.forEach((run, i) => {
    const color = PALETTE[i % PALETTE.length], pts = run.points;
    const band = pts.map((p) => `${X(p.block)},${Y(p.mean + p.std)}`).concat(pts.slice().reverse().map((p) => `${X(p.block)},${Y(p.mean - p.std)}`));
    svg.append(el('polygon', { points: band.join(' '), fill: color, 'fill-opacity': 0.15 }),
      el('polyline', { class: 'curve', 'data-run': run.name, points: pts.map((p) => `${X(p.block)},${Y(p.mean)}`).join(' '), fill: 'none', stroke: color, 'stroke-width': 2 }));
  });
  data.runs.forEach((run, i) => {
    const item = html('span'); item.append(html('span', { class: 'swatch', style: 'background:' + PALETTE[i % PALETTE.length] }),
      run.name + (run.error ? ' — ' + run.error : ' (' + run.source + ')')); $('curve-legend').append(item);
  });
}
const loadCurves = () => getJson('/api/runs').then(drawCurves).catch(console.error);

// ---- live ----
async function start() {
  $('filter-agent').onchange = $('filter-conversation').onchange = drawSequence;
  getJson('/api/session').then((s) => { $('logout').hidden = !s.login; }).catch(console.error);
  const [arena, platform, messages] = await Promise.all([getJson('/api/arena'), getJson('/api/platform'), getJson('/api/messages?limit=1000')]);
  state.trails = {};
  for (const [id, points] of Object.entries(arena.trails)) state.trails[id] = points;
  if (arena.snapshot) { state.arena = arena.snapshot; drawArena(); showRobots(); } else drawArena();
  onPlatform(platform); messages.messages.forEach(onMessage); loadCurves();
  const last = messages.messages.length ? messages.messages[messages.messages.length - 1].seq : 0;
  const events = new EventSource('/events');
  events.onopen = () => { $('status').textContent = 'live'; $('status').className = 'live'; };
  events.onerror = () => {
    $('status').textContent = 'reconnecting…'; $('status').className = 'offline';
    // Behind a login, a session that ended (logged out elsewhere, expired): back to the login page.
    fetch('/api/session', { cache: 'no-store' }).then((r) => { if (r.status === 401) location.reload(); }).catch(() => {});
  };
  events.addEventListener('arena', (e) => onArena(JSON.parse(e.data)));
  events.addEventListener('message', (e) => { const row = JSON.parse(e.data); if (row.seq > last || !state.seen.has(row.seq)) onMessage(row); });
  events.addEventListener('platform', (e) => onPlatform(JSON.parse(e.data)));
  events.addEventListener('runs', loadCurves);
  setInterval(loadCurves, 5000);  // run folders grow while training runs
}
start().catch((error) => { $('status').textContent = 'error: ' + error.message; });
