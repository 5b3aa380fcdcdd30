// Helpers of the browser tests: a real `marops serve` child process with the panel (tests/common/serve.mjs), Debian's
// headless chromium through playwright-core, console-error collection and screenshots.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { SOURCE_DIR, sleep, start_marops } from '../common/serve.mjs';

export { SOURCE_DIR };

export const HERE = path.dirname(fileURLToPath(import.meta.url));
export const WEB_DIR = path.join(SOURCE_DIR, 'web_client');
export const CHROMIUM = process.env.MAROPS_CHROMIUM || '/usr/bin/chromium';
export const ARTIFACTS = process.env.MAROPS_BROWSER_ARTIFACTS || path.join(HERE, 'artifacts');

// playwright-core is a dev dependency of the web client (no browser download: it drives Debian's chromium).
const require = createRequire(path.join(WEB_DIR, 'package.json'));
const { chromium } = require('playwright-core');

// Starts `marops serve` on a free port with the given scenario (undefined: the server's default) and the panel's
// files, and waits until /healthz answers (tests/common/serve.mjs). Returns {url, port, process, log(), stop()}.
export function start_server({ scenario, extra_args = [] } = {}) {
  return start_marops({ scenario, extra_args: ['--web', path.join(WEB_DIR, 'dist'), ...extra_args] });
}

// Headless chromium with a fresh profile. SwiftShader gives WebGL without a GPU.
export async function launch_browser({ extra_args = [] } = {}) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'marops-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1400, height: 1000 },
    acceptDownloads: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', ...extra_args],
  });
  return {
    context,
    async close() { await context.close(); fs.rmSync(profile, { recursive: true, force: true }); },
  };
}

// Opens a page that records console errors and uncaught exceptions into page_errors.
export async function open_page(context, url, { init_script } = {}) {
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  if (init_script) await page.addInitScript(init_script);
  await page.goto(url);
  return { page, errors };
}

export async function screenshot(page, name) {
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  const file = path.join(ARTIFACTS, `${name}.png`);
  await page.screenshot({ path: file });
  return file;
}

// Polls fn (in node) until it returns a truthy value or timeout_ms passes; returns the value or throws with what.
export async function until(fn, what, timeout_ms = 10000, period_ms = 100) {
  const deadline = Date.now() + timeout_ms;
  let last;
  for (;;) {
    last = await fn();
    if (last) return last;
    if (Date.now() > deadline) throw new Error(`timed out waiting for ${what} (last: ${JSON.stringify(last)})`);
    await sleep(period_ms);
  }
}
