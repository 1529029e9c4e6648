'use strict';
// The KBH web HRI panel: plain JavaScript over kbh serve's API (docs/openapi.yaml).
// Everything shown comes from the server: the services a user may ask for, the actions they may take, the
// people and places, the plan and its why, the refusal sentences. The page decides nothing of its own.

const $ = (id) => document.getElementById(id);
const OPEN = new Set(['accepted', 'scheduled', 'in_service']);
const COMMAND_BUTTONS = ['schedule', 'start', 'stop'];

const session = { token: sessionStorage.getItem('kbh-token'), user: null, role: null, setting: null,
  form: null, may: new Set(), started: false };
let events = null;
let requestsShown = [];   // the last list of GET /api/requests, for the plan's lines and leaving the page
let confirming = null;    // the request whose Cancel waits for a Yes or a No
let rowsDrawn = null;     // what the rows of the requests show now, so that an unchanged list is not redrawn
let planSpoken = null;    // the plan order last announced ("3,1,2"); null until the first plan after log-in
/** The refresh asked for after an event, 150 ms on, so that a burst of events asks once. */
let soon = null;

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
  wireZoom();
  const health = await call('GET', '/api/health');
  if (health.json && health.json.setting) {
    session.setting = health.json.setting;
    // How the setting's folder names the place (kbh_setting.P's setting_title/1), e.g. "the care home".
    $('setting-name').textContent = '— ' + (health.json.title || session.setting);
  }
  if (session.token && await enterAsMe()) return;
  showLogin();
}

/** @return true when the token is good: the panel of its user is shown */
async function enterAsMe() {
  const me = await call('GET', '/api/me');
  if (me.status !== 200) return false;
  await enter(me.json);
  return true;
}

function showLogin(message) {
  clearPanel();
  $('panel-view').hidden = true;
  $('login-view').hidden = false;
  $('logout').hidden = true;
  $('release').hidden = true;
  $('who').textContent = '';
  $('login-error').textContent = message || '';
  $('login-user').focus();
}

/** Empties what the last user saw, so that the next one to log in never sees it, even for a moment. */
function clearPanel() {
  clearTimeout(soon);
  requestsShown = [];
  rowsDrawn = null;
  confirming = null;
  planSpoken = null;
  for (const id of ['plan', 'events']) $(id).replaceChildren();
  $('requests').tBodies[0].replaceChildren();
  for (const id of ['cmd-said', 'rq-error', 'rq-done', 'plan-said', 'plan-none', 'doing', 'clock']) {
    $(id).textContent = '';
  }
  $('notice').hidden = true;
}

function expired(json) {
  session.user = null;
  session.token = null;
  session.may = new Set();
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
  $('login-secret').value = '';
  if (r.status === 200) {
    session.token = r.json.token;
    sessionStorage.setItem('kbh-token', session.token);
    if (!await enterAsMe()) $('login-error').textContent = 'logged in, but the server does not say who you are';
  } else {
    $('login-error').textContent = sentence(r);
  }
  button.disabled = false;
});

$('logout').addEventListener('click', async () => {
  await call('POST', '/api/logout');
  expired({ error: 'logged out' });
});

async function enter(me) {
  session.user = me.user;
  session.role = me.role;
  session.may = new Set(me.may || []);
  clearPanel(); // a "log in first" or an old refusal no longer applies
  $('login-error').textContent = '';
  $('who').textContent = me.user + ' (' + me.role + ')';
  $('logout').hidden = false;
  $('login-view').hidden = true;
  $('panel-view').hidden = false;
  offerWhatIsAllowed();
  const form = await call('GET', '/api/form');
  session.form = form.status === 200 ? form.json : { fields: [], flags: [], fixed: {}, requesters: [] };
  $('col-what').textContent = hasSlot('category') ? 'Object' : 'From → To';
  await Promise.all([drawWorld(), fillForm()]);
  follow();
  refresh(); // then only when an event says something changed, or after this panel's own action: no polling
}

/** Shows only the controls of the actions the access policy lets this user take (GET /api/me's "may"). */
function offerWhatIsAllowed() {
  const may = session.may;
  $('release').hidden = !may.has('release');
  COMMAND_BUTTONS.forEach((c) => { $('cmd-' + c).hidden = !may.has(c); });
  $('commands-card').hidden = !COMMAND_BUTTONS.some((c) => may.has(c));
  $('request-card').hidden = !may.has('request');
  $('plan-card').hidden = !may.has('see_plan');
}

// ---- the map (map.js draws it)

async function drawWorld() {
  const r = await call('GET', '/api/world');
  if (r.status === 200) drawFloor(r.json);
}

/** The robots and their states as the last pose event gave them, to see when one changed. */
let robotsPosed = '';

function pose(p) {
  drawPose(p);
  const robots = p.robots || [p];
  drawFleet(robots, servingByRobot());
  showState(fleetState(robots), robots.some((r) => r.service_started));
  $('clock').textContent = clock(p.t);
  // A robot that came, went or changed state without an event on this stream (another process's robot, on a shared
  // database): the lists are read again. Poses alone ask for nothing.
  const posed = JSON.stringify(robots.map((r) => [r.name, r.state, r.service_started]));
  if (robotsPosed && posed !== robotsPosed) refreshSoon();
  robotsPosed = posed;
}

/** @return one word for every robot: braked when all are, in service when any is, else idle (as the server says) */
function fleetState(robots) {
  if (robots.every((r) => r.state === 'BRAKED')) return 'BRAKED';
  return robots.some((r) => r.state === 'IN_SERVICE') ? 'IN_SERVICE' : 'IDLE';
}

/** @return the request each robot serves now, by robot name, as far as this user's list shows it */
function servingByRobot() {
  const m = new Map();
  for (const q of requestsShown) if (q.robot && q.state === 'in_service') m.set(q.robot, q.id);
  return m;
}

// ---- a fleet's robots, each with a brake of its own

function showRobots(robots) {
  session.fleet = robots.length > 1;
  $('robots-card').hidden = !session.fleet;
  // A robot of a shared database whose process has not yet heard of the others lists itself alone; its requests say
  // which robot holds them.
  $('col-robot').hidden = !session.fleet && !requestsShown.some((q) => q.robot);
  if (!session.fleet) return;
  const list = $('robots');
  const drawn = JSON.stringify([session.user, session.may.has('release'),
    robots.map((r) => [r.name, r.state, r.service_started, r.activity])]);
  if (list.dataset.drawn === drawn) return; // redrawn under a pointer, a button loses its click
  list.dataset.drawn = drawn;
  list.replaceChildren(...robots.map((r) => {
    const li = document.createElement('li');
    li.dataset.robot = r.name;
    li.dataset.state = r.state;
    const name = document.createElement('span');
    name.className = 'name';
    name.textContent = r.name;
    const state = document.createElement('span');
    state.className = 'state ' + r.state;
    state.textContent = stateWords(r.state, r.service_started);
    const doing = document.createElement('span');
    doing.className = 'doing';
    doing.textContent = r.activity || '';
    li.append(name, state, doing);
    if (r.state !== 'BRAKED') {
      li.appendChild(button('Brake ' + r.name, 'brake-' + r.name, 'Brake ' + r.name + ' only; the fleet hands on'
        + ' what it holds', () => robotCommand(r.name, 'brake')));
    } else if (session.may.has('release')) {
      li.appendChild(button('Release ' + r.name, 'release-' + r.name, 'Release the brake of ' + r.name,
        () => robotCommand(r.name, 'release')));
    }
    return li;
  }));
}

async function robotCommand(name, what) {
  const r = await call('POST', '/api/robots/' + encodeURIComponent(name) + '/' + what);
  const el = $('robots-said');
  el.textContent = r.status === 200 ? r.json.message : sentence(r);
  el.className = r.status === 200 && r.json.done ? 'said' : 'error';
  refresh();
}

function clock(t) {
  const s = Math.floor(t);
  const two = (n) => String(n).padStart(2, '0');
  return two(Math.floor(s / 3600)) + ':' + two(Math.floor(s / 60) % 60) + ':' + two(s % 60);
}

/** @return what the robot does, in words, from the supervisor's state and whether Start Service was given */
function stateWords(state, started) {
  if (state === 'BRAKED') return 'Braked';
  if (state === 'IDLE') return 'Idle';
  if (state === 'IN_SERVICE') return started ? 'In service' : 'Waiting for Start';
  return state;
}

/** @param started whether Start Service was given; undefined when the answer does not say (a command's reply) */
function showState(state, started) {
  if (started !== undefined) session.started = started;
  const el = $('state');
  const words = stateWords(state, session.started);
  if (el.textContent !== words) el.textContent = words; // a live region: speak only when it changes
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
  // Something this user may not read about happened (a plan about another person's request may schedule theirs).
  events.addEventListener('changed', () => refreshSoon());
  // A connection made again after a break: what changed meanwhile may have been said before the events resume.
  events.onopen = () => refreshSoon();
  events.onerror = () => {
    // EventSource reconnects by itself; when it gives up (the server refused it: the session ended), the next
    // call says so and shows the log-in, as the panel no longer polls.
    if (events.readyState === EventSource.CLOSED) refresh();
  };
}

// A plan event: say which request changed the plan, then why it stands where it does (the Policy-Base's
// lines about it, fetched with the new plan), else the plan event's own sentence.
let noticeFor = null;
function notice(e) {
  noticeFor = e.request || null;
  const n = $('notice');
  n.textContent = 'The plan changed' + (e.request ? ' with request ' + e.request : '') + ': ' + e.text;
  n.hidden = false;
}

function explainNotice(reasons) {
  const lines = noticeFor && reasons.get(noticeFor);
  if (lines && lines.length) {
    $('notice').textContent = 'The plan changed with request ' + noticeFor + ': ' + lines.join(' ');
    noticeFor = null;
  }
}

function refreshSoon() {
  clearTimeout(soon);
  soon = setTimeout(refresh, 150);
}

// ---- requests, plan, why

async function refresh() {
  if (!session.user) return;
  const planned = session.may.has('see_plan'); // the plan names every patient: not asked for who may not see it
  const [requests, plan, why, robots] = await Promise.all([call('GET', '/api/requests'),
    planned ? call('GET', '/api/plan') : null, planned ? call('GET', '/api/why') : null, call('GET', '/api/robots')]);
  if (!session.user) return; // logged out while the answers came
  if (robots.status === 200) showRobots(robots.json);
  if (requests.status === 200) showRequests(requests.json);
  if (plan) showPlan(plan, why);
  if (robots.status === 200) {
    const all = robots.json;
    showState(fleetState(all), all.some((r) => r.service_started));
    $('doing').textContent = all.length > 1 ? all.map((r) => r.name + ': ' + (r.activity || '')).join('; ')
      : all[0].activity || '';
  }
  $('plan').dataset.refreshes = Number($('plan').dataset.refreshes || 0) + 1; // tests wait on it, not on a clock
}

function showRequests(list) {
  requestsShown = list;
  if (confirming !== null && !list.some((q) => q.id === confirming && OPEN.has(q.state) && q.may_cancel)) {
    confirming = null; // served, cancelled elsewhere, or no longer ours to cancel: nothing left to confirm
  }
  // Rows drawn anew under a pointer lose its click: draw them only when something in them changed.
  const drawn = JSON.stringify(list) + '|' + confirming + '|' + $('col-robot').hidden;
  if (drawn === rowsDrawn) return;
  rowsDrawn = drawn;
  const focused = document.activeElement && document.activeElement.dataset.key;
  const body = $('requests').tBodies[0];
  body.replaceChildren(...list.slice().reverse().map(requestRow));
  // The rows are drawn anew: keep the keyboard where it was.
  const again = focused && body.querySelector('[data-key="' + focused + '"]');
  if (again) again.focus();
}

function requestRow(q) {
  const tr = document.createElement('tr');
  tr.dataset.id = q.id;
  tr.dataset.state = q.state;
  const cells = [q.id, q.service, q.requested_by, q.requested_for, itemOrRoute(q),
    q.state.replace('_', ' ') + (q.reason ? ' (' + q.reason + ')' : '')];
  if (!$('col-robot').hidden) cells.push(q.robot || (OPEN.has(q.state) ? 'waits for a robot' : '—'));
  cells.forEach((text, i) => {
    const td = document.createElement('td');
    td.textContent = text;
    if (i === 5) td.className = 'state-' + q.state;
    tr.appendChild(td);
  });
  const td = document.createElement('td');
  if (OPEN.has(q.state) && q.may_cancel) { // the server asked the Policy-Base's cancellation policy
    td.appendChild(confirming === q.id ? cancelQuestion(q.id) : cancelButton(q.id));
  }
  tr.appendChild(td);
  return tr;
}

function itemOrRoute(q) {
  return q.item ? q.item.category + (q.item.confidential ? ', confidential' : '') + (q.item.urgent ? ', urgent' : '')
    : q.from + ' → ' + q.to;
}

function button(text, key, label, onClick) {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  b.dataset.key = key;
  if (label) b.setAttribute('aria-label', label);
  b.addEventListener('click', onClick);
  return b;
}

function cancelButton(id) {
  return button('Cancel', 'cancel-' + id, 'Cancel request ' + id, () => {
    confirming = id;
    showRequests(requestsShown);
    $('requests').querySelector('[data-key="no-' + id + '"]').focus(); // the safe answer is the one at hand
  });
}

/** Cancelling cannot be undone: the row asks first, "Cancel request 3? Yes / No". */
function cancelQuestion(id) {
  const span = document.createElement('span');
  span.className = 'confirm';
  span.setAttribute('role', 'group');
  span.setAttribute('aria-label', 'Cancel request ' + id + '?');
  const ask = document.createElement('span');
  ask.textContent = 'Cancel request ' + id + '?';
  const yes = button('Yes', 'yes-' + id, 'Yes, cancel request ' + id, (e) => {
    confirming = null;
    cancel(id, e.currentTarget);
  });
  const no = button('No', 'no-' + id, 'No, keep request ' + id, () => {
    confirming = null;
    showRequests(requestsShown);
    $('requests').querySelector('[data-key="cancel-' + id + '"]').focus();
  });
  span.append(ask, yes, no);
  return span;
}

async function cancel(id, button) {
  button.disabled = true;
  const r = await call('POST', '/api/requests/' + id + '/cancel');
  say(r.status === 200 ? 'request ' + id + ' cancelled' : sentence(r), r.status !== 200);
  refresh();
}

/** @return the Policy-Base's lines about each planned request, by id (GET /api/why's "about") */
function reasonsOf(why) {
  const reasons = new Map();
  for (const a of (why && why.status === 200 && why.json.about) || []) reasons.set(a.request, a.lines);
  return reasons;
}

function showPlan(plan, why) {
  const list = $('plan');
  list.replaceChildren();
  if (plan.status !== 200) {
    $('plan-none').textContent = sentence(plan);
    return;
  }
  const order = plan.json.order;
  const robotOf = new Map();
  for (const r of plan.json.robots || []) for (const id of r.order) robotOf.set(id, r.robot);
  const reasons = reasonsOf(why);
  $('plan-none').textContent = order.length ? '' : 'Nothing is planned.';
  explainNotice(reasons);
  announcePlan(order);
  for (const id of order) list.appendChild(planStep(id, reasons.get(id) || [], robotOf.get(id)));
}

function planStep(id, lines, robot) {
  const li = document.createElement('li');
  li.dataset.id = id;
  const name = document.createElement('strong');
  name.textContent = 'request ' + id + (robot ? ' (' + robot + ')' : '');
  li.appendChild(name);
  const q = requestsShown.find((r) => r.id === id);
  if (q) {
    const what = document.createElement('span');
    what.className = 'what';
    what.textContent = ' — ' + q.service + ' for ' + q.requested_for + ', ' + itemOrRoute(q);
    li.appendChild(what);
  }
  for (const line of lines) {
    const w = document.createElement('span');
    w.className = 'why';
    w.textContent = line;
    li.appendChild(w);
  }
  return li;
}

/** Says the new order in the plan's live region, once per change (not at every refresh, not at log-in). */
function announcePlan(order) {
  const key = order.join(',');
  if (planSpoken === null || planSpoken === key) {
    planSpoken = key;
    return;
  }
  planSpoken = key;
  $('plan-said').textContent = order.length
    ? 'New order: ' + order.map((id) => 'request ' + id).join(', then ') + '.'
    : 'Nothing is planned now.';
}

// ---- the request form

function hasSlot(slot) {
  return session.form.fields.some((f) => f.slot === slot);
}

/** The request form, field by field as the setting contract's form/1 lays it out (GET /api/form). */
function drawForm() {
  const parts = [];
  for (const f of session.form.fields) {
    const label = document.createElement('label');
    label.htmlFor = 'rq-' + f.slot;
    label.textContent = f.word.charAt(0) + f.word.slice(1).toLowerCase();
    let input;
    if (f.values === 'services') {
      input = document.createElement('select');
    } else {
      input = document.createElement('input');
      input.setAttribute('list', f.values === 'places' ? 'places-list'
        : f.values === 'choices' ? 'choices-' + f.slot : 'people-list');
      input.autocomplete = 'off';
    }
    input.id = 'rq-' + f.slot;
    input.name = f.slot;
    input.title = f.help;
    parts.push(label, input);
    if (f.values === 'choices') {
      const list = document.createElement('datalist');
      list.id = 'choices-' + f.slot;
      list.replaceChildren(...f.choices.map((c) => option(c)));
      parts.push(list);
    }
  }
  for (const f of session.form.flags) {
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.id = 'rq-' + f.slot;
    box.title = f.help;
    label.append(box, ' ' + f.slot);
    parts.push(label);
  }
  $('form-fields').replaceChildren(...parts);
}

async function fillForm() {
  if (!session.may.has('request')) return;
  drawForm();
  const [services, people, places] = await Promise.all([call('GET', '/api/services'), call('GET', '/api/people'),
    call('GET', '/api/places')]);
  const offered = services.status === 200 ? services.json : [];
  if ($('rq-service')) {
    $('rq-service').replaceChildren(...offered.map((s) => option(s.service, s.words + ' (' + s.service + ')')));
  }
  // The receivers of a desk's form are the people but who enter requests there (the office's secretary).
  const receivers = session.form.fields.some((f) => f.values === 'receivers');
  $('people-list').replaceChildren(...(people.status === 200 ? people.json : [])
    .filter((p) => !receivers || !session.form.requesters.includes(p.id))
    .map((p) => option(p.id, undefined, p.description)));
  $('places-list').replaceChildren(...(places.status === 200 ? places.json : [])
    .map((p) => option(p.name, undefined, p.label)));
}

function option(value, text, label) {
  const o = document.createElement('option');
  o.value = value;
  if (text !== undefined) o.textContent = text;
  if (label !== undefined) o.label = label;
  return o;
}

// A sentence about the last form no longer applies once the form is changed.
$('request-form').addEventListener('input', () => {
  $('rq-error').textContent = '';
  $('rq-done').textContent = '';
});

let submitting = false;
$('request-form').addEventListener('submit', async (e) => {
  e.preventDefault();
  if (submitting) return; // a double click sends one request
  submitting = true;
  const button = $('rq-submit');
  button.disabled = true;
  $('rq-error').textContent = '';
  $('rq-done').textContent = '';
  const r = await call('POST', '/api/requests', requestBody());
  submitting = false;
  button.disabled = false;
  if (r.status === 201) {
    $('rq-done').textContent = 'request ' + r.json.id + ' accepted';
    refresh();
  } else {
    $('rq-error').textContent = sentence(r);
  }
});

function requestBody() {
  const body = { ...session.form.fixed };
  for (const f of session.form.fields) {
    if (f.slot !== 'category') body[f.slot] = $('rq-' + f.slot).value.trim();
  }
  if (hasSlot('category')) {
    body.item = { category: $('rq-category').value.trim() };
    for (const f of session.form.flags) body.item[f.slot] = $('rq-' + f.slot).checked;
  }
  return body;
}

// ---- the Executive Supervisor's buttons and the brake

function say(text, isError) {
  const el = $('cmd-said');
  el.textContent = text;
  el.className = isError ? 'error' : 'said';
}

async function command(name) {
  if (!session.user) {
    showLogin('log in first: the robot obeys logged-in users only');
    return;
  }
  const r = await call('POST', '/api/robot/' + name);
  if (r.status === 200) {
    showState(r.json.state, name === 'start' && r.json.done ? true : undefined);
    say(r.json.message, !r.json.done);
  } else {
    say(sentence(r), true);
  }
  refresh();
}

$('brake').addEventListener('click', () => command('brake'));
$('release').addEventListener('click', () => command('release'));
COMMAND_BUTTONS.forEach((c) => $('cmd-' + c).addEventListener('click', () => command(c)));

document.addEventListener('keydown', (e) => {
  const typing = /^(INPUT|SELECT|TEXTAREA)$/.test(document.activeElement.tagName);
  // Escape brakes from anywhere; Space does too unless it types a space or presses the focused button.
  if (e.key === 'Escape' || (e.key === ' ' && !typing && document.activeElement.tagName !== 'BUTTON')) {
    e.preventDefault();
    command('brake');
  }
});

// Leaving the page while requests of this user are still to be served: the browser asks first. The robot goes
// on serving them, but whoever leaves no longer sees their hand-overs and refusals.
window.addEventListener('beforeunload', (e) => {
  if (session.user && requestsShown.some((q) => OPEN.has(q.state) && q.requested_by === session.user)) {
    e.preventDefault();
    e.returnValue = '';
  }
});

start();
