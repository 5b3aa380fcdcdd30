// Unit tests of the panel's pure functions (no browser): radial dead zone, set-point scaling, the sea components'
// variance, crane kinematics, the protocol module's catalogue and frame.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { radial_dead_zone, DEAD_ZONE } from '../../web_client/src/gamepad.js';
import { scale_command } from '../../web_client/src/controls.js';
import { sea_components, elevation } from '../../web_client/src/sea.js';
import { theta2_from_cl1, theta3_from_cl2, tip_crane_frame, joints_from_state } from '../../web_client/src/crane_kinematics.js';
import { Catalogue, Frame } from '../../web_client/src/protocol.js';

test('radial dead zone: zero inside, continuous at its edge, full at full deflection, direction kept', () => {
  assert.deepEqual(radial_dead_zone(0.1, 0.1), [0, 0]); // r = 0.141 < 0.15
  const [x, y] = radial_dead_zone(DEAD_ZONE + 1e-6, 0);
  assert.ok(Math.abs(x) < 1e-5 && y === 0);
  const [fx, fy] = radial_dead_zone(0, -1);
  assert.ok(Math.abs(fx) < 1e-12 && Math.abs(fy + 1) < 1e-12);
  const [dx, dy] = radial_dead_zone(0.6, 0.8); // r = 1: (0.6, 0.8) exactly
  assert.ok(Math.abs(dx - 0.6) < 1e-12 && Math.abs(dy - 0.8) < 1e-12);
  // A diagonal of 0.12 per axis is inside a radial zone of 0.15 although each axis alone is not past 0.15 either;
  // 0.12 on one axis and 0.1 on the other (r = 0.156) is outside: the zone is round, not square.
  assert.ok(radial_dead_zone(0.12, 0.1)[0] > 0);
});

test('set-point scaling keeps 0 at 0 and maps each sign to its own end', () => {
  assert.equal(scale_command(0, -0.1, 0.2), 0);
  assert.equal(scale_command(1, -0.1, 0.2), 0.2);
  assert.equal(scale_command(-1, -0.1, 0.2), -0.1);
  assert.equal(scale_command(-0.5, 0, 2), 0);
  assert.equal(scale_command(0.5, 0, 2), 1);
});

test('sea components: variance Hs^2/16 and direction "coming from"', () => {
  const hs = 2.5;
  const c = sea_components(hs, 10, 0);
  assert.equal(c.length, 24);
  const variance = c.reduce((s, x) => s + (x.amplitude_m ** 2) / 2, 0);
  assert.ok(Math.abs(variance - (hs * hs) / 16) < 1e-12, `variance ${variance}`);
  // Waves from north (0 rad) travel south: the mean propagation direction is pi.
  const mean = c.reduce((s, x) => s + x.propagation_rad, 0) / c.length;
  assert.ok(Math.abs(mean - Math.PI) < 1e-12);
  // Time average of the elevation's square at one point approaches the variance (sampled over 2000 s; the tolerance
  // of 15 % covers the finite record of a sum of 24 incommensurate cosines).
  let sum = 0; const n = 20000;
  for (let i = 0; i < n; ++i) sum += elevation(c, 10, 20, i * 0.1) ** 2;
  assert.ok(Math.abs(sum / n / variance - 1) < 0.15, `${sum / n} vs ${variance}`);
  assert.deepEqual(sea_components(0, 10, 0), []);
});

test('crane kinematics: joint ranges of physics.md and a tip of the right reach', () => {
  // Strokes cl1 1.1..1.8 m and cl2 1.2..1.9 m map to theta2 -37.6..+51.3 deg and theta3 -23.0..+67.7 deg (sheet values,
  // rounded to 0.1 deg there; we allow 1.5 deg since the sheet's ends are quoted, not derived, and the formula's
  // constants are rounded).
  const deg = (r) => (r * 180) / Math.PI;
  const t2 = [theta2_from_cl1(1.1), theta2_from_cl1(1.8)].map(deg).sort((p, q) => p - q);
  const t3 = [theta3_from_cl2(1.2), theta3_from_cl2(1.9)].map(deg).sort((p, q) => p - q);
  assert.ok(Math.abs(t2[0] + 37.6) < 1.5 && Math.abs(t2[1] - 51.3) < 1.5, `theta2 ${t2}`);
  assert.ok(Math.abs(t3[0] + 23.0) < 1.5 && Math.abs(t3[1] - 67.7) < 1.5, `theta3 ${t3}`);
  // The link dimensions are the crane model's parameters (its parameter set; the panel reads them from the
  // catalogue). The tip stays within the published outreach of 20.3 m and slewing turns it about z.
  const set = JSON.parse(readFileSync(new URL('../../scenarios/parameters/palfinger_pk65002_geometry.json', import.meta.url), 'utf8')).parameters;
  const g = { a: set.a, b: set.b, c: set.c, l0: set.l0, l1: set.l1, l2: set.l2, l3: set.l3 };
  const q = joints_from_state(0, 1.5, 1.5, 11.5);
  const tip = tip_crane_frame(q, g);
  const reach = Math.hypot(tip.x, tip.y);
  assert.ok(reach > 5 && reach < 20.3, `reach ${reach}`);
  const turned = tip_crane_frame({ ...q, theta1: Math.PI / 2 }, g);
  assert.ok(Math.abs(Math.hypot(turned.x, turned.y) - reach) < 1e-9 && Math.abs(turned.z - tip.z) < 1e-12);
});

test('catalogue and frame: missing variables read as undefined, never throw', () => {
  const cat = new Catalogue([{ name: 'crane.state[1]', causality: 'output' }, { name: 'push.offset', causality: 'input', min: -1, max: 1 }], ['push.offset']);
  assert.equal(cat.has('crane.state[1]'), true);
  assert.equal(cat.first('crane.nope', 'crane.state[1]'), 'crane.state[1]');
  assert.equal(cat.is_operator_input('push.offset'), true);
  assert.deepEqual(cat.range('push.offset'), { min: -1, max: 1 });
  assert.deepEqual(cat.instances(), ['crane', 'push']);
  const names = ['crane.state[1]', 'x'];
  const f = new Frame(1.5, 150, names, new Map(names.map((n, i) => [n, i])), [0.25, null], 0);
  assert.equal(f.value('crane.state[1]'), 0.25);
  assert.equal(f.value('x'), undefined);
  assert.equal(f.value('absent'), undefined);
});
