// Operator set-points: the crane's axes (sliders, two virtual sticks, the gamepad), other operator inputs of the
// scenario, and the "held" set-points that are re-sent at 15 Hz while this panel holds the control lease (the server's
// dead-man sets a non-zero set-point back to 0 when it is not refreshed within 0.5 s).
import { read_gamepad } from './gamepad.js';

export const SEND_PERIOD_MS = 66; // about 15 Hz

// The crane's axes: catalogue name candidates and the range used when the catalogue declares none.
// Without min/max on the set-point, the range is +/- the crane's speed-limit parameter (limit), else fallback.
export const CRANE_AXES = [
  { key: 'slew', label: 'slew', unit: 'rad/s', names: ['crane.craneSetPoint1[1]'], limit: 'crane.slew_speed_max', fallback: 0.2 },
  { key: 'main_boom', label: 'main boom', unit: 'm/s', names: ['crane.craneSetPoint1[2]'], limit: 'crane.cylinder_speed_max[1]', fallback: 0.1 },
  { key: 'outer_boom', label: 'outer boom', unit: 'm/s', names: ['crane.craneSetPoint1[3]'], limit: 'crane.cylinder_speed_max[2]', fallback: 0.1 },
  { key: 'telescope', label: 'telescope', unit: 'm/s', names: ['crane.craneSetPoint1[4]'], limit: 'crane.cylinder_speed_max[3]', fallback: 0.5 },
  { key: 'winch', label: 'winch', unit: 'm/s', names: ['crane.winchSetPoint', 'crane.winchSetPoint[1]'], limit: 'crane.winch_speed_max', fallback: 1.0 },
];

// Normalised command u in [-1, 1] to a value in [min, max]: each sign scales to its own end, so 0 stays 0.
export function scale_command(u, min, max) {
  if (min < 0 && max > 0) return u >= 0 ? u * max : -u * min;
  if (min >= 0) return min + Math.max(0, u) * (max - min);
  return max + Math.min(0, u) * (max - min);
}

function fmt(x, digits = 3) { return Number.isFinite(x) ? x.toFixed(digits) : 'n/a'; }

class VirtualStick {
  constructor(element, on_change) {
    this.element = element;
    this.knob = element.querySelector('.knob');
    this.x = 0; this.y = 0; this.active = false;
    element.addEventListener('pointerdown', (e) => { if (this.enabled) { this.active = true; element.setPointerCapture(e.pointerId); this.move(e); } });
    element.addEventListener('pointermove', (e) => { if (this.active) this.move(e); });
    const end = () => { this.active = false; this.x = 0; this.y = 0; this.draw(); on_change(); };
    element.addEventListener('pointerup', end);
    element.addEventListener('pointercancel', end);
    this.on_change = on_change;
    this.enabled = false;
  }
  move(e) {
    const r = this.element.getBoundingClientRect();
    const radius = r.width / 2;
    let x = (e.clientX - r.left - radius) / radius, y = -(e.clientY - r.top - radius) / radius;
    const m = Math.hypot(x, y);
    if (m > 1) { x /= m; y /= m; }
    this.x = x; this.y = y;
    this.draw();
    this.on_change();
  }
  draw() {
    const r = this.element.clientWidth / 2;
    this.knob.style.left = `${r - 15 + this.x * (r - 15)}px`;
    this.knob.style.top = `${r - 15 - this.y * (r - 15)}px`;
  }
  set_enabled(on) { this.enabled = on; this.element.classList.toggle('disabled', !on); if (!on && this.active) { this.active = false; this.x = this.y = 0; this.draw(); } }
}

export class Controls {
  constructor(conn, ui) {
    this.conn = conn;
    this.ui = ui;
    this.axes = [];
    this.extra = [];
    this.held = new Map(); // name -> value, refreshed while in control
    this.gamepad_enabled = true;
    this.gamepad = null;
    this.sticks = {
      left: new VirtualStick(document.getElementById('stick-left'), () => {}),
      right: new VirtualStick(document.getElementById('stick-right'), () => {}),
    };
    document.getElementById('crane-stop').addEventListener('click', () => this.stop_all());
    document.getElementById('gamepad-enable').addEventListener('change', (e) => { this.gamepad_enabled = e.target.checked; });
    this.timer = setInterval(() => this.tick(), SEND_PERIOD_MS);
  }

  // Builds the sliders for the catalogue's operator inputs.
  configure(catalogue) {
    const box = document.getElementById('crane-sliders');
    box.innerHTML = '';
    this.held.clear();
    this.axes = CRANE_AXES.map((a) => {
      const name = catalogue.first(a.names);
      const usable = !!name && catalogue.is_operator_input(name);
      const range = name ? catalogue.range(name) : {};
      const limit = catalogue.start(a.limit) ?? a.fallback;
      const min = range.min ?? -limit, max = range.max ?? limit;
      const row = this.slider_row(box, a.label, a.key, min, max, usable ? `${name} [${a.unit}]` : `${a.names[0]}: n/a in this scenario`);
      row.row.classList.toggle('missing', !usable);
      return { ...a, name, usable, min, max, ...row, value: 0 };
    });
    const known = new Set([...CRANE_AXES.flatMap((a) => a.names), ...(this.ui.reserved_inputs || [])]);
    this.extra = [];
    const others = [...catalogue.operator_inputs].filter((n) => !known.has(n) && catalogue.has(n));
    const panel = document.getElementById('inputs-panel');
    const list = document.getElementById('other-inputs');
    list.innerHTML = '';
    panel.hidden = others.length === 0;
    for (const name of others.slice(0, 32)) this.extra.push(this.input_row(list, catalogue.get(name)));
    for (const a of this.axes) a.input.addEventListener('input', () => this.send_now());
    this.set_enabled(this.conn.holds_control());
  }

  slider_row(box, label, key, min, max, title, value = 0, type = 'real') {
    const row = document.createElement('div');
    row.className = 'slider-row';
    row.title = title;
    const l = document.createElement('label');
    l.textContent = label;
    const input = document.createElement('input');
    input.type = 'range';
    input.min = String(min);
    input.max = String(max);
    input.step = type === 'real' ? String((max - min) / 400) : '1';
    input.value = String(value);
    input.dataset.axis = key;
    input.id = `sp-${key.replace(/[^a-zA-Z0-9_]/g, '_')}`;
    const out = document.createElement('output');
    out.textContent = fmt(value);
    row.append(l, input, out);
    box.append(row);
    return { row, input, out };
  }

  // A control for any other operator input: a checkbox (boolean), a number field (integer, or real without a range),
  // or a slider (real with min and max). Changes are sent at once and then held (refreshed) while in control.
  input_row(list, v) {
    const row = document.createElement('label');
    row.className = 'input-row';
    row.title = `${v.name}${v.unit && v.unit !== '-' ? ` [${v.unit}]` : ''}${v.description ? `: ${v.description}` : ''}`;
    const text = document.createElement('span');
    text.textContent = v.name;
    const input = document.createElement('input');
    input.id = `sp-${v.name.replace(/[^a-zA-Z0-9_]/g, '_')}`;
    const start = typeof v.start === 'number' ? v.start : typeof v.start === 'boolean' ? +v.start : 0;
    const has_range = typeof v.min === 'number' && typeof v.max === 'number';
    if (v.type === 'boolean') {
      input.type = 'checkbox';
      input.checked = !!start;
    } else if (v.type === 'real' && has_range) {
      input.type = 'range';
      input.min = String(v.min); input.max = String(v.max); input.step = String((v.max - v.min) / 400);
      input.value = String(start);
    } else {
      input.type = 'number';
      input.step = v.type === 'integer' ? '1' : 'any';
      if (typeof v.min === 'number') input.min = String(v.min);
      if (typeof v.max === 'number') input.max = String(v.max);
      input.value = String(start);
    }
    const out = document.createElement('output');
    out.textContent = v.type === 'boolean' ? '' : fmt(start, 2);
    row.append(text, input, out);
    list.append(row);
    const entry = { name: v.name, usable: true, input, out, type: v.type, value: start };
    input.addEventListener(v.type === 'boolean' || input.type === 'number' ? 'change' : 'input', () => {
      let x;
      if (v.type === 'boolean') x = input.checked;
      else { x = Number(input.value); if (!Number.isFinite(x)) return; if (v.type === 'integer') x = Math.round(x); }
      entry.value = x;
      if (v.type !== 'boolean') out.textContent = fmt(x, 2);
      this.held.set(v.name, x);
      this.send_now();
    });
    return entry;
  }

  // Shows the values in force in the other operator inputs' controls (once per scenario, before any edit).
  show_values(read) {
    for (const e of this.extra) {
      const x = read(e.name);
      if (x === undefined || this.held.has(e.name)) continue;
      e.value = x;
      if (e.input.type === 'checkbox') e.input.checked = !!x;
      else { e.input.value = String(x); e.out.textContent = fmt(x, 2); }
    }
  }

  slider_value(entry) {
    const x = Number(entry.input.value);
    if (entry.type === 'boolean') return x >= 0.5;
    return Math.abs(x) < 1e-9 ? 0 : x;
  }

  set_enabled(on) {
    for (const a of [...this.axes, ...this.extra]) a.input.disabled = !on || !a.usable;
    this.sticks.left.set_enabled(on);
    this.sticks.right.set_enabled(on);
    document.getElementById('crane-stop').disabled = !on;
    if (!on) this.held.clear();
  }

  stop_all() {
    for (const a of this.axes) a.input.value = '0';
    this.send_now();
  }

  // The axis commands from the gamepad (when it deflects), else the virtual sticks (while dragged), else the sliders.
  crane_commands() {
    this.gamepad = this.gamepad_enabled ? read_gamepad() : null;
    const gp = this.gamepad;
    const gp_active = gp && ['slew', 'main_boom', 'outer_boom', 'telescope', 'winch'].some((k) => gp[k] !== 0);
    const l = this.sticks.left, r = this.sticks.right;
    const stick = { slew: l.active ? l.x : null, main_boom: l.active ? l.y : null, telescope: r.active ? r.x : null, outer_boom: r.active ? r.y : null };
    const out = {};
    for (const a of this.axes) {
      let v;
      if (gp_active && gp[a.key] !== undefined) v = scale_command(gp[a.key], a.min, a.max);
      else if (stick[a.key] !== null && stick[a.key] !== undefined) v = scale_command(stick[a.key], a.min, a.max);
      else v = this.slider_value(a);
      a.value = v;
      a.out.textContent = fmt(v);
      if (a.usable) out[a.name] = v;
    }
    return out;
  }

  send_now() { this.tick(true); }

  tick() {
    const values = this.crane_commands();
    const gp = this.gamepad;
    this.ui.set_gamepad_state(gp ? `${gp.id.slice(0, 28)}` : 'no gamepad');
    if (!this.conn.holds_control() || this.conn.state !== 'open') return;
    for (const [n, v] of this.held) values[n] = v;
    if (Object.keys(values).length === 0) return;
    this.conn.setpoint(values, { ack: false });
  }

  // A held set-point (DP enable, DP target, ...): sent now and refreshed while in control.
  hold(values) {
    for (const [n, v] of Object.entries(values)) this.held.set(n, v);
    return this.conn.setpoint(values);
  }
}
