'use strict';
// The KBH web HRI panel: plain JavaScript over kbh serve's API (docs/openapi.yaml).
// Everything shown comes from the server: the services a user may ask for, the people and places,
// the plan and its why, the refusal sentences. The page decides nothing of its own.

const $ = (id) => document.getElementById(id);
const SVG = 'http://www.w3.org/2000/svg';
const OPEN = new Set(['accepted', 'scheduled', 'in_service']);
const STATE_WORDS = { IDLE: 'Idle', IN_SERVICE: 'InService', BRAKED: 'Braked' };

const session = { token: sessionStorage.getItem('kbh-token'), user: null, role: null, setting: 'hospital',
  contract: 'requests' };
let events = null;
let trail = [];
let refreshTimer = null;

async function call(method, path, body) {
  const headers = { 'Accept': 'application/json' };
  if (session.token) headers['Authorization'] = 'Bearer ' + session.token;
  if (body !== undefined) headers['Content-Type'] = 'application/json';
  let response;
  try {
    response = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  } catch (e) {
    return { status: 0, json: { error: 'the server does not answer: is kbh serve running?' } };
  }
  let json = null;
  try { json = await response.json(); } catch (e) { json = null; }
  if (response.status === 401 && session.user) expired(json);
  return { status: response.status, json };
}

function sentence(r) {
  return (r.json && r.json.error) || ('the server answered ' + r.status);
}

// ---- log in and out

async function start() {
  const health = await call('GET', '/api/health');
  if (health.json && health.json.setting) {
    session.setting = health.json.setting;
    session.contract = health.json.contract || 'requests';
    // How the setting's folder names the place (kbh_setting.P's setting_title/1), e.g. "the care home".
    $('setting-name').textContent = '— ' + (health.json.title || session.setting);
  }
  if (session.token) {
    const me = await call('GET', '/api/me');
    if (me.status === 200) return enter(me.json);
  }
  showLogin();
}

function showLogin(message) {
  $('panel-view').hidden = true;
  $('login-view').hidden = false;
  $('logout').hidden = true;
  $('who').textContent = '';
  $('login-error').textContent = message || '';
  $('login-user').focus();
}

function expired(json) {
  session.user = null;
  session.token = null;
  sessionStorage.removeItem('kbh-token');
  if (events) events.close();
  showLogin((json && json.error) || 'the session has ended: log in again');
}

$('login-form').addEventListener('submit', async (e) => {
  e.preventDefault();
  const button = $('login-submit');
  if (button.disabled) return;
  button.disabled = true;
  const r = await call('POST', '/api/login', { user: $('login-user').value.trim(), secret: $('login-secret').value });
  button.disabled = false;
  $('login-secret').value = '';
  if (r.status !== 200) {
    $('login-error').textContent = sentence(r);
    return;
  }
  session.token = r.json.token;
  sessionStorage.setItem('kbh-token', session.token);
  enter(r.json);
});

$('logout').addEventListener('click', async () => {
  await call('POST', '/api/logout');
  expired({ error: 'logged out' });
});

async function enter(me) {
  session.user = me.user;
  session.role = me.role;
  $('who').textContent = me.user + ' (' + me.role + ')';
  $('logout').hidden = false;
  $('login-view').hidden = true;
  $('panel-view').hidden = false;
  $('hospital-fields').querySelectorAll('label[for=rq-from], #rq-from, label[for=rq-to], #rq-to')
    .forEach((el) => { el.hidden = session.contract === 'objects'; });
  $('office-fields').hidden = session.contract !== 'objects';
  $('events').replaceChildren();
  await Promise.all([drawWorld(), fillForm()]);
  follow();
  refresh();
  clearInterval(refreshTimer);
  refreshTimer = setInterval(refresh, 2000);
}

// ---- the map

let view = null;

async function drawWorld() {
  const r = await call('GET', '/api/world');
  if (r.status !== 200) return;
  const w = r.json;
  const [x0, y0, x1, y1] = w.bounds;
  const m = 1;
  const labels = 5; // room on the right for the labels of the places at the east wall
  // World y points up, SVG y down: every y is drawn as -y.
  $('map').setAttribute('viewBox', [x0 - m, -(y1 + m), x1 - x0 + 2 * m + labels, y1 - y0 + 2 * m].join(' '));
  const walls = $('walls');
  walls.replaceChildren();
  for (const b of w.walls) {
    const rect = document.createElementNS(SVG, 'rect');
    rect.setAttribute('x', -b.width / 2);
    rect.setAttribute('y', -b.height / 2);
    rect.setAttribute('width', b.width);
    rect.setAttribute('height', b.height);
    rect.setAttribute('transform', `translate(${b.cx} ${-b.cy}) rotate(${-b.yaw_deg})`);
    walls.appendChild(rect);
  }
  const places = $('places');
  places.replaceChildren();
  const labelled = [];
  for (const p of w.places) {
    const g = document.createElementNS(SVG, 'g');
    g.setAttribute('data-place', p.name);
    const c = document.createElementNS(SVG, 'circle');
    c.setAttribute('cx', p.x);
    c.setAttribute('cy', -p.y);
    c.setAttribute('r', 0.22);
    const t = document.createElementNS(SVG, 'text');
    t.setAttribute('x', p.x + 0.3);
    t.setAttribute('y', -p.y - 0.25);
    t.textContent = p.label + (p.id >= 0 ? ' (' + p.id + ')' : '');
    const title = document.createElementNS(SVG, 'title');
    title.textContent = p.name;
    g.append(c, t, title);
    places.appendChild(g);
    // A label over another one helps nobody: keep the first, the place still names itself on hover.
    const box = t.getBBox();
    if (labelled.some((o) => box.x < o.x + o.width && o.x < box.x + box.width && box.y < o.y + o.height
        && o.y < box.y + box.height)) {
      t.remove();
    } else {
      labelled.push(box);
    }
  }
  view = w;
  trail = [];
}

function pose(p) {
  const robot = $('robot');
  robot.dataset.poses = Number(robot.dataset.poses || 0) + 1; // how often the map moved (the test counts it)
  robot.setAttribute('transform', `translate(${p.x} ${-p.y}) rotate(${-p.yaw_deg})`);
  robot.dataset.x = p.x;
  robot.dataset.y = p.y;
  const last = trail[trail.length - 1];
  if (!last || Math.hypot(last[0] - p.x, last[1] - p.y) > 0.05) {
    trail.push([p.x, p.y]);
    if (trail.length > 4000) trail.shift();
    $('trail').setAttribute('points', trail.map(([x, y]) => x + ',' + -y).join(' '));
  }
  $('route').setAttribute('points', (p.route.length ? [[p.x, p.y], ...p.route] : [])
    .map(([x, y]) => x + ',' + -y).join(' '));
  const people = $('people');
  people.replaceChildren(...p.people.map(([x, y]) => {
    const c = document.createElementNS(SVG, 'circle');
    c.setAttribute('cx', x);
    c.setAttribute('cy', -y);
    c.setAttribute('r', 0.25);
    return c;
  }));
  for (const g of $('places').children) {
    g.firstChild.classList.toggle('target', g.dataset.place === p.target);
  }
  showState(p.state);
  $('clock').textContent = clock(p.t);
}

function clock(t) {
  const s = Math.floor(t);
  const two = (n) => String(n).padStart(2, '0');
  return two(Math.floor(s / 3600)) + ':' + two(Math.floor(s / 60) % 60) + ':' + two(s % 60);
}

function showState(state) {
  const el = $('state');
  el.textContent = STATE_WORDS[state] || state;
  el.className = 'state ' + state;
  el.dataset.state = state;
}

// ---- the event stream

function follow() {
  if (events) events.close();
  events = new EventSource('/api/events?pose=1&since=-1&token=' + encodeURIComponent(session.token));
  events.addEventListener('pose', (m) => pose(JSON.parse(m.data)));
  events.addEventListener('event', (m) => {
    const e = JSON.parse(m.data);
    const li = document.createElement('li');
    li.textContent = '[' + e.clock + '] ' + e.text;
    li.dataset.kind = e.kind;
    if (e.request) li.dataset.request = e.request;
    $('events').prepend(li);
    if (e.kind === 'plan') notice(e);
    refreshSoon();
  });
  events.onerror = () => {
    // EventSource reconnects by itself; a session that ended shows at the next call.
  };
}

// A plan event: say which request changed the plan, then why it stands where it does (the Policy-Base's
// explain_plan line for it, fetched with the new plan), else the plan event's own sentence.
let noticeFor = null;
function notice(e) {
  noticeFor = e.request || null;
  const n = $('notice');
  n.textContent = 'The plan changed' + (e.request ? ' with request ' + e.request : '') + ': ' + e.text;
  n.hidden = false;
}

function explainNotice(reasons) {
  if (noticeFor && reasons.has(noticeFor)) {
    $('notice').textContent = 'The plan changed with request ' + noticeFor + ': ' + reasons.get(noticeFor);
    noticeFor = null;
  }
}

let soon = null;
function refreshSoon() {
  clearTimeout(soon);
  soon = setTimeout(refresh, 150);
}

// ---- requests, plan, why

async function refresh() {
  if (!session.user) return;
  const [requests, plan, why, robot] = await Promise.all([call('GET', '/api/requests'), call('GET', '/api/plan'),
    call('GET', '/api/why'), call('GET', '/api/robot')]);
  if (requests.status === 200) showRequests(requests.json);
  showPlan(plan, why);
  if (robot.status === 200) {
    showState(robot.json.state);
    $('doing').textContent = robot.json.activity || '';
  }
}

function showRequests(list) {
  const body = $('requests').tBodies[0];
  body.replaceChildren(...list.slice().reverse().map((q) => {
    const tr = document.createElement('tr');
    tr.dataset.id = q.id;
    tr.dataset.state = q.state;
    const cells = [q.id, q.service, q.requested_by, q.requested_for,
      q.item ? q.item.category + (q.item.confidential ? ', confidential' : '') + (q.item.urgent ? ', urgent' : '')
        : q.from + ' → ' + q.to,
      q.state.replace('_', ' ') + (q.reason ? ' (' + q.reason + ')' : '')];
    cells.forEach((text, i) => {
      const td = document.createElement('td');
      td.textContent = text;
      if (i === 5) td.className = 'state-' + q.state;
      tr.appendChild(td);
    });
    const td = document.createElement('td');
    if (OPEN.has(q.state) && q.may_cancel) { // the server asked the Policy-Base's cancellation policy
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = 'Cancel';
      b.setAttribute('aria-label', 'Cancel request ' + q.id);
      b.addEventListener('click', () => cancel(q.id, b));
      td.appendChild(b);
    }
    tr.appendChild(td);
    return tr;
  }));
}

async function cancel(id, button) {
  button.disabled = true;
  const r = await call('POST', '/api/requests/' + id + '/cancel');
  say(r.status === 200 ? 'request ' + id + ' cancelled' : sentence(r), r.status !== 200);
  refresh();
}

function showPlan(plan, why) {
  const list = $('plan');
  list.replaceChildren();
  if (plan.status !== 200) {
    $('plan-none').textContent = sentence(plan);
    return;
  }
  const reasons = new Map();
  for (const line of (why.status === 200 ? why.json.lines : [])) {
    const m = /^request (\d+)/.exec(line);
    if (m) reasons.set(Number(m[1]), line);
  }
  $('plan-none').textContent = plan.json.order.length ? '' : 'Nothing is planned.';
  explainNotice(reasons);
  for (const id of plan.json.order) {
    const li = document.createElement('li');
    li.dataset.id = id;
    li.append('request ' + id);
    const w = document.createElement('span');
    w.className = 'why';
    w.textContent = reasons.get(id) || '';
    li.appendChild(w);
    list.appendChild(li);
  }
}

// ---- the request form

async function fillForm() {
  const [services, people, places] = await Promise.all([call('GET', '/api/services'), call('GET', '/api/people'),
    call('GET', '/api/places')]);
  const select = $('rq-service');
  select.replaceChildren(...(services.status === 200 ? services.json : []).map((s) => {
    const o = document.createElement('option');
    o.value = s.service;
    o.textContent = s.words + ' (' + s.service + ')';
    return o;
  }));
  // The office's object categories are the Task-Procedure Base's (object_category/1), sent with its service.
  $('categories-list').replaceChildren(...(services.status === 200 ? services.json : []).flatMap((s) => s.categories || [])
    .map((c) => {
      const o = document.createElement('option');
      o.value = c;
      return o;
    }));
  $('people-list').replaceChildren(...(people.status === 200 ? people.json : []).map((p) => {
    const o = document.createElement('option');
    o.value = p.id;
    o.label = p.description;
    return o;
  }));
  $('places-list').replaceChildren(...(places.status === 200 ? places.json : []).map((p) => {
    const o = document.createElement('option');
    o.value = p.name;
    o.label = p.label;
    return o;
  }));
}

let submitting = false;
$('request-form').addEventListener('submit', async (e) => {
  e.preventDefault();
  if (submitting) return; // a double click sends one request
  submitting = true;
  const button = $('rq-submit');
  button.disabled = true;
  $('rq-error').textContent = '';
  $('rq-done').textContent = '';
  const body = { service: $('rq-service').value, for: $('rq-for').value.trim() };
  if (session.contract === 'objects') {
    body.item = { category: $('rq-category').value.trim(), confidential: $('rq-confidential').checked,
      urgent: $('rq-urgent').checked };
  } else {
    body.from = $('rq-from').value.trim();
    body.to = $('rq-to').value.trim();
  }
  const r = await call('POST', '/api/requests', body);
  submitting = false;
  button.disabled = false;
  if (r.status === 201) {
    $('rq-done').textContent = 'request ' + r.json.id + ' accepted';
    refresh();
  } else {
    $('rq-error').textContent = sentence(r);
  }
});

// ---- the Executive Supervisor's buttons and the brake

function say(text, isError) {
  const el = $('cmd-said');
  el.textContent = text;
  el.className = isError ? 'error' : 'said';
}

async function command(name) {
  if (!session.user) {
    say('log in first: the robot obeys logged-in users only', true);
    showLogin('log in first: the robot obeys logged-in users only');
    return;
  }
  const r = await call('POST', '/api/robot/' + name);
  if (r.status === 200) {
    showState(r.json.state);
    say(r.json.message, !r.json.done);
  } else {
    say(sentence(r), true);
  }
  refresh();
}

$('brake').addEventListener('click', () => command('brake'));
$('release').addEventListener('click', () => command('release'));
$('cmd-schedule').addEventListener('click', () => command('schedule'));
$('cmd-start').addEventListener('click', () => command('start'));
$('cmd-stop').addEventListener('click', () => command('stop'));

document.addEventListener('keydown', (e) => {
  const typing = /^(INPUT|SELECT|TEXTAREA)$/.test(document.activeElement.tagName);
  // Escape brakes from anywhere; Space does too unless it types a space or presses the focused button.
  if (e.key === 'Escape' || (e.key === ' ' && !typing && document.activeElement.tagName !== 'BUTTON')) {
    e.preventDefault();
    command('brake');
  }
});

start();
