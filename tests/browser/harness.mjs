// Helpers of the browser tests: a free loopback port, a real `marops serve` child process, Debian's headless chromium
// through playwright-core, console-error collection and screenshots.
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const HERE = path.dirname(fileURLToPath(import.meta.url));
export const SOURCE_DIR = path.resolve(HERE, '..', '..');
export const WEB_DIR = path.join(SOURCE_DIR, 'web_client');
export const CHROMIUM = process.env.MAROPS_CHROMIUM || '/usr/bin/chromium';
export const ARTIFACTS = process.env.MAROPS_BROWSER_ARTIFACTS || path.join(HERE, 'artifacts');

// playwright-core is a dev dependency of the web client (no browser download: it drives Debian's chromium).
const require = createRequire(path.join(WEB_DIR, 'package.json'));
const { chromium } = require('playwright-core');

export function marops_bin() {
  const candidates = [process.env.MAROPS_BIN && path.resolve(process.env.MAROPS_BIN), path.join(SOURCE_DIR, 'build', 'server', 'marops'),
    path.join(SOURCE_DIR, 'build-web', 'server', 'marops')].filter(Boolean);
  const found = candidates.find((p) => fs.existsSync(p));
  if (!found || (process.env.MAROPS_BIN && found !== candidates[0])) throw new Error(`marops binary not found (set MAROPS_BIN); tried ${candidates.join(', ')}`);
  return found;
}

export function free_port() {
  return new Promise((resolve, reject) => {
    const server = net.createServer();
    server.unref();
    server.on('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// Starts `marops serve` on a free port with the given scenario (undefined: the server's default) and waits until
// /healthz answers. Returns {url, port, process, log(), stop()}.
export async function start_server({ scenario, extra_args = [] } = {}) {
  const port = await free_port();
  const runs = fs.mkdtempSync(path.join(os.tmpdir(), 'marops-browser-runs-'));
  const args = ['serve', ...(scenario ? [scenario] : []), '--port', String(port), '--web', path.join(WEB_DIR, 'dist'),
    '--runs', runs, ...extra_args];
  const child = spawn(marops_bin(), args, { cwd: SOURCE_DIR, stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  child.stdout.on('data', (d) => { output += d; });
  child.stderr.on('data', (d) => { output += d; });
  let exited = null;
  child.on('exit', (code, signal) => { exited = { code, signal }; });
  child.on('error', (e) => { exited = { error: e.message }; });
  const url = `http://127.0.0.1:${port}`;
  const deadline = Date.now() + 30000;
  for (;;) {
    if (exited) throw new Error(`marops serve exited (${JSON.stringify(exited)}) before answering /healthz:\n${output}`);
    try {
      const r = await fetch(`${url}/healthz`);
      if (r.ok) break;
    } catch (e) { /* not up yet */ }
    if (Date.now() > deadline) { child.kill('SIGKILL'); throw new Error(`marops serve did not answer /healthz in 30 s:\n${output}`); }
    await sleep(100);
  }
  return {
    url, port, process: child, log: () => output,
    async stop() {
      if (exited) return;
      const done = new Promise((r) => child.once('exit', r));
      child.kill('SIGTERM');
      const timer = setTimeout(() => child.kill('SIGKILL'), 5000);
      await done;
      clearTimeout(timer);
      fs.rmSync(runs, { recursive: true, force: true });
    },
  };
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
