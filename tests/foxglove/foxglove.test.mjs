// marops serve speaks foxglove.websocket.v1 beside marops.v1 (docs/foxglove.md): the @foxglove/ws-protocol client
// against a real server running the Gunnerus crane scenario, with a marops.v1 client side by side.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { createRequire } from 'node:module';

import WebSocket from 'ws';
import Ajv from 'ajv';

import { start_marops } from '../common/serve.mjs';
import { by_topic, collect, foxglove_client as connect } from './client.mjs';

const require = createRequire(import.meta.url);
const official = require('@foxglove/schemas/jsonschema');

let server;
before(async () => { server = await start_marops({ scenario: 'scenarios/gunnerus_crane.json' }); });
after(async () => { if (server) await server.stop(); });

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const foxglove_client = (query = '') => connect(server.port, query);

// A marops.v1 client: hello, then the telemetry of `variables` (frames by step).
async function marops_client(variables) {
  const ws = new WebSocket(`ws://127.0.0.1:${server.port}/ws`, ['marops.v1']);
  await new Promise((resolve, reject) => { ws.once('open', resolve); ws.once('error', reject); });
  const frames = new Map();
  let names = null;
  ws.on('message', (raw) => {
    const m = JSON.parse(raw.toString());
    if (m.type === 'subscribed') names = m.variables;
    if (m.type === 'telemetry' && names) {
      const row = {};
      names.forEach((n, k) => { row[n] = m.values[k]; });
      frames.set(Math.round(m.t * 1e9), row);
    }
  });
  ws.send(JSON.stringify({ type: 'hello', protocol: 'marops.v1', client: 'foxglove-test' }));
  ws.send(JSON.stringify({ type: 'subscribe', variables }));
  return { ws, frames, close: () => ws.close() };
}

test('serverInfo announces the time capability and advertise lists every channel with a valid JSON Schema', async () => {
  const fox = await foxglove_client();
  try {
    for (const c of ['time', 'clientPublish', 'services']) assert.ok(fox.server_info.capabilities.includes(c), c);
    assert.match(fox.server_info.name, /^marops /);
    const topics = [...fox.channels.values()].map((c) => c.topic);
    for (const t of ['/marops/vesselModel', '/marops/crane', '/tf', '/scene', '/log']) assert.ok(topics.includes(t), `${t} in ${topics}`);
    const ajv = new Ajv({ strict: false, allErrors: true });
    for (const c of fox.channels.values()) {
      assert.equal(c.encoding, 'json');
      const schema = JSON.parse(c.schema);
      assert.ok(ajv.validateSchema(schema), `${c.topic}: ${ajv.errorsText(ajv.errors)}`);
      ajv.compile(schema);
    }
  } finally { fox.close(); }
});

test('subscribed messages validate against their advertised schemas and the official Foxglove ones', async () => {
  const fox = await foxglove_client();
  try {
    const topics = ['/marops/vesselModel', '/marops/crane', '/tf'];
    const got = await collect(fox, topics, 3);
    const ajv = new Ajv({ strict: false, allErrors: true });
    const transform = ajv.compile(official.FrameTransform);
    for (const t of topics) {
      const validate = ajv.compile(JSON.parse(by_topic(fox.channels, t).schema));
      for (const { message, timestamp } of got.get(t)) {
        assert.ok(validate(message), `${t}: ${ajv.errorsText(validate.errors)}`);
        const stamp = BigInt(message.timestamp?.sec ?? message.transforms[0].timestamp.sec) * 1000000000n +
          BigInt(message.timestamp?.nsec ?? message.transforms[0].timestamp.nsec);
        assert.equal(stamp, timestamp, 'the message-data timestamp is the message time (simulation time)');
      }
    }
    for (const { message } of got.get('/tf')) {
      for (const tr of message.transforms) assert.ok(transform(tr), ajv.errorsText(transform.errors));
    }
  } finally { fox.close(); }
});

test('time frames carry the simulation time and advance', async () => {
  const fox = await foxglove_client();
  try {
    const times = [];
    await new Promise((resolve) => fox.client.on('time', ({ timestamp }) => { times.push(timestamp); if (times.length >= 5) resolve(); }));
    for (let k = 1; k < times.length; ++k) assert.ok(times[k] > times[k - 1]);
  } finally { fox.close(); }
});

// ---- frames against the marops.v1 telemetry ----

function quat_rotate(q, v) {  // q = {x, y, z, w}, v = [x, y, z]
  const { x, y, z, w } = q;
  const tx = 2 * (y * v[2] - z * v[1]), ty = 2 * (z * v[0] - x * v[2]), tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}
function world_position(transforms, frame) {
  const chain = [];
  for (let f = frame; f !== 'world';) {
    const t = transforms.find((tr) => tr.child_frame_id === f);
    assert.ok(t, `a transform to ${f}`);
    chain.unshift(t);
    f = t.parent_frame_id;
  }
  // p_world = T1 * T2 * ... * Tn * 0
  let p = [0, 0, 0];
  for (let k = chain.length - 1; k >= 0; --k) {
    const r = quat_rotate(chain[k].rotation, p);
    p = [r[0] + chain[k].translation.x, r[1] + chain[k].translation.y, r[2] + chain[k].translation.z];
  }
  return p;
}
const enu = (n, e, d) => [e, n, -d];
const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

test('frame transforms chain world -> payload and match the marops.v1 telemetry of the same step', async () => {
  const vm = 'vesselModel.cgShipMotion';
  const variables = [`${vm}.ned.north`, `${vm}.ned.east`, `${vm}.ned.down`, 'crane.tipPosition[*]', 'crane.loadPosition[*]',
    'crane.tipPositionShipFrame[*]', 'crane.input_cg_x_rel_ap', 'crane.input_cg_y_rel_cl', 'crane.input_cg_z_rel_bl'];
  const marops = await marops_client(variables);
  const fox = await foxglove_client();
  try {
    const got = await collect(fox, ['/tf'], 10);
    await sleep(200);  // the marops.v1 frames of the same steps
    let compared = 0;
    const worst = { payload: 0, tip_world: 0, tip_vessel: 0 };
    for (const { timestamp, message } of got.get('/tf')) {
      const row = marops.frames.get(Number(timestamp));
      if (!row) continue;
      const tr = message.transforms;
      const frames = tr.map((t) => t.child_frame_id);
      for (const f of ['vesselModel', 'crane/base', 'crane/slew', 'crane/main_boom', 'crane/outer_boom', 'crane/tip', 'crane/payload']) {
        assert.ok(frames.includes(f), `${f} in ${frames}`);
      }
      // The vessel's origin is its CG position, NED turned to ENU: the same numbers.
      const v = world_position(tr, 'vesselModel');
      assert.ok(distance(v, enu(row[`${vm}.ned.north`], row[`${vm}.ned.east`], row[`${vm}.ned.down`])) < 1e-9);
      // The payload is where the crane's loadPosition says (rounding of a few products of 100-m numbers: 1e-6 m).
      const payload = world_position(tr, 'crane/payload');
      const payload_error = distance(payload, enu(row['crane.loadPosition[1]'], row['crane.loadPosition[2]'], row['crane.loadPosition[3]']));
      assert.ok(payload_error < 1e-6);
      // The tip through the links lands on the crane's tipPosition. The crane takes the vessel's pose one base step
      // (0.01 s) late (Jacobi coupling, docs/architecture.md) while the world -> vessel transform is the vessel's own
      // output of this step, so they differ by the tip's motion over one step: below 0.05 m at tip speeds under
      // 5 m/s, far above anything the crane does here.
      const tip = world_position(tr, 'crane/tip');
      const tip_error = distance(tip, enu(row['crane.tipPosition[1]'], row['crane.tipPosition[2]'], row['crane.tipPosition[3]']));
      assert.ok(tip_error < 0.05);
      // In the vessel's frame the tip is the crane's own tipPositionShipFrame (rel AP/BL, y starboard) less the CG,
      // turned to FLU: exact up to rounding.
      const vt = tr.find((t) => t.child_frame_id === 'vesselModel');
      const inv = { x: -vt.rotation.x, y: -vt.rotation.y, z: -vt.rotation.z, w: vt.rotation.w };
      const rel = quat_rotate(inv, [tip[0] - vt.translation.x, tip[1] - vt.translation.y, tip[2] - vt.translation.z]);
      const expected = [row['crane.tipPositionShipFrame[1]'] - row['crane.input_cg_x_rel_ap'],
        -(row['crane.tipPositionShipFrame[2]'] - row['crane.input_cg_y_rel_cl']),
        row['crane.tipPositionShipFrame[3]'] - row['crane.input_cg_z_rel_bl']];
      assert.ok(distance(rel, expected) < 1e-6, `tip in the vessel frame ${rel} vs ${expected}`);
      worst.payload = Math.max(worst.payload, payload_error);
      worst.tip_world = Math.max(worst.tip_world, tip_error);
      worst.tip_vessel = Math.max(worst.tip_vessel, distance(rel, expected));
      ++compared;
    }
    console.log(`worst deviation over ${compared} steps (m): ${JSON.stringify(worst)}`);
    assert.ok(compared >= 5, `compared ${compared} steps with both protocols' numbers`);
  } finally {
    fox.close();
    marops.close();
  }
});

test('a marops.v1 client and a Foxglove client run side by side and count as two clients', async () => {
  const marops = await marops_client(['crane.slewAngle']);
  const fox = await foxglove_client();
  try {
    const got = await collect(fox, ['/marops/crane'], 5);
    assert.equal(got.get('/marops/crane').length >= 5, true);
    assert.ok(marops.frames.size > 0, 'the marops.v1 client keeps receiving telemetry');
    const health = await (await fetch(`http://127.0.0.1:${server.port}/healthz`)).json();
    assert.ok(health.clients >= 2, JSON.stringify(health));
  } finally {
    fox.close();
    marops.close();
  }
});

test('the scene draws the hull of GET /hull.json in the vessel frame once, then the crane links', async () => {
  const hull = (await (await fetch(`http://127.0.0.1:${server.port}/hull.json`)).json()).hull;
  assert.ok(hull, 'the crane scenario has a scene hull');
  const fox = await foxglove_client();
  try {
    const got = await collect(fox, ['/scene'], 3);
    const ajv = new Ajv({ strict: false, allErrors: true });
    const advertised = ajv.compile(JSON.parse(by_topic(fox.channels, '/scene').schema));
    const update = ajv.compile(official.SceneUpdate);
    for (const { message } of got.get('/scene')) {
      assert.ok(advertised(message), ajv.errorsText(advertised.errors));
      assert.ok(update(message), ajv.errorsText(update.errors));
    }
    const [first, second] = got.get('/scene').map((m) => m.message);
    const drawn = first.entities.find((e) => e.id === 'hull');
    assert.ok(drawn, 'the first message carries the hull');
    assert.equal(drawn.frame_id, hull.instance);
    const tri = drawn.triangles[0];
    assert.equal(tri.indices.length, hull.triangle_count * 3);
    assert.equal(tri.points.length, hull.vertex_count);
    // The same vertices, body axes (y starboard, z down) turned to the vessel frame (y port, z up).
    for (const k of [0, Math.floor(hull.vertex_count / 2), hull.vertex_count - 1]) {
      assert.deepEqual([tri.points[k].x, tri.points[k].y, tri.points[k].z],
        [hull.vertices[3 * k], -hull.vertices[3 * k + 1], -hull.vertices[3 * k + 2]]);
    }
    assert.ok(!second.entities.some((e) => e.id === 'hull'), 'the hull is not sent again');
    const ids = second.entities.map((e) => e.id);
    for (const id of ['crane/column', 'crane/main_boom', 'crane/outer_boom', 'crane/wire_and_payload']) assert.ok(ids.includes(id), `${id} in ${ids}`);
  } finally { fox.close(); }
});

// Calls a service; resolves with the parsed response, rejects with a failure's message.
let next_call = 1;
function call(fox, name, request) {
  const service = fox.services.get(name);
  assert.ok(service, `service ${name} advertised`);
  const callId = next_call++;
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no answer from ${name}`)), 10000);
    fox.client.on('serviceCallResponse', (r) => {
      if (r.callId !== callId) return;
      clearTimeout(timer);
      resolve(JSON.parse(new TextDecoder().decode(r.data)));
    });
    fox.client.on('serviceCallFailure', (f) => {
      if (f.callId !== callId) return;
      clearTimeout(timer);
      reject(new Error(f.message));
    });
    fox.client.sendServiceCallRequest({ serviceId: service.id, callId, encoding: 'json',
      data: new TextEncoder().encode(JSON.stringify(request)) });
  });
}

test('clientPublish of a slew set-point moves the crane only while the client holds the lease; out of range is refused', async () => {
  const fox = await foxglove_client();
  try {
    let slew = null;
    const crane = by_topic(fox.channels, '/marops/crane');
    const sub = fox.client.subscribe(crane.id);
    fox.client.on('message', ({ subscriptionId, data }) => {
      if (subscriptionId === sub) slew = JSON.parse(new TextDecoder().decode(data)).slewAngle;
    });
    const channel = fox.client.advertise({ topic: '/marops/setpoint', encoding: 'json', schemaName: 'marops.setpoint' });
    const publish = (value) => fox.client.sendMessage(channel,
      new TextEncoder().encode(JSON.stringify({ values: { 'crane.craneSetPoint1[1]': value } })));
    // Repeated at 20 Hz, as a set-point must be (the dead-man sets a one-shot one back to zero).
    const hold = async (value, ms) => { for (const end = Date.now() + ms; Date.now() < end; await sleep(50)) publish(value); };
    while (slew === null) await sleep(20);

    const before = slew;
    await hold(0.05, 1000);
    assert.ok(Math.abs(slew - before) < 0.002, `no lease: the slew stays (moved ${slew - before} rad)`);
    assert.ok(fox.statuses.some((s) => /not_controller/.test(s.message)), JSON.stringify(fox.statuses.slice(-3)));

    const granted = await call(fox, '/marops/control_acquire', {});
    assert.equal(granted.you, true);
    const start = slew;
    await hold(0.05, 1000);
    assert.ok(slew - start > 0.02, `with the lease the crane slews (moved ${slew - start} rad in 1 s at 0.05 rad/s)`);

    const refusals = fox.statuses.length;
    publish(1000.0);
    const deadline = Date.now() + 5000;
    while (fox.statuses.length === refusals && Date.now() < deadline) await sleep(20);
    assert.ok(fox.statuses.slice(refusals).some((s) => /out_of_range/.test(s.message)), JSON.stringify(fox.statuses.slice(refusals)));

    publish(0.0);
    const released = await call(fox, '/marops/control_release', {});
    assert.equal(released.you, false);
    await assert.rejects(call(fox, '/marops/sim', { command: 'pause' }), /not_controller/);
  } finally { fox.close(); }
});

test('refusals come back as status messages', async () => {
  const fox = await foxglove_client();
  try {
    fox.ws.send(JSON.stringify({ op: 'subscribe', subscriptions: [{ id: 1, channelId: 999999 }] }));
    fox.ws.send(JSON.stringify({ op: 'subscribeParameterUpdates', parameterNames: [] }));  // not offered
    const deadline = Date.now() + 5000;
    while (fox.statuses.length < 2 && Date.now() < deadline) await sleep(20);
    assert.ok(fox.statuses.some((s) => /no channel 999999/.test(s.message)), JSON.stringify(fox.statuses));
    assert.ok(fox.statuses.some((s) => /subscribeParameterUpdates.*parameters/.test(s.message)), JSON.stringify(fox.statuses));
  } finally { fox.close(); }
});

// ---- parameters ----

// Sends getParameters or setParameters with a fresh id; resolves with the parameterValues answering it.
let next_request = 1;
function parameters(fox, op, body) {
  const id = `req-${next_request++}`;
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no parameterValues for ${id}`)), 10000);
    fox.client.on('parameterValues', (m) => {
      if (m.id !== id) return;
      clearTimeout(timer);
      resolve(new Map(m.parameters.map((p) => [p.name, p])));
    });
    fox.ws.send(JSON.stringify({ op, ...body, id }));
  });
}

// A number as the server's messages print it (12 significant digits).
const text = (x) => String(Number(x.toPrecision(12)));

// The marops.v1 welcome of a fresh client: the catalogue the parameters must agree with.
async function welcome() {
  const ws = new WebSocket(`ws://127.0.0.1:${server.port}/ws`, ['marops.v1']);
  await new Promise((resolve, reject) => { ws.once('open', resolve); ws.once('error', reject); });
  const got = new Promise((resolve) => ws.on('message', (raw) => {
    const m = JSON.parse(raw.toString());
    if (m.type === 'welcome') resolve(m);
  }));
  ws.send(JSON.stringify({ type: 'hello', protocol: 'marops.v1', client: 'foxglove-test' }));
  const w = await got;
  ws.close();
  return w;
}

test('the parameters capability lists the operator inputs and environment fields of the catalogue', async () => {
  const fox = await foxglove_client();
  try {
    assert.ok(fox.server_info.capabilities.includes('parameters'));
    const w = await welcome();
    const all = await parameters(fox, 'getParameters', { parameterNames: [] });
    const expected = [...w.operator_inputs, ...Object.keys(w.environment)].sort();
    assert.deepEqual([...all.keys()].sort(), expected);
    const slew = all.get('crane.craneSetPoint1[1]');
    assert.equal(slew.type, 'float64');
    assert.equal(typeof slew.value, 'number');
    const some = await parameters(fox, 'getParameters', { parameterNames: ['wave_height_m', 'no.such'] });
    assert.deepEqual([...some.keys()], ['wave_height_m']);
    assert.ok(fox.statuses.some((s) => /no parameter 'no.such'/.test(s.message)), JSON.stringify(fox.statuses));
  } finally { fox.close(); }
});

test('setParameters takes the marops.v1 path: the lease, the catalogue range (named in the refusal), the dead-man', async () => {
  const fox = await foxglove_client();
  try {
    const w = await welcome();
    const info = w.variables.find((v) => v.name === 'crane.craneSetPoint1[1]');
    assert.ok(info && Number.isFinite(info.max), JSON.stringify(info));
    const height = w.variables.find((v) => v.name === w.environment.wave_height_m);
    const slew = { name: 'crane.craneSetPoint1[1]', value: info.max / 2 };

    let answer = await parameters(fox, 'setParameters', { parameters: [slew] });
    assert.equal(answer.get(slew.name).value, 0, 'without the lease nothing is set');
    assert.ok(fox.statuses.some((s) => /setParameters: not_controller/.test(s.message)), JSON.stringify(fox.statuses.slice(-3)));

    const acquire = fox.services.get('/marops/control_acquire');
    const granted = new Promise((resolve) => fox.client.on('serviceCallResponse', (r) => { if (r.callId === 901) resolve(); }));
    fox.client.sendServiceCallRequest({ serviceId: acquire.id, callId: 901, encoding: 'json', data: new TextEncoder().encode('{}') });
    await granted;

    answer = await parameters(fox, 'setParameters', { parameters: [slew, { name: 'wave_height_m', value: 1.25 }] });
    assert.equal(answer.get(slew.name).value, slew.value);
    assert.equal(answer.get('wave_height_m').value, 1.25);

    // Beyond the catalogue's max: refused, the refusal names the parameter, the value and the range; the connection
    // stays and answers.
    const before_refusal = fox.statuses.length;
    const too_much = info.max * 10;
    answer = await parameters(fox, 'setParameters', { parameters: [{ name: slew.name, value: too_much }] });
    const refusal = fox.statuses.slice(before_refusal).find((s) => /out_of_range/.test(s.message));
    assert.ok(refusal, JSON.stringify(fox.statuses.slice(before_refusal)));
    assert.ok(refusal.message.includes(slew.name) && refusal.message.includes(`= ${text(too_much)} `) &&
      refusal.message.includes(`, ${text(info.max)}]`), refusal.message);
    assert.notEqual(answer.get(slew.name).value, too_much);
    const high = height.max + 1;
    await parameters(fox, 'setParameters', { parameters: [{ name: 'wave_height_m', value: high }] });
    assert.ok(fox.statuses.some((s) => s.message.includes(`'wave_height_m' = ${high} is outside the range`) &&
      s.message.includes(`, ${text(height.max)}]`)), JSON.stringify(fox.statuses.slice(-3)));
    assert.equal(fox.ws.readyState, WebSocket.OPEN);

    // A set-point set once falls back to zero after the dead-man timeout (0.5 s), and says so on /log's alarm.
    const deadline = Date.now() + 10000;
    let now;
    do {
      await sleep(200);
      now = (await parameters(fox, 'getParameters', { parameterNames: [slew.name] })).get(slew.name).value;
    } while (now !== 0 && Date.now() < deadline);
    assert.equal(now, 0, 'the dead-man set the slew set-point back to zero');
    // Environment values are not set-points: they stay.
    assert.equal((await parameters(fox, 'getParameters', { parameterNames: ['wave_height_m'] })).get('wave_height_m').value, 1.25);
  } finally { fox.close(); }
});
