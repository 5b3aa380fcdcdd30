// Scripted marops.v1 client (docs/protocol.md): connect, subscribe, take control, slew the crane for a few seconds,
// read the vessel's roll, give control back and print what happened.
//
//   node slew_and_read_roll.mjs [--url ws://127.0.0.1:8080/ws] [--seconds 5] [--slew 0.05] [--token T]
//
// Exit code 0 on success, 1 on a protocol or connection error, 2 when the scenario has no crane to slew.
import WebSocket from 'ws';

function parseArgs(argv) {
  const args = { url: process.env.MAROPS_URL || 'ws://127.0.0.1:8080/ws', seconds: 5, slew: 0.05, token: process.env.MAROPS_TOKEN || '' };
  for (let i = 2; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, '');
    if (!(key in args)) throw new Error(`unknown option ${argv[i]}`);
    args[key] = typeof args[key] === 'number' ? Number(argv[i + 1]) : argv[i + 1];
  }
  return args;
}

const args = parseArgs(process.argv);
const SLEW = 'crane.craneSetPoint1[1]';
const SLEW_ANGLE = 'crane.slewAngle';
const ROLL = 'vesselModel.cgShipMotion.angularDisplacement.roll';
const deg = (rad) => (rad * 180) / Math.PI;

const ws = new WebSocket(args.url, 'marops.v1');
let nextId = 1;
const pending = new Map(); // id -> {resolve, reject}
const listeners = new Set();

// Sends a request and resolves with the reply carrying the same id (rejects on an error reply).
function request(message) {
  const id = nextId++;
  ws.send(JSON.stringify({ ...message, id }));
  return new Promise((resolve, reject) => {
    pending.set(id, { resolve, reject });
    setTimeout(() => {
      if (pending.delete(id)) reject(new Error(`no reply to ${message.type} within 5 s`));
    }, 5000);
  });
}

ws.on('message', (data) => {
  const message = JSON.parse(data.toString());
  if (message.id !== undefined && pending.has(message.id)) {
    const { resolve, reject } = pending.get(message.id);
    pending.delete(message.id);
    if (message.type === 'error') reject(new Error(`${message.code}: ${message.message}`));
    else resolve(message);
    return;
  }
  if (message.type === 'error') console.error(`server error ${message.code}: ${message.message}`);
  if (message.type === 'alarm') console.log(`alarm ${message.name} ${message.active ? 'ON' : 'off'}: ${message.message}`);
  for (const listener of listeners) listener(message);
});

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

async function main() {
  await new Promise((resolve, reject) => {
    ws.once('open', resolve);
    ws.once('error', reject);
  });
  console.log(`connected to ${args.url} (subprotocol ${ws.protocol})`);
  const welcome = await request({ type: 'hello', protocol: 'marops.v1', client: 'scripted-js', ...(args.token ? { token: args.token } : {}) });
  console.log(`scenario ${welcome.scenario.name}: ${welcome.variables.length} variables, step ${welcome.scenario.base_step_s} s, state ${welcome.state}`);
  if (!welcome.operator_inputs.includes(SLEW)) {
    console.error(`${SLEW} is not an operator input of '${welcome.scenario.name}': start the server with the crane scenario`);
    return 2;
  }
  const names = new Set(welcome.variables.map((v) => v.name));
  const wanted = [SLEW, SLEW_ANGLE, ROLL].filter((n) => names.has(n));
  const subscribed = await request({ type: 'subscribe', variables: wanted, rate_hz: 20 });
  console.log(`subscribed to ${subscribed.variables.join(', ')} at ${subscribed.rate_hz} Hz`);
  const column = Object.fromEntries(subscribed.variables.map((n, i) => [n, i]));

  // Statistics from telemetry.
  const stats = { frames: 0, dropped: 0, firstT: null, lastT: null, slewStart: null, slewEnd: null, rollMin: Infinity, rollMax: -Infinity, rollLast: NaN, appliedAt: null };
  let slewSentAt = null;
  listeners.add((m) => {
    if (m.type !== 'telemetry') return;
    stats.frames += 1;
    stats.dropped = m.dropped;
    stats.firstT ??= m.t;
    stats.lastT = m.t;
    if (SLEW_ANGLE in column) {
      const a = m.values[column[SLEW_ANGLE]];
      stats.slewStart ??= a;
      stats.slewEnd = a;
    }
    if (ROLL in column) {
      const r = m.values[column[ROLL]];
      stats.rollMin = Math.min(stats.rollMin, r);
      stats.rollMax = Math.max(stats.rollMax, r);
      stats.rollLast = r;
    }
    if (slewSentAt !== null && stats.appliedAt === null && m.values[column[SLEW]] === args.slew) {
      stats.appliedAt = performance.now() - slewSentAt;
    }
  });

  const control = await request({ type: 'control_acquire', ...(args.token ? { token: args.token } : {}) });
  console.log(`control granted (holder ${control.holder})`);
  console.log(`slewing at ${args.slew} rad/s for ${args.seconds} s ...`);
  slewSentAt = performance.now();
  const until = Date.now() + args.seconds * 1000;
  while (Date.now() < until) {
    // Re-sent every 100 ms: the dead-man (0.5 s) would set it back to zero otherwise.
    ws.send(JSON.stringify({ type: 'setpoint', values: { [SLEW]: args.slew } }));
    await sleep(100);
  }
  await request({ type: 'setpoint', values: { [SLEW]: 0 } });
  await sleep(300);
  await request({ type: 'control_release' });
  const status = await request({ type: 'status' });

  console.log('--- results ---');
  console.log(`telemetry frames: ${stats.frames} (simulated ${stats.firstT?.toFixed(2)} s .. ${stats.lastT?.toFixed(2)} s), dropped by the server: ${stats.dropped}`);
  if (stats.appliedAt !== null) console.log(`first frame showing the slew set-point: ${stats.appliedAt.toFixed(1)} ms after sending it`);
  if (stats.slewStart !== null) console.log(`slew angle: ${deg(stats.slewStart).toFixed(2)} deg -> ${deg(stats.slewEnd).toFixed(2)} deg`);
  if (Number.isFinite(stats.rollMin)) {
    console.log(`roll: last ${deg(stats.rollLast).toFixed(3)} deg, min ${deg(stats.rollMin).toFixed(3)} deg, max ${deg(stats.rollMax).toFixed(3)} deg`);
  }
  console.log(`server: state ${status.state}, t ${status.t.toFixed(2)} s, rtf ${status.rtf.rolling.toFixed(3)}, lateness p99 ${(status.lateness_s.p99 * 1e3).toFixed(2)} ms, overruns ${status.overruns}`);
  return 0;
}

main()
  .then((code) => {
    ws.close(1000, 'done');
    process.exitCode = code;
  })
  .catch((error) => {
    console.error(`error: ${error.message}`);
    ws.close();
    process.exitCode = 1;
  });
