// The one module that knows the wire format of `marops.v1` (docs/protocol.md). Every other part of the panel talks to
// the server through MaropsConnection and reads variables through Catalogue and Frame, so a protocol change touches
// this file only.
//
// Events (MaropsConnection is an EventTarget; event.detail holds the payload):
//   state      {state: 'connecting'|'open'|'reconnecting'|'closed', attempt}
//   welcome    {scenario, catalogue, control, state, limits, server, session, environment, alarms (active ones)}
//   scenario   {scenario, catalogue, environment} (after a load or reset; the connection re-subscribes by itself)
//   subscribed {names, rate_hz}
//   telemetry  Frame
//   control    {holder, holder_name, you}
//   status     {state, t, step, scenario, rtf: {target, total, rolling}, lateness_s, overruns, clients, controller, failure}
//   alarm      {name, active, t, value, limit, message}
//   error      {code, message, field, id}    (errors that no pending request claimed)

export const PROTOCOL = 'marops.v1';

// Environment fields of the `environment` message, by the panel's own names (SI; directions in rad, "coming from").
export const ENVIRONMENT_FIELDS = {
  wave_height: 'wave_height_m',
  peak_period: 'peak_period_s',
  wave_direction: 'wave_direction_rad',
  current_speed: 'current_speed_m_per_s',
  current_direction: 'current_direction_rad',
  wind_speed: 'wind_speed_m_per_s',
  wind_direction: 'wind_direction_rad',
};

// The name a scenario's environment binding gives a field (welcome.environment keys): the message field without its
// `_rad` unit (directions may also be sent in deg).
const binding_field = (field) => field.replace(/_rad$/, '');

// The variable catalogue of the loaded scenario (welcome.variables / scenario.variables).
export class Catalogue {
  constructor(variables = [], operator_inputs = []) {
    this.variables = new Map();
    for (const v of variables) this.variables.set(v.name, v);
    this.operator_inputs = new Set(operator_inputs);
    for (const v of variables) if (v.operator_input) this.operator_inputs.add(v.name);
  }
  has(name) { return this.variables.has(name); }
  get(name) { return this.variables.get(name); }
  is_operator_input(name) { return this.operator_inputs.has(name); }
  names() { return [...this.variables.keys()]; }
  // Instance names ("crane" of "crane.tipPosition[1]").
  instances() {
    const out = new Set();
    for (const n of this.variables.keys()) out.add(n.slice(0, n.indexOf('.')));
    return [...out];
  }
  // The first name of candidates that the scenario has, or undefined.
  first(...candidates) { return candidates.flat().find((n) => this.variables.has(n)); }
  // Names matching a regular expression, in catalogue order.
  matching(regex) { return this.names().filter((n) => regex.test(n)); }
  // Start value of a parameter or input (undefined if not declared).
  start(name) { const v = this.variables.get(name); return v && typeof v.start === 'number' ? v.start : undefined; }
  range(name) {
    const v = this.variables.get(name);
    return v ? { min: typeof v.min === 'number' ? v.min : undefined, max: typeof v.max === 'number' ? v.max : undefined } : {};
  }
}

// One telemetry frame: simulation time, step and the subscribed values by name (undefined = not subscribed or null).
export class Frame {
  constructor(t, step, names, index, values, dropped) {
    this.t = t;
    this.step = step;
    this.names = names;
    this.index = index;
    this.values = values;
    this.dropped = dropped;
  }
  value(name) {
    const i = this.index.get(name);
    if (i === undefined) return undefined;
    const v = this.values[i];
    return v === null || v === undefined ? undefined : v;
  }
  has(name) { return this.index.has(name); }
}

const REQUEST_TIMEOUT_MS = 5000;
const REPLY_TYPE = {
  hello: 'welcome', subscribe: 'subscribed', control_acquire: 'control', control_release: 'control', status: 'status',
  ping: 'pong', unsubscribe: 'ack', setpoint: 'ack', environment: 'ack', sim: 'ack',
};

export class ProtocolError extends Error {
  constructor(reply) {
    super(reply.message || reply.code);
    this.code = reply.code;
    this.field = reply.field;
  }
}

export class MaropsConnection extends EventTarget {
  // url: ws:// URL of the server's /ws; client_name: shown in the server's status; rate_hz: telemetry rate asked for;
  // choose_subscription(catalogue) -> array of names to subscribe (defaults to every non-parameter variable).
  constructor({ url, client_name = 'web panel', rate_hz = 20, choose_subscription } = {}) {
    super();
    this.url = url || default_url();
    this.client_name = client_name;
    this.rate_hz = rate_hz;
    this.choose_subscription = choose_subscription || default_subscription;
    this.state = 'closed';
    this.catalogue = new Catalogue();
    this.scenario = null;
    this.environment_map = {};  // welcome.environment: binding field -> the variable the scenario sets with it
    this.limits = {};
    this.control = { holder: null, holder_name: null, you: false };
    this.names = [];
    this.index = new Map();
    this.latest = null;
    this.next_id = 1;
    this.pending = new Map();
    this.attempt = 0;
    this.socket = null;
    this.stopped = false;
    this.sent_messages = 0;
  }

  connect() {
    this.stopped = false;
    this.open_socket();
  }

  close() {
    this.stopped = true;
    clearTimeout(this.reconnect_timer);
    if (this.socket) this.socket.close(1000, 'client closed');
    this.set_state('closed');
  }

  holds_control() { return !!this.control.you; }

  // ---- requests (each returns a Promise of the reply, rejected with ProtocolError on an `error` reply) ----
  acquire_control(token) { return this.request({ type: 'control_acquire', ...(token ? { token } : {}) }); }
  release_control() { return this.request({ type: 'control_release' }); }
  // values: {full variable name: number|boolean}. ack: false sends without an id (for the dead-man refresh stream).
  setpoint(values, { ack = true } = {}) {
    const message = { type: 'setpoint', values };
    if (!ack) { this.send(message); return Promise.resolve(); }
    return this.request(message);
  }
  // env: any of the keys of ENVIRONMENT_FIELDS, SI units, directions in rad.
  environment(env) {
    const message = { type: 'environment' };
    for (const [key, field] of Object.entries(ENVIRONMENT_FIELDS)) {
      if (env[key] !== undefined && Number.isFinite(env[key])) message[field] = env[key];
    }
    return this.request(message);
  }
  // The variable each environment key drives in the loaded scenario (undefined when unsupported), as the server said.
  environment_variables() {
    const out = {};
    for (const [key, field] of Object.entries(ENVIRONMENT_FIELDS)) out[key] = this.environment_map[binding_field(field)];
    return out;
  }
  // Which environment keys the loaded scenario supports.
  environment_support() {
    const out = {};
    for (const [key, variable] of Object.entries(this.environment_variables())) out[key] = variable !== undefined;
    return out;
  }
  pause() { return this.request({ type: 'sim', command: 'pause' }); }
  resume() { return this.request({ type: 'sim', command: 'resume' }); }
  step(steps = 1) { return this.request({ type: 'sim', command: 'step', steps }); }
  reset() { return this.request({ type: 'sim', command: 'reset' }); }
  set_rtf(rtf) { return this.request({ type: 'sim', command: 'set_rtf', rtf }); }
  load(scenario) { return this.request({ type: 'sim', command: 'load', scenario }); }
  status() { return this.request({ type: 'status' }); }

  // ---- internals ----
  set_state(state) {
    if (this.state === state) return;
    this.state = state;
    this.emit('state', { state, attempt: this.attempt });
  }

  emit(type, detail) { this.dispatchEvent(new CustomEvent(type, { detail })); }

  open_socket() {
    this.set_state(this.attempt === 0 ? 'connecting' : 'reconnecting');
    let socket;
    try {
      socket = new WebSocket(this.url, PROTOCOL);
    } catch (e) {
      this.schedule_reconnect();
      return;
    }
    this.socket = socket;
    socket.onopen = () => {
      this.send({ type: 'hello', protocol: PROTOCOL, client: this.client_name });
    };
    socket.onmessage = (event) => this.on_message(event.data);
    socket.onclose = () => {
      if (this.socket !== socket) return;
      this.socket = null;
      for (const p of this.pending.values()) { clearTimeout(p.timer); p.reject(new Error('connection closed')); }
      this.pending.clear();
      this.control = { holder: null, holder_name: null, you: false };
      this.emit('control', this.control);
      if (this.stopped) { this.set_state('closed'); return; }
      this.schedule_reconnect();
    };
    socket.onerror = () => { /* onclose follows and reconnects */ };
  }

  schedule_reconnect() {
    this.attempt += 1;
    this.set_state('reconnecting');
    const delay_ms = Math.min(5000, 250 * 2 ** Math.min(this.attempt, 5));
    clearTimeout(this.reconnect_timer);
    this.reconnect_timer = setTimeout(() => { if (!this.stopped) this.open_socket(); }, delay_ms);
  }

  send(message) {
    if (!this.socket || this.socket.readyState !== WebSocket.OPEN) return false;
    this.socket.send(JSON.stringify(message));
    this.sent_messages += 1;
    return true;
  }

  request(message) {
    return new Promise((resolve, reject) => {
      const id = this.next_id++;
      if (!this.send({ ...message, id })) { reject(new Error('not connected')); return; }
      const timer = setTimeout(() => {
        this.pending.delete(id);
        reject(new Error(`no reply to ${message.type}`));
      }, REQUEST_TIMEOUT_MS);
      this.pending.set(id, { resolve, reject, timer, type: message.type });
    });
  }

  settle(reply) {
    if (reply.id === undefined || !this.pending.has(reply.id)) return false;
    const p = this.pending.get(reply.id);
    this.pending.delete(reply.id);
    clearTimeout(p.timer);
    if (reply.type === 'error') p.reject(new ProtocolError(reply));
    else p.resolve(reply);
    return true;
  }

  load_catalogue(variables, operator_inputs) {
    this.catalogue = new Catalogue(variables || [], operator_inputs || []);
  }

  subscribe() {
    const names = this.choose_subscription(this.catalogue).slice(0, this.limits.max_subscription_variables || 1024);
    if (names.length === 0) return;
    this.request({ type: 'subscribe', variables: names, rate_hz: this.rate_hz }).catch((e) => {
      this.emit('error', { code: e.code || 'subscribe', message: `subscribe failed: ${e.message}` });
    });
  }

  on_message(text) {
    let m;
    try { m = JSON.parse(text); } catch (e) { return; }
    if (!m || typeof m.type !== 'string') return;
    switch (m.type) {
      case 'telemetry': {
        const values = m.values || [];
        this.latest = new Frame(m.t, m.step, this.names, this.index, values, m.dropped || 0);
        this.emit('telemetry', this.latest);
        return;
      }
      case 'welcome':
        this.attempt = 0;
        this.scenario = m.scenario || null;
        this.limits = m.limits || {};
        this.control = normalize_control(m.control);
        this.environment_map = m.environment || {};
        this.load_catalogue(m.variables, m.operator_inputs);
        this.settle(m);
        this.set_state('open');
        this.emit('welcome', {
          scenario: this.scenario, catalogue: this.catalogue, control: this.control, state: m.state,
          limits: this.limits, server: m.server, session: m.session, environment: this.environment_map,
          alarms: Array.isArray(m.alarms) ? m.alarms : [],
        });
        this.emit('control', this.control);
        this.subscribe();
        return;
      case 'scenario':
        this.scenario = m.scenario || null;
        this.environment_map = m.environment || {};
        this.load_catalogue(m.variables, m.operator_inputs);
        this.names = [];
        this.index = new Map();
        this.emit('scenario', { scenario: this.scenario, catalogue: this.catalogue, environment: this.environment_map });
        this.subscribe();
        return;
      case 'subscribed':
        this.names = m.variables || [];
        this.index = new Map(this.names.map((n, i) => [n, i]));
        this.settle(m);
        this.emit('subscribed', { names: this.names, rate_hz: m.rate_hz });
        return;
      case 'control':
        this.control = normalize_control(m);
        this.settle(m);
        this.emit('control', this.control);
        return;
      case 'status':
        this.settle(m);
        this.emit('status', m);
        return;
      case 'alarm':
        this.emit('alarm', m);
        return;
      case 'error':
        if (!this.settle(m)) this.emit('error', m);
        return;
      default:
        this.settle(m);
    }
  }
}

function normalize_control(c) {
  if (!c) return { holder: null, holder_name: null, you: false };
  return { holder: c.holder ?? null, holder_name: c.holder_name ?? null, you: !!c.you };
}

// Every variable that is not a parameter (outputs, inputs, locals), so plots and readouts can use any of them.
function default_subscription(catalogue) {
  const out = [];
  for (const v of catalogue.variables.values()) if (v.causality !== 'parameter') out.push(v.name);
  return out;
}

export function default_url() {
  const params = new URLSearchParams(location.search);
  if (params.get('ws')) return params.get('ws');
  const scheme = location.protocol === 'https:' ? 'wss:' : 'ws:';
  return `${scheme}//${location.host}/ws`;
}
