// The operator panel: wires the connection (protocol.js) to the 3-D view, the plots, the controls and the status bar.
import './style.css';
import { MaropsConnection } from './protocol.js';
import { Scene3D, webgl_available } from './scene.js';
import { Plots, plot_definitions } from './plots.js';
import { Controls } from './controls.js';

const DEG = Math.PI / 180;
// Sea-state presets of the seed paper's Table 2 (Tp 10 s throughout; directions keep the panel's current values).
export const PRESETS = {
  slight: { wave_height: 0.5, peak_period: 10, current_speed: 0.1, wind_speed: 1 },
  moderate: { wave_height: 1.25, peak_period: 10, current_speed: 0.2, wind_speed: 3 },
  tough: { wave_height: 2.5, peak_period: 10, current_speed: 0.3, wind_speed: 5 },
};

const $ = (id) => document.getElementById(id);
const VM = 'vesselModel.cgShipMotion';
// The pose of a vessel instance's CG (NED position, Euler angles): what places the 3-D vessel.
const pose_vars = (m) => [`${m}.ned.north`, `${m}.ned.east`, `${m}.ned.down`,
  `${m}.angularDisplacement.roll`, `${m}.angularDisplacement.pitch`, `${m}.angularDisplacement.yaw`];
const VESSEL_VARS = pose_vars(VM);
const CRANE_STATE = [1, 2, 3, 4].map((i) => `crane.state[${i}]`);
const CRANE_JOINTS = ['crane.slewAngle', 'crane.mainBoomAngle', 'crane.outerBoomAngle', 'crane.telescopeExtension'];
// Geometry parameters and mount inputs of the crane model: read from telemetry (the values in force), else the
// catalogue's start values (the welcome message lists every variable with its start value, parameters included). The
// crane is drawn only when all of them are known: the panel keeps no copy of the geometry.
const CRANE_GEOMETRY = { a: 'crane.a', b: 'crane.b', c: 'crane.c', l0: 'crane.l0', l1: 'crane.l1', l2: 'crane.l2', l3: 'crane.l3' };
const CRANE_MOUNT_VARS = { from_ap_m: 'crane.input_x_rel_ap', starboard_m: 'crane.input_y_rel_cl', above_base_m: 'crane.input_z_rel_bl' };
const CRANE_PARAMETERS = [...Object.values(CRANE_GEOMETRY), ...Object.values(CRANE_MOUNT_VARS)];
const TIP = [1, 2, 3].map((i) => `crane.tipPosition[${i}]`);
const LOAD = [1, 2, 3].map((i) => `crane.loadPosition[${i}]`);

const app = {
  catalogue: null,
  frame: null,
  frame_wall_ms: 0,
  sim_state: 'running',
  rtf_target: 1,
  alarms: new Map(),
  dp: null,
  reserved_inputs: [],
};
window.marops = app; // for the browser tests and the console

function fmt(x, digits = 2, unit = '') { return Number.isFinite(x) ? `${x.toFixed(digits)}${unit}` : 'n/a'; }
function value(name) { return name && app.frame ? app.frame.value(name) : undefined; }
// The variables the scenario's environment fields drive (welcome.environment), by the panel's keys.
function env_var() { return app.conn.environment_variables(); }
app.value = value;

function show_message(text, kind = 'warn') {
  const m = $('message');
  m.textContent = text;
  m.title = text;
  m.dataset.kind = kind;
  clearTimeout(show_message.timer);
  show_message.timer = setTimeout(() => { m.textContent = ''; }, 6000);
}
app.messages = [];
function report(promise, what) {
  return promise.then((r) => r, (e) => { const text = `${what}: ${e.code ? `${e.code}: ` : ''}${e.message}`; app.messages.push(text); show_message(text); return null; });
}

// ---- connection ----
const conn = new MaropsConnection({ client_name: 'web panel', rate_hz: 20, choose_subscription: subscription });
app.conn = conn;

// Panel variables first (so a 1024-variable cap never drops them), then every other non-parameter variable.
function subscription(catalogue) {
  const first = [...VESSEL_VARS, ...CRANE_JOINTS, ...CRANE_STATE, ...CRANE_PARAMETERS, ...TIP, ...LOAD, ...Object.values(conn.environment_variables()),
    ...plot_definitions(catalogue).flatMap((d) => d.series.flatMap((s) => s.names))].filter((n) => catalogue.has(n));
  const rest = catalogue.names().filter((n) => catalogue.get(n).causality !== 'parameter' || catalogue.is_operator_input(n));
  return [...new Set([...first, ...rest])];
}

// ---- 3-D view ----
let scene = null;
if (webgl_available()) {
  try { scene = new Scene3D($('scene')); } catch (e) { scene = null; app.scene_error = String((e && e.stack) || e); } // for the tests
}
if (!scene) $('scene-fallback').hidden = false;
app.scene_ok = !!scene;
$('camera-mode').addEventListener('change', (e) => scene && scene.set_camera_mode(e.target.value));

const plots = new Plots($('plots'));
app.plots = plots;
const controls = new Controls(conn, {
  set_gamepad_state: (text) => { if ($('gamepad-state').textContent !== text) $('gamepad-state').textContent = text; },
  get reserved_inputs() { return app.reserved_inputs; },
});
app.controls = controls;

$('plots-pause').addEventListener('click', () => {
  plots.set_paused(!plots.paused);
  $('plots-pause').textContent = plots.paused ? 'Resume plots' : 'Pause plots';
  $('plots-pause').classList.toggle('active', plots.paused);
});
$('plots-window').addEventListener('change', (e) => { plots.window_s = Math.max(5, Number(e.target.value) || 60); plots.draw(true); });

// The scenario's hull (GET /hull.json): drawn instead of the box and posed by its instance's motion. Asked again on
// every welcome and scenario message; an answer overtaken by a newer request is dropped.
app.hull = null;
app.hull_pose_vars = VESSEL_VARS;
function load_hull() {
  const request = (app.hull_requests = (app.hull_requests || 0) + 1);
  fetch('/hull.json', { cache: 'no-store' })
    .then((r) => (r.ok ? r.json() : { hull: null }), () => ({ hull: null }))
    .then((body) => {
      if (request !== app.hull_requests) return;
      const hull = body && body.hull ? body.hull : null;
      app.hull = hull && { instance: hull.instance, vertex_count: hull.vertex_count, triangle_count: hull.triangle_count };
      app.hull_pose_vars = hull ? pose_vars(`${hull.instance}.cgShipMotion`) : VESSEL_VARS;
      if (scene) scene.set_hull(hull);
      app.hull_loaded = request;
    }, (e) => { app.messages.push(`hull: ${e.message}`); });
}
app.hull_drawn = () => (scene ? scene.hull_drawn() : null);

function configure(catalogue) {
  app.catalogue = catalogue;
  app.frame = null;
  load_hull();
  // DP variables: the controller's enable and the set-point inputs, if the scenario lets the operator set them.
  const input = (...c) => c.flat().find((n) => catalogue.has(n) && catalogue.is_operator_input(n));
  const any = (axis) => catalogue.first(`waypointProvider.targetWP.${axis}`, ...catalogue.matching(new RegExp(`^(waypointProvider|dpController)\\..*\\.${axis}$`)));
  app.dp = {
    enable: input('dpController.enable'),
    inputs: { north: input('waypointProvider.targetWP.north', catalogue.matching(/^(waypointProvider|dpController)\..*north$/)),
      east: input('waypointProvider.targetWP.east', catalogue.matching(/^(waypointProvider|dpController)\..*east$/)),
      yaw: input('waypointProvider.targetWP.yaw', catalogue.matching(/^(waypointProvider|dpController)\..*(yaw|heading|psi)$/)) },
    shown: { north: any('north'), east: any('east'), yaw: any('yaw') },
  };
  app.reserved_inputs = [app.dp.enable, ...Object.values(app.dp.inputs), ...Object.values(conn.environment_variables())].filter(Boolean);
  $('dp-enable').disabled = !app.dp.enable;
  $('dp-readout').textContent = app.dp.enable ? '' : 'DP n/a in this scenario';
  const support = conn.environment_support();
  for (const [key, id] of Object.entries(ENV_INPUTS)) $(id).disabled = !support[key];
  $('env-readout').textContent = Object.values(support).some(Boolean) ? '' : 'environment n/a in this scenario';
  app.crane_geometry_key = null;
  app.fields_filled = false;
  controls.configure(catalogue);
  update_lease_ui();
}

conn.addEventListener('state', (e) => {
  const s = e.detail.state;
  $('conn-state').textContent = s === 'reconnecting' ? `reconnecting (${e.detail.attempt})` : s;
  $('conn-state').dataset.state = s;
});
conn.addEventListener('welcome', (e) => {
  const d = e.detail;
  $('scenario-name').textContent = d.scenario?.name || 'n/a';
  app.sim_state = d.state || 'running';
  $('run-state').textContent = app.sim_state;
  app.alarms.clear();
  for (const a of d.alarms || []) if (a.active) app.alarms.set(a.name, a);  // active when we joined
  render_alarms();
  configure(d.catalogue);
});
conn.addEventListener('scenario', (e) => {
  $('scenario-name').textContent = e.detail.scenario?.name || 'n/a';
  configure(e.detail.catalogue);
});
conn.addEventListener('subscribed', (e) => { plots.configure(conn.catalogue, e.detail.names); });
conn.addEventListener('telemetry', (e) => {
  app.frame = e.detail;
  app.frame_wall_ms = performance.now();
  app.frames = (app.frames || 0) + 1;
  plots.push(e.detail);
});
conn.addEventListener('control', () => update_lease_ui());
conn.addEventListener('status', (e) => {
  const s = e.detail;
  app.sim_state = s.state || app.sim_state;
  $('run-state').textContent = s.failure ? `failed: ${s.failure}` : app.sim_state;
  if (s.rtf) {
    app.rtf_target = s.rtf.target ?? app.rtf_target;
    $('rtf-measured').textContent = `${fmt(s.rtf.rolling ?? s.rtf.total, 2)} / ${fmt(app.rtf_target, 2)}`;
  }
  if (s.lateness_s) $('lateness').textContent = `p99 ${fmt(s.lateness_s.p99 * 1e3, 1, ' ms')}, max ${fmt(s.lateness_s.max * 1e3, 1, ' ms')}`;
});
conn.addEventListener('alarm', (e) => {
  const a = e.detail;
  if (a.active) app.alarms.set(a.name, a); else app.alarms.delete(a.name);
  // The dead-man alarm is an event (a set-point fell back to 0), not a state: it shows for 5 s.
  if (a.name === 'deadman' && a.active) {
    clearTimeout(app.deadman_timer);
    app.deadman_timer = setTimeout(() => { app.alarms.delete('deadman'); render_alarms(); }, 5000);
  }
  render_alarms();
});
conn.addEventListener('error', (e) => {
  const text = `${e.detail.code}: ${e.detail.message}`;
  app.messages.push(text);
  show_message(text);
});

const ALARM_LABEL = { overload: 'OVERLOAD', roll_limit: 'ROLL LIMIT', dp_drift: 'DP DRIFT', power_limit: 'POWER LIMIT', deadman: 'DEAD-MAN' };
function render_alarms() {
  const box = $('alarms');
  box.innerHTML = '';
  for (const [name, a] of app.alarms) {
    const chip = document.createElement('span');
    chip.className = `alarm${name === 'deadman' ? ' warn' : ''}`;
    chip.dataset.alarm = name;
    chip.textContent = ALARM_LABEL[name] || name.toUpperCase();
    chip.title = a.message || '';
    box.append(chip);
  }
}

// ---- lease ----
function update_lease_ui() {
  const c = conn.control;
  const mine = conn.holds_control();
  $('lease-state').textContent = mine ? 'you' : c.holder ? `held by ${c.holder_name || c.holder}` : 'free';
  $('lease-state').classList.toggle('holder', mine);
  $('take-control').disabled = mine || conn.state !== 'open';
  $('release-control').disabled = !mine;
  $('lease-holder').textContent = mine ? 'set-points are refreshed at 15 Hz' : c.holder ? `${c.holder_name || c.holder} is driving` : '';
  controls.set_enabled(mine);
  for (const id of ['env-apply', 'dp-apply', 'dp-here', 'sim-pause', 'sim-resume', 'sim-step', 'sim-reset', 'sim-rtf-apply']) $(id).disabled = !mine;
  for (const b of document.querySelectorAll('[data-preset]')) b.disabled = !mine;
  $('dp-enable').disabled = !mine || !app.dp?.enable;
  if (!mine) $('dp-enable').checked = !!value(app.dp?.enable);
}
$('take-control').addEventListener('click', () => report(conn.acquire_control(), 'take control'));
$('release-control').addEventListener('click', () => report(conn.release_control(), 'release control'));

// ---- environment ----
const ENV_INPUTS = {
  wave_height: 'env-hs', peak_period: 'env-tp', wave_direction: 'env-wave-dir', current_speed: 'env-cur-vel',
  current_direction: 'env-cur-dir', wind_speed: 'env-wind-vel', wind_direction: 'env-wind-dir',
};
const DIRECTION_KEYS = new Set(['wave_direction', 'current_direction', 'wind_direction']);
function apply_environment() {
  const support = conn.environment_support();
  const env = {};
  for (const [key, id] of Object.entries(ENV_INPUTS)) {
    if (!support[key]) continue;
    const x = Number($(id).value);
    if (!Number.isFinite($(id).valueAsNumber)) continue;
    env[key] = DIRECTION_KEYS.has(key) ? (((x % 360) + 360) % 360) * DEG : x; // degrees at the UI, radians on the wire
  }
  return report(conn.environment(env), 'environment');
}
$('env-apply').addEventListener('click', apply_environment);
for (const b of document.querySelectorAll('[data-preset]')) {
  b.addEventListener('click', () => {
    const p = PRESETS[b.dataset.preset];
    for (const [key, v] of Object.entries(p)) $(ENV_INPUTS[key]).value = String(v);
    for (const x of document.querySelectorAll('[data-preset]')) x.classList.toggle('active', x === b);
    apply_environment();
  });
}

// ---- DP ----
$('dp-enable').addEventListener('change', (e) => {
  app.dp_clicked_ms = performance.now();
  if (app.dp?.enable) report(controls.hold({ [app.dp.enable]: e.target.checked }), 'DP');
});
function send_dp_setpoint() {
  const values = {};
  const fields = { north: Number($('dp-north').value), east: Number($('dp-east').value), yaw: Number($('dp-yaw').value) * DEG };
  for (const [axis, name] of Object.entries(app.dp?.inputs || {})) if (name && Number.isFinite(fields[axis])) values[name] = fields[axis];
  if (Object.keys(values).length === 0) { show_message('the DP set-point is not an operator input in this scenario'); return; }
  report(controls.hold(values), 'DP set-point');
}
$('dp-apply').addEventListener('click', send_dp_setpoint);
$('dp-here').addEventListener('click', () => {
  $('dp-north').value = fmt(value(`${VM}.ned.north`), 1);
  $('dp-east').value = fmt(value(`${VM}.ned.east`), 1);
  $('dp-yaw').value = fmt((value(`${VM}.angularDisplacement.yaw`) || 0) / DEG, 1);
  send_dp_setpoint();
});

// ---- simulation ----
$('sim-pause').addEventListener('click', () => report(conn.pause(), 'pause'));
$('sim-resume').addEventListener('click', () => report(conn.resume(), 'resume'));
$('sim-step').addEventListener('click', () => report(conn.step(1), 'step'));
$('sim-reset').addEventListener('click', () => report(conn.reset(), 'reset'));
$('sim-rtf-apply').addEventListener('click', () => report(conn.set_rtf(Math.max(0, Number($('sim-rtf').value) || 0)), 'RTF'));

// ---- per-frame update ----
function vessel_pose() {
  const v = app.hull_pose_vars.map(value);
  if (v.some((x) => x === undefined)) return null;
  return { north: v[0], east: v[1], down: v[2], roll: v[3], pitch: v[4], yaw: v[5] };
}
// Re-poses the crane model's geometry in the scene when the values in force change (first frame, new scenario).
function update_crane_geometry() {
  const pick = (table) => {
    const out = {};
    for (const [k, n] of Object.entries(table)) { const x = value(n) ?? app.catalogue?.start(n); if (x !== undefined) out[k] = x; }
    return out;
  };
  const complete = (table, out) => Object.keys(out).length === Object.keys(table).length;
  const picked_geometry = pick(CRANE_GEOMETRY), picked_mount = pick(CRANE_MOUNT_VARS);
  const geometry = complete(CRANE_GEOMETRY, picked_geometry) ? picked_geometry : null;
  const mount = complete(CRANE_MOUNT_VARS, picked_mount) ? picked_mount : null;
  const key = JSON.stringify([geometry, mount]);
  if (key === app.crane_geometry_key) return;
  app.crane_geometry_key = key;
  app.crane_geometry = { geometry, mount };
  scene.set_crane_geometry(geometry, mount);
}

function crane_pose() {
  const j = CRANE_JOINTS.map(value);
  if (j.every((x) => x !== undefined)) return { theta1: j[0], theta2: j[1], theta3: j[2], d4: j[3] };
  const s = CRANE_STATE.map(value);
  if (s.some((x) => x === undefined)) return null;
  return { theta1: s[0], cl1: s[1], cl2: s[2], cl3: s[3] };
}
function wire_vector() {
  const tip = TIP.map(value), load = LOAD.map(value);
  if ([...tip, ...load].some((x) => x === undefined)) return null;
  return { dn: load[0] - tip[0], de: load[1] - tip[1], dd: load[2] - tip[2] };
}
function display_time() {
  if (!app.frame) return 0;
  if (app.sim_state !== 'running') return app.frame.t;
  const ahead = ((performance.now() - app.frame_wall_ms) / 1000) * (app.rtf_target || 1);
  return app.frame.t + Math.min(0.25, Math.max(0, ahead));
}

const READOUT = [
  ['slew', () => fmt(value(app.catalogue?.first('crane.slewAngle', 'crane.state[1]')) / DEG, 1, '°')],
  ['main / outer boom', () => ['crane.mainBoomAngle', 'crane.outerBoomAngle'].map((n) => fmt(value(n) / DEG, 1, '°')).join(' / ')],
  ['cl1 / cl2 / cl3', () => ['crane.state[2]', 'crane.state[3]', 'crane.state[4]'].map((n) => fmt(value(n), 2)).join(' / ')],
  ['tip N/E/D', () => TIP.map((n) => fmt(value(n), 1)).join(' / ')],
  ['tip ship x/y/z', () => [1, 2, 3].map((i) => fmt(value(`crane.tipPositionShipFrame[${i}]`), 1)).join(' / ')],
  ['wire length / tension', () => `${fmt(value('crane.wireLength'), 2, ' m')} / ${fmt(value('crane.wireTension') / 1e3, 2, ' kN')}`],
  ['load moment use', () => fmt(100 * value('crane.loadMomentUtilisation'), 0, ' %')],
  ['overload', () => { const o = value('crane.overload'); return o === undefined ? 'n/a' : o >= 0.5 ? 'YES' : 'no'; }],
];
// Once per scenario, the environment and DP fields take the values in force, so Apply sends what the user sees.
function fill_fields() {
  if (app.fields_filled || !app.frame) return;
  app.fields_filled = true;
  controls.show_values(value);
  for (const [key, id] of Object.entries(ENV_INPUTS)) {
    const x = value(conn.environment_variables()[key]);
    if (x !== undefined) $(id).value = String(+(DIRECTION_KEYS.has(key) ? x / DEG : x).toFixed(3));
  }
  for (const [axis, id] of [['north', 'dp-north'], ['east', 'dp-east'], ['yaw', 'dp-yaw']]) {
    const x = value(app.dp?.inputs?.[axis]);
    if (x !== undefined) $(id).value = String(+(axis === 'yaw' ? x / DEG : x).toFixed(2));
  }
}

function update_readouts() {
  const f = app.frame;
  fill_fields();
  if (app.dp?.enable && value(app.dp.enable) !== undefined && performance.now() - (app.dp_clicked_ms || 0) > 1500) {
    $('dp-enable').checked = !!value(app.dp.enable);
  }
  $('sim-time').textContent = f ? `${f.t.toFixed(2)} s` : 'n/a';
  const grid = $('crane-readout');
  if (grid.childElementCount !== READOUT.length * 2) {
    grid.innerHTML = '';
    for (const [label] of READOUT) { const a = document.createElement('span'); a.textContent = label; grid.append(a, document.createElement('span')); }
  }
  READOUT.forEach(([, get], i) => { grid.children[2 * i + 1].textContent = get(); });
  const v = vessel_pose();
  $('readout').textContent = v
    ? `heading ${fmt(v.yaw / DEG, 1)}°  roll ${fmt(v.roll / DEG, 2)}°  pitch ${fmt(v.pitch / DEG, 2)}°  heave ${fmt(-v.down, 2)} m  Hs ${fmt(value(env_var().wave_height), 2)} m`
    : (app.catalogue ? 'no vessel in this scenario' : '');
  const hs = value(env_var().wave_height);
  if (hs !== undefined) {
    $('env-readout').textContent = `now: Hs ${fmt(hs, 2)} m, Tp ${fmt(value(env_var().peak_period), 1)} s, current ${fmt(value(env_var().current_speed), 2)} m/s, wind ${fmt(value(env_var().wind_speed), 1)} m/s`;
  }
  if (app.dp?.shown?.north) {
    $('dp-readout').textContent = `set-point N ${fmt(value(app.dp.shown.north), 1)} E ${fmt(value(app.dp.shown.east), 1)}; DP ${value(app.dp.enable) ? 'on' : 'off'}`;
  }
}

// The 3-D view takes at most about a third of the main thread: after a render of T ms the next waits 2 T (software
// WebGL on a small machine renders slowly; the controls and the plots must stay responsive).
let last_readout = 0, next_render = 0;
function animate() {
  requestAnimationFrame(animate);
  const now = performance.now();
  if (now - last_readout > 100) { update_readouts(); last_readout = now; }
  plots.draw();
  if (!scene || now < next_render) return;
  const sp = app.dp?.shown;
  const setpoint = sp && value(sp.north) !== undefined && value(sp.east) !== undefined
    ? { north: value(sp.north), east: value(sp.east), yaw: value(sp.yaw) || 0 } : null;
  try {
    if (app.frame) update_crane_geometry();
    scene.update({
      vessel: vessel_pose(), crane: crane_pose(), wire_ned: wire_vector(), setpoint,
      sea: { hs: value(env_var().wave_height), tp: value(env_var().peak_period), from_rad: value(env_var().wave_direction) },
      t: display_time(),
    });
    app.rendered = (app.rendered || 0) + 1;
    const took = performance.now() - now;
    next_render = now + Math.max(1000 / 60, 3 * took);
  } catch (e) {
    app.messages.push(`3-D view: ${e.message}`);
  }
}

update_lease_ui();
conn.connect();
requestAnimationFrame(animate);
