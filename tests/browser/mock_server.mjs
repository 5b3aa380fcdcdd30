// A development stand-in for `marops serve` (NOT used by the tests, which run the real server): serves web_client/dist
// and speaks a small subset of marops.v1 (hello, subscribe, telemetry, control lease, setpoint, environment, sim) with
// made-up vessel and crane motion, so the panel can be worked on without a C++ build.
//   node tests/browser/mock_server.mjs [PORT]
import crypto from 'node:crypto';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const DIST = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', 'web_client', 'dist');
const PORT = Number(process.argv[2] || 8090);
const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.png': 'image/png' };

const VM = 'vesselModel.cgShipMotion';
// The crane's geometry and mount as the real crane's catalogue gives them: parameters and inputs with start values
// from its parameter set (the panel draws the crane from these).
const readSet = (file) => JSON.parse(fs.readFileSync(path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..',
  'scenarios', 'parameters', file), 'utf8')).parameters;
// The crane instance takes both files, the geometry block first (as gunnerus_crane.json lists them).
const CRANE_SET = { ...readSet('palfinger_pk65002_geometry.json'), ...readSet('palfinger_pk65002.json') };
const crane_geometry = ['a', 'b', 'c', 'l0', 'l1', 'l2', 'l3'].map((k) => ({ name: `crane.${k}`, causality: 'parameter', unit: 'm', start: CRANE_SET[k] }));
const crane_mount = ['input_x_rel_ap', 'input_y_rel_cl', 'input_z_rel_bl'].map((k) => ({ name: `crane.${k}`, causality: 'input', unit: 'm', start: CRANE_SET[k] }));
// The scenario's environment bindings (welcome.environment), as gunnerus_crane.json declares them.
const environment = {
  wave_height_m: 'vesselModel.wave_height', peak_period_s: 'vesselModel.peak_period', wave_direction: 'vesselModel.wave_direction',
  current_speed_m_per_s: 'vesselModel.global_cur_vel', current_direction: 'vesselModel.global_cur_dir',
  wind_speed_m_per_s: 'vesselModel.input_global_wind_vel', wind_direction: 'vesselModel.input_global_wind_dir',
};
const vars = [
  ...crane_geometry, ...crane_mount,
  ...['north', 'east', 'down'].map((a) => ({ name: `${VM}.ned.${a}`, causality: 'output', unit: 'm' })),
  ...['roll', 'pitch', 'yaw'].map((a) => ({ name: `${VM}.angularDisplacement.${a}`, causality: 'output', unit: 'rad' })),
  { name: 'vesselModel.wave_elevation', causality: 'output' },
  { name: 'vesselModel.wave_height', causality: 'input', min: 0, max: 10, start: 0.5 },
  { name: 'vesselModel.peak_period', causality: 'input', min: 1, max: 25, start: 10 },
  { name: 'vesselModel.wave_direction', causality: 'input', start: 0 },
  { name: 'vesselModel.global_cur_vel', causality: 'input', start: 0.1 },
  { name: 'vesselModel.global_cur_dir', causality: 'input', start: 0 },
  { name: 'vesselModel.input_global_wind_vel', causality: 'input', start: 1 },
  { name: 'vesselModel.input_global_wind_dir', causality: 'input', start: 0 },
  { name: 'crane.craneSetPoint1[1]', causality: 'input', min: -0.2, max: 0.2, operator_input: true },
  { name: 'crane.craneSetPoint1[2]', causality: 'input', min: -0.05, max: 0.05, operator_input: true },
  { name: 'crane.craneSetPoint1[3]', causality: 'input', min: -0.05, max: 0.05, operator_input: true },
  { name: 'crane.craneSetPoint1[4]', causality: 'input', min: -0.2, max: 0.2, operator_input: true },
  { name: 'crane.winchSetPoint', causality: 'input', min: -0.5, max: 0.5, operator_input: true },
  ...[1, 2, 3, 4].map((i) => ({ name: `crane.state[${i}]`, causality: 'output' })),
  ...[1, 2, 3].map((i) => ({ name: `crane.tipPosition[${i}]`, causality: 'output' })),
  ...[1, 2, 3].map((i) => ({ name: `crane.loadPosition[${i}]`, causality: 'output' })),
  { name: 'crane.overload', causality: 'output', type: 'boolean' },
  { name: 'dpController.enable', causality: 'input', type: 'boolean', operator_input: true },
  { name: 'powerPlant.Ptot', causality: 'output' },
].map((v) => ({ type: 'real', variability: 'continuous', ...v }));
const operator_inputs = vars.filter((v) => v.operator_input).map((v) => v.name);
const value = Object.fromEntries(vars.map((v) => [v.name, v.start ?? 0]));
Object.assign(value, { 'crane.state[1]': -1.57, 'crane.state[2]': 1.8, 'crane.state[3]': 1.2, 'crane.state[4]': 1.5 });

let t = 0, step = 0, paused = false, holder = null, next_client = 1;
const clients = new Set();

function send(c, m) {
  const data = Buffer.from(JSON.stringify(m));
  const head = data.length < 126 ? Buffer.from([0x81, data.length])
    : data.length < 65536 ? Buffer.from([0x81, 126, data.length >> 8, data.length & 255]) : null;
  if (head) c.socket.write(Buffer.concat([head, data]));
}
function control_msg(c, id) { return { type: 'control', id, holder: holder ? holder.id : null, holder_name: holder ? holder.name : null, you: holder === c }; }

function on_message(c, m) {
  const reply = (x) => send(c, { ...x, ...(m.id !== undefined ? { id: m.id } : {}) });
  const need = () => { if (holder !== c) { reply({ type: 'error', code: 'not_controller', message: 'take control first' }); return false; } return true; };
  switch (m.type) {
    case 'hello': c.name = m.client; return reply({ type: 'welcome', protocol: 'marops.v1', server: 'mock', session: c.id,
      scenario: { name: 'mock_gunnerus', base_step_s: 0.01, step_rate_hz: 100 }, variables: vars, operator_inputs, environment,
      limits: { deadman_timeout_s: 0.5 }, control: { holder: holder?.id ?? null, you: false }, state: paused ? 'paused' : 'running' });
    case 'subscribe': c.sub = vars.map((v) => v.name); return reply({ type: 'subscribed', variables: c.sub, rate_hz: 20, decimation: 5 });
    case 'control_acquire':
      if (holder && holder !== c) return reply({ type: 'error', code: 'lease_held', message: 'held' });
      holder = c; for (const o of clients) send(o, control_msg(o, o === c ? m.id : undefined)); return;
    case 'control_release':
      if (!need()) return; holder = null; for (const o of clients) send(o, control_msg(o, o === c ? m.id : undefined)); return;
    case 'setpoint': if (!need()) return; Object.assign(value, m.values); if (m.id !== undefined) reply({ type: 'ack', of: 'setpoint' }); return;
    case 'environment': if (!need()) return;
      if (m.wave_height_m !== undefined) value['vesselModel.wave_height'] = m.wave_height_m;
      if (m.peak_period_s !== undefined) value['vesselModel.peak_period'] = m.peak_period_s;
      if (m.wave_direction_rad !== undefined) value['vesselModel.wave_direction'] = m.wave_direction_rad;
      return reply({ type: 'ack', of: 'environment' });
    case 'sim': if (!need()) return; if (m.command === 'pause') paused = true; if (m.command === 'resume') paused = false;
      return reply({ type: 'ack', of: 'sim' });
    default: return reply({ type: 'error', code: 'unknown_type', message: m.type });
  }
}

function parse_frames(c, chunk) {
  c.buffer = Buffer.concat([c.buffer, chunk]);
  for (;;) {
    const b = c.buffer;
    if (b.length < 2) return;
    let len = b[1] & 127, off = 2;
    if (len === 126) { if (b.length < 4) return; len = b.readUInt16BE(2); off = 4; }
    if (b.length < off + 4 + len) return;
    const mask = b.subarray(off, off + 4);
    const payload = Buffer.from(b.subarray(off + 4, off + 4 + len));
    for (let i = 0; i < len; ++i) payload[i] ^= mask[i % 4];
    c.buffer = b.subarray(off + 4 + len);
    if ((b[0] & 15) === 8) { c.socket.end(); return; }
    if ((b[0] & 15) === 1) { try { on_message(c, JSON.parse(payload.toString())); } catch (e) { /* ignore */ } }
  }
}

const server = http.createServer((req, res) => {
  if (req.url === '/healthz') { res.end(JSON.stringify({ status: 'ok', t })); return; }
  const file = path.join(DIST, req.url === '/' ? 'index.html' : req.url.split('?')[0]);
  if (!file.startsWith(DIST) || !fs.existsSync(file)) { res.statusCode = 404; res.end(); return; }
  res.setHeader('content-type', TYPES[path.extname(file)] || 'application/octet-stream');
  res.end(fs.readFileSync(file));
});
server.on('upgrade', (req, socket) => {
  const accept = crypto.createHash('sha1').update(`${req.headers['sec-websocket-key']}258EAFA5-E914-47DA-95CA-C5AB0DC85B11`).digest('base64');
  socket.write(`HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Accept: ${accept}\r\nSec-WebSocket-Protocol: marops.v1\r\n\r\n`);
  const c = { id: `c${next_client++}`, socket, buffer: Buffer.alloc(0), sub: null };
  clients.add(c);
  socket.on('data', (d) => parse_frames(c, d));
  socket.on('close', () => { clients.delete(c); if (holder === c) holder = null; });
  socket.on('error', () => {});
});

setInterval(() => {
  if (paused) return;
  const dt = 0.05;
  t += dt; step += 5;
  const hs = value['vesselModel.wave_height'];
  value[`${VM}.angularDisplacement.roll`] = 0.02 * hs * Math.sin(2 * Math.PI * t / 6);
  value[`${VM}.angularDisplacement.pitch`] = 0.01 * hs * Math.sin(2 * Math.PI * t / 5);
  value[`${VM}.ned.down`] = 0.3 * hs * Math.sin(2 * Math.PI * t / 8);
  value[`${VM}.ned.north`] = 0.5 * Math.sin(t / 30);
  value['vesselModel.wave_elevation'] = 0.5 * hs * Math.sin(2 * Math.PI * t / 10);
  for (let i = 1; i <= 4; ++i) value[`crane.state[${i}]`] += dt * value[`crane.craneSetPoint1[${i}]`];
  value['crane.tipPosition[3]'] = -10;
  value['crane.loadPosition[1]'] = 0.3 * Math.sin(t / 3);
  value['crane.loadPosition[3]'] = -4;
  value['powerPlant.Ptot'] = 2e5 + 1e4 * Math.sin(t);
  for (const c of clients) if (c.sub) send(c, { type: 'telemetry', t, step, values: c.sub.map((n) => (typeof value[n] === 'boolean' ? +value[n] : value[n])), dropped: 0 });
}, 50);
setInterval(() => { for (const c of clients) send(c, { type: 'status', state: paused ? 'paused' : 'running', t, step, rtf: { target: 1, total: 1, rolling: 1 }, lateness_s: { p50: 0, p99: 0.0004, max: 0.001 } }); }, 1000);

server.listen(PORT, '127.0.0.1', () => console.log(`mock marops on http://127.0.0.1:${PORT}/`));
