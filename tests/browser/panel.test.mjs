// The operator panel in a real headless chromium against a real `marops serve` (default scenario, or
// MAROPS_BROWSER_SCENARIO): loads without console errors, connects, telemetry advances, the served hull is drawn
// (a mesh with the served vertex and triangle counts, the box hidden), the slew slider slews the
// crane, a sea-state preset changes Hs, the lease is taken and released, a second page without the lease cannot
// drive, and a mocked navigator.getGamepads() drives the crane.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { launch_browser, open_page, screenshot, start_server, until } from './harness.mjs';

let SLEW = 'crane.slewAngle'; // or crane.state[1] (theta1), whichever the scenario has
const SLEW_SETPOINT = 'crane.craneSetPoint1[1]';
const HS = 'vesselModel.wave_height';

// A gamepad whose axes and buttons the test sets through window.__mock_pad (standard mapping: 4 axes, 17 buttons).
const GAMEPAD_MOCK = () => {
  const pad = {
    id: 'mock gamepad (standard)', index: 0, connected: true, mapping: 'standard', timestamp: 0,
    axes: [0, 0, 0, 0], buttons: Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 })),
  };
  window.__mock_pad = pad;
  Object.defineProperty(navigator, 'getGamepads', { configurable: true, value: () => [pad, null, null, null] });
};

const read = (page, name) => page.evaluate((n) => window.marops.value(n) ?? null, name);
const frame_time = (page) => page.evaluate(() => (window.marops.frame ? window.marops.frame.t : null));

describe('browser operator panel', () => {
  let server, browser, a, b;

  before(async () => {
    server = await start_server({ scenario: process.env.MAROPS_BROWSER_SCENARIO });
    browser = await launch_browser();
  });

  after(async () => {
    if (browser) await browser.close();
    if (server) await server.stop();
  });

  test('the page loads without console errors and connects', async () => {
    a = await open_page(browser.context, `${server.url}/`, { init_script: GAMEPAD_MOCK });
    await a.page.waitForFunction(() => document.getElementById('conn-state').textContent === 'open', null, { timeout: 15000 });
    await a.page.waitForFunction(() => (window.marops.frames || 0) > 3, null, { timeout: 15000 });
    const scenario = await a.page.textContent('#scenario-name');
    assert.notEqual(scenario, 'n/a');
    SLEW = await a.page.evaluate(() => window.marops.catalogue.first('crane.slewAngle', 'crane.state[1]'));
    assert.ok(SLEW, 'the scenario has a crane slew angle');
    assert.deepEqual(a.errors, []);
  });

  test('telemetry advances and the 3-D view renders (or says why not)', async () => {
    const t0 = await frame_time(a.page);
    const t1 = await until(async () => { const t = await frame_time(a.page); return t > t0 + 0.2 ? t : null; }, 'simulation time to advance');
    assert.ok(t1 > t0);
    const view = await a.page.evaluate(() => ({ ok: window.marops.scene_ok, rendered: window.marops.rendered || 0,
      fallback: !document.getElementById('scene-fallback').hidden }));
    assert.ok(view.ok ? view.rendered > 0 : view.fallback, JSON.stringify(view));
    assert.match(await a.page.textContent('#sim-time'), /^\d+\.\d\d s$/);
    await screenshot(a.page, 'panel_connected');
  });

  test('the 3-D view draws the served hull instead of the box', async (t) => {
    const served = await (await fetch(`${server.url}/hull.json`)).json();
    assert.ok(served.hull, 'the scenario declares a scene hull');
    const view = await a.page.evaluate(() => ({ ok: window.marops.scene_ok, error: window.marops.scene_error,
      webgl: !!document.createElement('canvas').getContext('webgl') }));
    assert.ok(view.ok || !view.webgl, `the browser has WebGL but the 3-D view failed: ${view.error}`);
    if (!view.ok) { t.skip('no WebGL: nothing is drawn'); return; }
    const drawn = await until(() => a.page.evaluate(() => { const d = window.marops.hull_drawn(); return d && d.served ? d : null; }),
      'the served hull in the scene');
    assert.equal(drawn.vertices, served.hull.vertex_count);
    assert.equal(drawn.triangles, served.hull.triangle_count);
    assert.equal(drawn.normals, served.hull.vertex_count, 'a normal per vertex');
    assert.equal(drawn.visible, true);
    assert.equal(drawn.box_visible, false);
    await screenshot(a.page, 'panel_served_hull');
    assert.deepEqual(a.errors, []);
  });

  test('take control', async () => {
    assert.equal(await a.page.isDisabled('#sp-slew'), true, 'the slew slider is disabled before taking control');
    await a.page.click('#take-control');
    await a.page.waitForFunction(() => document.getElementById('lease-state').textContent === 'you', null, { timeout: 5000 });
    assert.equal(await a.page.isDisabled('#sp-slew'), false);
    assert.equal(await a.page.isDisabled('#release-control'), false);
  });

  test('moving the slew slider slews the crane', async () => {
    const before_rad = await read(a.page, SLEW);
    assert.equal(typeof before_rad, 'number', `${SLEW} is in the telemetry`);
    // Half of the slider's positive range, held (the panel refreshes the set-point against the dead-man).
    await a.page.evaluate(() => {
      const s = document.getElementById('sp-slew');
      s.value = String(Number(s.max) / 2);
      s.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await until(async () => (await read(a.page, SLEW_SETPOINT)) > 0, 'the slew set-point to arrive');
    const moved = await until(async () => {
      const x = await read(a.page, SLEW);
      return x - before_rad > 0.02 ? x : null;
    }, 'the slew angle to increase by 0.02 rad', 15000);
    assert.ok(moved > before_rad);
    await screenshot(a.page, 'panel_slewing');
    await a.page.click('#crane-stop');
    await until(async () => (await read(a.page, SLEW_SETPOINT)) === 0, 'the slew set-point back to 0');
  });

  test('a sea-state preset changes the wave height', async () => {
    const hs0 = await read(a.page, HS);
    assert.equal(typeof hs0, 'number', `${HS} is in the telemetry`);
    const target = Math.abs(hs0 - 2.5) < 1e-6 ? 'slight' : 'tough';
    const expected = target === 'tough' ? 2.5 : 0.5;
    await a.page.click(`[data-preset=${target}]`);
    await until(async () => Math.abs((await read(a.page, HS)) - expected) < 1e-9, `Hs to become ${expected} m`);
    await a.page.waitForTimeout(1500); // let the sea build in the picture for the screenshot
    await screenshot(a.page, `panel_sea_${target}`);
  });

  test('plots pause and export what they show as CSV', async () => {
    await a.page.click('#plots-pause');
    const [download] = await Promise.all([
      a.page.waitForEvent('download', { timeout: 5000 }),
      a.page.click('.plot-card[data-plot="motion"] header button'),
    ]);
    const file = await download.path();
    const text = (await import('node:fs')).readFileSync(file, 'utf8').trim().split('\n');
    assert.match(text[0], /^"t_s","roll \(vesselModel\.cgShipMotion\.angularDisplacement\.roll\)"/);
    assert.ok(text.length > 10, `${text.length} lines`);
    const shown = await a.page.evaluate(() => window.marops.plots.plots.find((p) => p.def.id === 'motion').u.data[0].length);
    assert.equal(text.length - 1, shown, 'one CSV row per point shown');
    await a.page.click('#plots-pause');
  });

  test('a second page without the lease cannot drive', async () => {
    b = await open_page(browser.context, `${server.url}/`);
    await b.page.waitForFunction(() => (window.marops.frames || 0) > 3, null, { timeout: 15000 });
    await b.page.waitForFunction(() => document.getElementById('lease-state').textContent.startsWith('held by'), null, { timeout: 5000 });
    assert.equal(await b.page.isDisabled('#sp-slew'), true);
    assert.equal(await b.page.isDisabled('#take-control'), false);
    // Taking control while it is held is refused, and so is a set-point sent straight through the protocol module.
    await b.page.click('#take-control');
    await until(() => b.page.evaluate(() => window.marops.messages.some((m) => /lease_held|held/.test(m))), 'the lease_held refusal');
    const code = await b.page.evaluate((n) => window.marops.conn.setpoint({ [n]: 0.05 }).then(() => 'accepted', (e) => e.code), SLEW_SETPOINT);
    assert.equal(code, 'not_controller');
    assert.equal(await read(a.page, SLEW_SETPOINT), 0);
    assert.deepEqual(b.errors, []);
    await screenshot(b.page, 'second_page_observer');
  });

  test('a mocked gamepad drives the crane', async () => {
    const before_rad = await read(a.page, SLEW);
    await a.page.evaluate(() => { window.__mock_pad.axes[0] = 0.8; });
    await until(() => a.page.evaluate(() => document.getElementById('gamepad-state').textContent.startsWith('mock gamepad')), 'the gamepad to be seen');
    await until(async () => (await read(a.page, SLEW_SETPOINT)) > 0, 'the gamepad slew set-point');
    await until(async () => (await read(a.page, SLEW)) - before_rad > 0.02, 'the gamepad to slew the crane', 15000);
    // Inside the radial dead zone the command is zero.
    await a.page.evaluate(() => { window.__mock_pad.axes[0] = 0.1; window.__mock_pad.axes[1] = 0.05; });
    await until(async () => (await read(a.page, SLEW_SETPOINT)) === 0, 'zero slew inside the dead zone');
    await a.page.evaluate(() => { window.__mock_pad.axes[0] = 0; window.__mock_pad.axes[1] = 0; });
  });

  test('release control, then the second page can take it', async () => {
    await a.page.click('#release-control');
    await a.page.waitForFunction(() => document.getElementById('lease-state').textContent === 'free', null, { timeout: 5000 });
    assert.equal(await a.page.isDisabled('#sp-slew'), true);
    await b.page.waitForFunction(() => document.getElementById('lease-state').textContent === 'free', null, { timeout: 5000 });
    await b.page.click('#take-control');
    await b.page.waitForFunction(() => document.getElementById('lease-state').textContent === 'you', null, { timeout: 5000 });
    await a.page.waitForFunction(() => document.getElementById('lease-state').textContent.startsWith('held by'), null, { timeout: 5000 });
    await b.page.click('#release-control');
    assert.deepEqual(a.errors, []);
    assert.deepEqual(b.errors, []);
  });
});
