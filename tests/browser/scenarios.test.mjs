// The panel against a scenario without vessel or crane (scenarios/examples/mass_spring_damper.json): it must load
// without console errors, connect, show "n/a" for the missing views (and keep the box: no scene hull), plot the
// scenario's own outputs and offer its operator inputs.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { SOURCE_DIR, launch_browser, open_page, screenshot, start_server, until } from './harness.mjs';

describe('panel with the mass-spring-damper example', () => {
  let server, browser, p;

  before(async () => {
    server = await start_server({ scenario: path.join(SOURCE_DIR, 'scenarios', 'examples', 'mass_spring_damper.json') });
    browser = await launch_browser();
  });

  after(async () => {
    if (browser) await browser.close();
    if (server) await server.stop();
  });

  test('loads, connects and degrades to the views the scenario has', async () => {
    p = await open_page(browser.context, `${server.url}/`);
    await p.page.waitForFunction(() => (window.marops.frames || 0) > 3, null, { timeout: 15000 });
    assert.equal(await p.page.textContent('#scenario-name'), 'mass_spring_damper');
    // The crane sliders are there but marked missing; the crane plots say n/a; the scenario's outputs are plotted.
    assert.equal(await p.page.locator('#crane-sliders .slider-row.missing').count(), 5);
    assert.ok((await p.page.locator('.plot-card .na').count()) >= 4);
    await until(() => p.page.locator('.plot-card[data-plot="generic_msd"]').count(), 'a plot of msd outputs');
    // The operator input push.offset gets a slider.
    assert.equal(await p.page.locator('#sp-push_offset').count(), 1);
    assert.match(await p.page.textContent('#readout'), /no vessel/);
    // No scene hull: /hull.json says so and the view keeps its box.
    assert.equal((await (await fetch(`${server.url}/hull.json`)).json()).hull, null);
    await p.page.waitForFunction(() => (window.marops.hull_loaded || 0) > 0, null, { timeout: 10000 });
    const drawn = await p.page.evaluate(() => window.marops.hull_drawn());
    if (drawn) assert.deepEqual(drawn, { served: false, box_visible: true });
    await screenshot(p.page, 'panel_mass_spring_damper');
    assert.deepEqual(p.errors, []);
  });

  test('without WebGL the 3-D view says so and nothing logs an error', async () => {
    const bare = await launch_browser({ extra_args: ['--disable-webgl', '--disable-webgl2', '--disable-3d-apis'] });
    try {
      const q = await open_page(bare.context, `${server.url}/`);
      await q.page.waitForFunction(() => (window.marops.frames || 0) > 3, null, { timeout: 15000 });
      assert.equal(await q.page.evaluate(() => window.marops.scene_ok), false);
      assert.equal(await q.page.isVisible('#scene-fallback'), true);
      await until(() => q.page.evaluate(() => document.querySelectorAll('.plot-card .u-wrap').length > 0), 'the plots without WebGL');
      await screenshot(q.page, 'panel_without_webgl');
      assert.deepEqual(q.errors, []);
    } finally {
      await bare.close();
    }
  });

  test('an operator input of another scenario is driven through its slider', async () => {
    await p.page.click('#take-control');
    await p.page.waitForFunction(() => document.getElementById('lease-state').textContent === 'you', null, { timeout: 5000 });
    await p.page.evaluate(() => {
      const s = document.getElementById('sp-push_offset');
      s.value = String(s.max ? Number(s.max) / 2 : 0.5);
      s.dispatchEvent(new Event('input', { bubbles: true }));
      s.dispatchEvent(new Event('change', { bubbles: true }));
    });
    await until(async () => (await p.page.evaluate(() => window.marops.value('push.offset'))) > 0, 'push.offset to change');
    await p.page.click('#release-control');
    assert.deepEqual(p.errors, []);
  });
});
