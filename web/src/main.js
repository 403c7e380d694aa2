// The page of `hexapose serve` (docs/serve.md). One WebSocket to the server that served this
// page: `hello` (the robot: URDF, joint limits, speed limits, config) then `state` frames;
// commands go back as small JSON messages. Two modes: live (the controller and the simulated
// or real robot) and kinematics only (each pose is solved by `Robot.solve` on the server; the
// view shows the result and where each contact has rolled to).
// `window.hexapose` holds what the page last drew, for the browser tests and the benchmark.
import { Scene } from './scene.js';
import { DriveInput } from './drive.js';
import { Plots, tickLabels } from './plots.js';
import { Control, DRIVING, socketUrl } from './control.js';
import { PostureControls } from './posture.js';

const $ = (id) => document.getElementById(id);
const DEG = Math.PI / 180;
const ANGLE_NAMES = { ypr: ['yaw', 'pitch', 'roll'], paper: ['heading', 'roll', 'pitch'] };

const page = window.hexapose = {
  connected: false, hello: null, frame: null, solved: null, frames: 0, fps: 0, messages: [],
  mode: 'live', velocitySent: [], latencies: [], drawn: 0, paused: false, fixedResolution: false,
  control: null,
};

const scene = new Scene($('scene'));
page.scene = scene; // the browser tests hide the robot to see that it was drawn
page.tickLabels = tickLabels; // and read the plots' tick labels
const plots = new Plots($('plot-attitude'), $('plot-loads'));
const posture = new PostureControls($);
page.posture = posture; // the browser tests read the ranges the sliders were given
let ws = null;
let seq = 0;
let lastAxes = [0, 0, 0];
let pressAt = null; // when a drive input last went from rest to moving (latency)
const sentWall = new Map(); // velocity message seq -> Date.now() when sent
let velocitySeq = 0;

// who drives: a watching tab does not send driving commands (control.js); the button takes over
const control = new Control($('panel'), () => send({ type: 'take_control' }));

// false when not sent: disconnected, or a driving command while another tab drives
function send(msg) {
  if (DRIVING.has(msg.type) && control.watching) { control.refused(); return false; }
  if (!ws || ws.readyState !== WebSocket.OPEN) return false;
  ws.send(JSON.stringify(msg));
  return true;
}
page.send = send; // the browser tests send what an old page could (a pose beyond the sliders)

function say(level, text) {
  page.messages.push({ level, text });
  const li = document.createElement('li');
  li.className = level; li.textContent = text;
  const ul = $('messages');
  ul.prepend(li);
  while (ul.children.length > 12) ul.lastChild.remove();
}

// --- connection -------------------------------------------------------------------------

function connect() {
  ws = new WebSocket(socketUrl());
  ws.onopen = () => { page.connected = true; };
  ws.onclose = () => {
    if (page.connected) say('error', 'connection to the server lost: retrying every second');
    page.connected = false;
    page.control = null; control.update(null);
    $('status').classList.add('down');
    $('status').textContent = 'disconnected: retrying';
    setTimeout(connect, 1000);
  };
  ws.onmessage = (ev) => {
    let msg;
    try { msg = JSON.parse(ev.data); } catch (e) { say('error', `bad message from the server: ${e}`); return; }
    try { handle(msg); } catch (e) { say('error', `page error: ${e.message}`); console.warn(e); }
  };
}

function handle(msg) {
  switch (msg.type) {
    case 'hello': onHello(msg); break;
    case 'state': onState(msg); break;
    case 'solved': onSolved(msg); break;
    case 'config': applyConfig(msg.config); break;
    case 'control': page.control = msg; control.update(msg); break;
    case 'message': say(msg.level, msg.text); break;
    case 'recorded': $('record').classList.remove('on'); $('record').textContent = '\u25cf record'; break;
    default: break;
  }
}

function onHello(h) {
  const first = !page.hello;
  page.hello = h;
  $('status').classList.remove('down');
  if (first) {
    scene.setRobot(h);
    scene.setGround(h.ground);
    buildJointTable(h);
    plots.setLegs(h.leg_names);
    setupControls(h);
  }
  $('robot-name').textContent = h.robot;
  applyConfig(h.config);
  for (const m of h.messages || []) say(m.level, m.text);
  if (h.config.body === 'none') setMode('kinematics', true);
  else if (page.mode === 'kinematics') requestSolve();
}

function applyConfig(c) {
  const old = page.config;
  page.config = c;
  $('body-kind').textContent = (c.body === 'none' ? 'kinematics only' : c.body === 'sim' ? 'simulated' : 'real robot')
    + (c.loads && c.body !== 'none' ? ", feet's loads" : '');
  if (page.mode === 'live') $('correction').value = c.correction;
  $('gait').value = c.gait;
  $('level').checked = !!c.level;
  applyGaitLimits(c);
  // a new controller (its loop's time starts again): the plots too; a live gait change keeps them
  if (!old || old.correction !== c.correction || old.level !== c.level || old.duty !== c.duty) plots.reset();
  applyRanges();
}

// the pose sliders span what the robot reaches with the correction in use (posture.js)
function applyRanges() {
  if (!page.hello || !page.config) return;
  const correction = page.mode === 'kinematics' ? $('correction').value : page.config.correction;
  posture.apply(page.hello, correction, ANGLE_NAMES[$('convention').value]);
  showPoseValues();
}

// the commanded posture by the controller's axes (m, rad), for the limit labels
function commandedAxes() {
  const p = currentPose(), names = ANGLE_NAMES[p.convention], out = { x: p.x, y: p.y, height: p.height };
  names.forEach((n, i) => { out[n === 'heading' ? 'yaw' : n] = p.angles_deg[i] * DEG; });
  return out;
}

// --- live state -------------------------------------------------------------------------

let textAt = -1e9, lastClampCount = 0;
function onState(f) {
  page.frame = f;
  page.frames += 1;
  if (pressAt !== null && (f.velocity[0] !== 0 || f.velocity[1] !== 0 || f.velocity[2] !== 0)) {
    // where the time went (wall clocks of this machine: the page's Date.now, the server's time.time)
    const sent = sentWall.get(f.ack), now = Date.now();
    page.latencies.push({
      press_to_frame_ms: performance.now() - pressAt,
      page_to_server_ms: sent !== undefined ? f.ack_received_wall * 1000 - sent : null,
      server_to_tick_ms: (f.ack_applied_wall - f.ack_received_wall) * 1000,
      tick_to_publish_ms: (f.sent_wall - f.ack_applied_wall) * 1000,
      publish_to_web_thread_ms: (f.web_wall - f.sent_wall) * 1000,
      web_thread_to_page_ms: now - f.web_wall * 1000,
    });
    pressAt = null;
  }
  plots.push(f);
  if (page.mode !== 'live') { showStatus(f); return; } // the robot below lives on: said, not drawn
  posture.show(f, commandedAxes());
  scene.setBody(f.shown);
  scene.setContacts(f.contacts, f.in_stance);
  scene.setSupport(f.support, f.cog);
  scene.setRolled(null);
  dirty = true;
  // the words and numbers at 10 Hz: the view takes every frame, text changes faster are not read
  const now = performance.now();
  if (now - textAt < 100 && f.clamps.length === lastClampCount) return;
  textAt = now; lastClampCount = f.clamps.length;
  fillJointTable(f.joints);
  const words = f.clamp_words.length ? f.clamp_words.map((w) => `<p>${escapeHtml(w)}</p>`).join('')
    : '<p class="ok">ok: the command is followed</p>';
  if ($('clamps').dataset.words !== words) { $('clamps').innerHTML = words; $('clamps').dataset.words = words; }
  showStatus(f);
}

// the status box at 10 Hz in both modes: the live robot's time, velocity, body and margin (in
// the kinematics mode it keeps running under the solved pose the view shows), and the solve's
let statusAt = -1e9;
function showStatus(f) {
  const now = performance.now();
  if (now - statusAt < 100) return;
  statusAt = now;
  const lines = [];
  if (f) {
    const v = f.velocity, p = f.body.p;
    lines.push(`t ${f.t.toFixed(2)} s  v ${v[0].toFixed(3)} ${v[1].toFixed(3)} m/s ${(v[2] / DEG).toFixed(1)} deg/s`,
      `body ${p[0].toFixed(3)} ${p[1].toFixed(3)} ${p[2].toFixed(3)} m  ${f.body.heading_deg.toFixed(1)} deg`,
      `margin ${(f.margin * 1000).toFixed(1)} mm  ${f.walking ? 'walking' : 'standing'}` +
      (f.recording ? '  \u25cf REC' : '') + levellingLine(f.levelling) +
      (f.step_refused ? `\nSTEP REFUSED: ${f.step_refused}` : ''));
  }
  if (page.mode === 'kinematics') {
    const s = page.solved, pose = currentPose();
    lines.push(`kinematics: ${page.solveError ? 'cannot solve this pose' : s ? `solved (${s.correction})` : 'solving'}` +
      `  height ${(pose.height * 1000).toFixed(0)} mm` +
      (s && !page.solveError ? `  rolled <= ${Math.max(...s.rolled_mm).toFixed(1)} mm` : '') +
      (f ? '\n(the live robot above is not drawn)' : ''));
  }
  $('status').textContent = lines.join('\n');
  page.statusUpdates = (page.statusUpdates || 0) + 1;
}

// levelling's state (null when off): the correction to the ground the feet stand on, the
// bound it is held within (about that ground), and the ground's tilt in the heading frame
function levellingLine(lv) {
  if (!lv) return '';
  const r = lv.relative_deg, a = lv.anchor_deg, b = lv.max_correction_deg;
  const at = Math.max(Math.abs(r[0]), Math.abs(r[1])) >= b - 1e-9;
  return `\nlevelling roll ${r[0].toFixed(1)} pitch ${r[1].toFixed(1)} deg to the ground ` +
    `(bound \u00b1${b.toFixed(1)}${at ? ', AT BOUND' : ''}), ground ${a[0].toFixed(1)} ${a[1].toFixed(1)} deg`;
}

function onSolved(s) {
  if (page.mode !== 'kinematics') return;
  if (s.error) {
    // the robot holds the last pose that could be solved
    $('clamps').innerHTML = `<p>${escapeHtml(`cannot solve this pose (${s.correction || ''}): ${s.error}; holding the last solved pose`)}</p>`;
    $('clamps').dataset.words = '';
    page.solveError = s.error;
    statusAt = -1e9; showStatus(page.mode === 'kinematics' ? page.frame : null);
    return;
  }
  page.solveError = null;
  page.solved = s;
  scene.setBody(s.shown);
  scene.setContacts(s.contacts, null);
  scene.setSupport(null, s.cog);
  scene.setRolled(s.footholds, s.contacts);
  dirty = true;
  fillJointTable(s.joints);
  const rolled = s.rolled_mm.map((r, i) => `${page.hello.leg_names[i]}: ${r.toFixed(1)}`).join('  ');
  $('clamps').innerHTML = `<p class="ok">solved with ${escapeHtml(s.correction)}; contacts rolled (mm) ${escapeHtml(rolled)}</p>`;
  $('clamps').dataset.words = '';
  statusAt = -1e9; showStatus(page.frame);
}

function escapeHtml(s) {
  return String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
}

// --- joint table ------------------------------------------------------------------------

function buildJointTable(h) {
  const body = $('joints').querySelector('tbody');
  body.textContent = '';
  h.leg_names.forEach((leg, i) => {
    const tr = document.createElement('tr');
    tr.innerHTML = `<th>${escapeHtml(leg)}</th>` + [0, 1, 2].map((j) => {
      const k = 3 * i + j, [lo, hi] = h.joint_limits[k];
      return `<td data-joint="${k}" title="${h.joint_names[k]}: limits ${(lo / DEG).toFixed(1)} to ${(hi / DEG).toFixed(1)} deg">` +
        `<span>-</span><div class="bar"><i></i></div></td>`;
    }).join('');
    body.appendChild(tr);
  });
}

function fillJointTable(q) {
  const h = page.hello;
  const cells = $('joints').querySelectorAll('td[data-joint]');
  cells.forEach((td) => {
    const k = +td.dataset.joint, v = q[k], [lo, hi] = h.joint_limits[k];
    td.dataset.rad = String(v);
    td.firstChild.textContent = (v / DEG).toFixed(1);
    const share = (v - lo) / (hi - lo);
    td.querySelector('i').style.left = `${Math.max(0, Math.min(1, share)) * 100}%`;
    const edge = Math.min(v - lo, hi - v);
    td.className = edge <= 1e-6 ? 'at' : edge < 3 * DEG ? 'near' : '';
  });
}

// --- controls ---------------------------------------------------------------------------

const poseIds = ['pose-x', 'pose-y', 'pose-z', 'pose-a0', 'pose-a1', 'pose-a2'];

function setupControls(h) {
  const off = Math.round(h.max_offset * 1000);
  for (const id of ['pose-x', 'pose-y']) { $(id).min = -off; $(id).max = off; $(id).value = 0; }
  const z0 = Math.round(h.stance.p[2] * 1000);
  $('pose-z').min = Math.round(h.height_range[0] * 1000);
  $('pose-z').max = Math.round(h.height_range[1] * 1000);
  $('pose-z').value = z0;
  const tilt = Math.round(h.max_tilt / DEG);
  for (const id of ['pose-a0', 'pose-a1', 'pose-a2']) { $(id).min = -tilt; $(id).max = tilt; }
  $('correction').innerHTML = h.corrections.map((c) => `<option>${c}</option>`).join('');
  $('gait').innerHTML = h.gaits.map((g) => `<option>${g}</option>`).join('');
  for (const id of poseIds) $(id).addEventListener('input', poseChanged);
  $('convention').addEventListener('change', () => { labelAngles(); applyRanges(); poseChanged(); });
  $('centre').addEventListener('click', () => {
    $('pose-x').value = 0; $('pose-y').value = 0; $('pose-z').value = z0;
    for (const id of ['pose-a0', 'pose-a1', 'pose-a2']) $(id).value = 0;
    poseChanged();
  });
  $('correction').addEventListener('change', () => {
    if (page.mode === 'kinematics') { applyRanges(); requestSolve(); }
    else send({ type: 'configure', correction: $('correction').value });
  });
  $('level').addEventListener('change', () => send({ type: 'configure', level: $('level').checked }));
  $('gait').addEventListener('change', () => send({ type: 'gait', gait: $('gait').value }));
  $('step-height').addEventListener('input', () => {
    $('step-height-v').value = $('step-height').value;
    send({ type: 'step_height', m: $('step-height').value / 1000 });
  });
  $('cycle-time').addEventListener('input', () => {
    $('cycle-time-v').value = (+$('cycle-time').value).toFixed(2);
    send({ type: 'cycle_time', s: +$('cycle-time').value });
  });
  // a duty is the core's at a controller's start: a change is a new controller (on release)
  $('duty').addEventListener('input', () => { $('duty-v').value = (+$('duty').value).toFixed(2); });
  $('duty').addEventListener('change', () => send({ type: 'configure', duty: +$('duty').value }));
  $('camera-reset').addEventListener('click', () => { scene.resetCamera(); dirty = true; });
  $('camera-follow').addEventListener('change', () => { scene.setFollowing($('camera-follow').checked); dirty = true; });
  window.addEventListener('keydown', (e) => {
    if (e.target && (e.target.tagName === 'SELECT' || e.target.tagName === 'INPUT' && e.target.type !== 'range' && e.target.type !== 'checkbox')) return;
    const k = e.key.toLowerCase();
    if (k === 'c') { scene.resetCamera(); dirty = true; }
    else if (k === 'f') { $('camera-follow').checked = !$('camera-follow').checked; scene.setFollowing($('camera-follow').checked); dirty = true; }
  });
  $('stop').addEventListener('click', () => { drive.clear(); sendVelocity(true); });
  $('record').addEventListener('click', () => {
    const on = !$('record').classList.contains('on');
    if (!send({ type: 'record', on })) return;
    $('record').classList.toggle('on', on);
    $('record').textContent = on ? '\u25a0 stop recording' : '\u25cf record';
  });
  for (const el of document.querySelectorAll('input[name=mode]')) {
    el.addEventListener('change', () => setMode(el.value));
  }
  labelAngles();
  showPoseValues();
}

// the gait's sliders within the controller's limits (the hello's gait_limits: the core's
// max_cycle_time and max_step_height, each gait's duty range), set to the configuration in force
function applyGaitLimits(c) {
  const g = page.hello && page.hello.gait_limits;
  if (!g) return;
  const maxStep = Math.floor(g.max_step_height * 1000);
  $('step-height').max = maxStep;
  $('step-height-ends').textContent = `0 to ${maxStep} mm (max_step_height)`;
  $('cycle-time').max = g.max_cycle_time;
  $('cycle-time-ends').textContent = `${$('cycle-time').min} to ${g.max_cycle_time} s (max_cycle_time; shorter than the rate allows is brought into range)`;
  const duty = g.duty[c.gait];
  if (duty) {
    const lo = Math.ceil(duty[0] * 100 - 1e-9) / 100;
    $('duty').min = lo; $('duty').max = duty[1];
    $('duty-ends').textContent = `${lo.toFixed(2)} to ${duty[1].toFixed(2)} for ${c.gait} (one group in the air at ${duty[0].toFixed(2)}); a change restarts the controller`;
  }
  if (c.step_height !== undefined) { $('step-height').value = Math.round(c.step_height * 1000); $('step-height-v').value = $('step-height').value; }
  if (c.cycle_time !== undefined) { $('cycle-time').value = c.cycle_time; $('cycle-time-v').value = (+c.cycle_time).toFixed(2); }
  if (c.duty !== undefined && c.duty !== null) { $('duty').value = c.duty; $('duty-v').value = (+c.duty).toFixed(2); }
}

function labelAngles() {
  const names = ANGLE_NAMES[$('convention').value];
  names.forEach((n, i) => { $(`pose-a${i}-l`).textContent = n; });
}

function showPoseValues() {
  for (const id of poseIds) $(`${id}-v`).value = $(id).value;
}

function currentPose() {
  return {
    x: $('pose-x').value / 1000, y: $('pose-y').value / 1000, height: $('pose-z').value / 1000,
    angles_deg: [+$('pose-a0').value, +$('pose-a1').value, +$('pose-a2').value],
    convention: $('convention').value,
  };
}

let posePending = false;
function poseChanged() {
  showPoseValues();
  if (posePending) return;
  posePending = true;
  // at most one pose message a frame, however fast a slider is dragged
  requestAnimationFrame(() => {
    posePending = false;
    if (page.mode === 'kinematics') requestSolve();
    else send({ type: 'pose', pose: currentPose() });
  });
}

function requestSolve() {
  send({ type: 'solve', pose: currentPose(), correction: $('correction').value, seq: ++seq });
}

function setMode(mode, forced) {
  page.mode = mode;
  document.body.classList.toggle('kinematics', mode === 'kinematics');
  for (const el of document.querySelectorAll('input[name=mode]')) {
    el.checked = el.value === mode;
    if (forced) el.disabled = true;
  }
  if (mode === 'kinematics') { drive.clear(); sendVelocity(true); applyRanges(); requestSolve(); }
  else {
    // back to live: the sliders are the command again, within the live correction's reach
    scene.setRolled(null);
    if (page.config) $('correction').value = page.config.correction;
    applyRanges();
    send({ type: 'pose', pose: currentPose() });
  }
}

// --- driving ------------------------------------------------------------------------------

const drive = new DriveInput($('joystick'), $('knob'), (why) => {
  if (why === 'stop') { drive.clear(); }
  sendVelocity(why === 'stop');
});
page.heldAxes = () => drive.axes(); // what this tab's inputs hold, sent or not (the tests)

function sendVelocity(force) {
  const axes = page.mode === 'live' ? drive.axes() : [0, 0, 0];
  const moving = axes.some((a) => a !== 0);
  if (control.watching) { if (moving) control.refused(); return; } // another tab drives
  const wasMoving = lastAxes.some((a) => a !== 0);
  if (!force && !moving && !wasMoving) return;
  if (moving && !wasMoving) page.pressedAt = pressAt = performance.now();
  // a new number only when the axes change: the frame that echoes it is the one that took it
  const same = axes.every((a, i) => a === lastAxes[i]) && velocitySeq !== 0;
  lastAxes = axes;
  if (!same) { velocitySeq = ++seq; sentWall.set(velocitySeq, Date.now()); }
  send({ type: 'velocity', axes, seq: velocitySeq });
  if (sentWall.size > 200) sentWall.delete(sentWall.keys().next().value);
  page.velocitySent.push(performance.now());
  if (page.velocitySent.length > 100) page.velocitySent.shift();
}

// held inputs are sent again 20 times a second: the server lets an axis fall to zero when it
// has not heard of it for half a second (a closed or frozen tab stops the robot)
setInterval(() => { if (lastAxes.some((a) => a !== 0) || drive.axes().some((a) => a !== 0)) sendVelocity(false); }, 50);

// --- drawing ------------------------------------------------------------------------------

// the view is drawn when there is something new (a frame, a solve, the camera moved): software
// WebGL drawing the same picture again would take the processor from the controller
let dirty = true;
scene.controls.addEventListener('change', () => { dirty = true; });
let fpsFrames = 0, fpsSince = performance.now(), framesAt = 0;
function animate(now) {
  const pad = drive.pollGamepad();
  page.gamepad = pad;
  requestAnimationFrame(animate);
  if ((!dirty && !scene.moving()) || page.paused) return; // paused: the benchmark's view-off case
  dirty = false;
  scene.render();
  plots.draw(now);
  page.drawn += 1;
  fpsFrames += 1;
  if (now - fpsSince >= 1000) {
    page.fps = (fpsFrames * 1000) / (now - fpsSince);
    fpsFrames = 0; fpsSince = now;
    // the resolution follows the frame rate only while frames stream in (live): a still view
    // is drawn seldom, and that is not slowness
    if (page.mode === 'live' && page.frames - framesAt > 25 && !page.fixedResolution) page.pixelRatio = scene.adapt(page.fps);
    else page.pixelRatio = scene.renderer.getPixelRatio();
    framesAt = page.frames;
    page.sizes = scene.sizes();
    $('fps').textContent = `${page.fps.toFixed(0)} fps${page.pixelRatio < 1 ? ` at ${Math.round(page.pixelRatio * 100)} %` : ''}` +
      `${pad ? '  gamepad' : ''}`;
  }
}

connect();
requestAnimationFrame(animate);
