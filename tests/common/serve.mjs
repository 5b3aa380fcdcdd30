// Shared by the Node tests (tests/browser, tests/foxglove): a free loopback port and a real `marops serve` child
// process with a run folder of its own, /healthz polled until it answers. Node built-ins only, so any test folder can
// import it whatever its own dependencies.
//   MAROPS_BIN names the binary (CTest sets it); else build/server/marops, else build-web/server/marops.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const SOURCE_DIR = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

export function marops_bin() {
  const given = process.env.MAROPS_BIN && path.resolve(process.env.MAROPS_BIN);
  const candidates = given ? [given]
    : [path.join(SOURCE_DIR, 'build', 'server', 'marops'), path.join(SOURCE_DIR, 'build-web', 'server', 'marops')];
  const found = candidates.find((p) => fs.existsSync(p));
  if (!found) throw new Error(`marops binary not found (set MAROPS_BIN); tried ${candidates.join(', ')}`);
  return found;
}

export function free_port() {
  return new Promise((resolve, reject) => {
    const probe = net.createServer();
    probe.unref();
    probe.on('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => resolve(port));
    });
  });
}

// Starts `marops serve [scenario] --port P --runs DIR ...extra_args` (scenario undefined: the server's default) and
// waits until /healthz answers. Returns {url, port, process, log(), stop()}; stop() ends it (SIGTERM, then SIGKILL
// after 5 s) and removes its run folder.
export async function start_marops({ scenario, extra_args = [], timeout_ms = 60000 } = {}) {
  const port = await free_port();
  const runs = fs.mkdtempSync(path.join(os.tmpdir(), 'marops-node-test-runs-'));
  const args = ['serve', ...(scenario ? [scenario] : []), '--port', String(port), '--runs', runs, ...extra_args];
  const child = spawn(marops_bin(), args, { cwd: SOURCE_DIR, stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  child.stdout.on('data', (d) => { output += d; });
  child.stderr.on('data', (d) => { output += d; });
  let exited = null;
  child.on('exit', (code, signal) => { exited = { code, signal }; });
  child.on('error', (e) => { exited = { error: e.message }; });
  const url = `http://127.0.0.1:${port}`;
  const remove_runs = () => fs.rmSync(runs, { recursive: true, force: true });
  const deadline = Date.now() + timeout_ms;
  for (;;) {
    if (exited) {
      remove_runs();
      throw new Error(`marops serve exited (${JSON.stringify(exited)}) before answering /healthz:\n${output}`);
    }
    try {
      if ((await fetch(`${url}/healthz`)).ok) break;
    } catch { /* not listening yet */ }
    if (Date.now() > deadline) {
      child.kill('SIGKILL');
      remove_runs();
      throw new Error(`marops serve did not answer /healthz in ${timeout_ms / 1000} s:\n${output}`);
    }
    await sleep(100);
  }
  return {
    url, port, process: child, log: () => output,
    async stop() {
      if (!exited) {
        const done = new Promise((r) => child.once('exit', r));
        child.kill('SIGTERM');
        const timer = setTimeout(() => child.kill('SIGKILL'), 5000);
        await done;
        clearTimeout(timer);
      }
      remove_runs();
    },
  };
}
