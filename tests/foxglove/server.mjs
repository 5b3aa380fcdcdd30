// Starts a real `marops serve` for the Foxglove tests: a free loopback port, a run folder of its own, /healthz polled
// until it answers. MAROPS_BIN names the binary (CTest sets it).
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const SOURCE_DIR = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

function free_port() {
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

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

export async function start_marops({ scenario, extra_args = [] } = {}) {
  const bin = process.env.MAROPS_BIN || path.join(SOURCE_DIR, 'build', 'server', 'marops');
  if (!fs.existsSync(bin)) throw new Error(`marops binary not found at ${bin} (set MAROPS_BIN)`);
  const port = await free_port();
  const runs = fs.mkdtempSync(path.join(os.tmpdir(), 'marops-foxglove-runs-'));
  const args = ['serve', ...(scenario ? [scenario] : []), '--port', String(port), '--runs', runs, ...extra_args];
  const child = spawn(bin, args, { cwd: SOURCE_DIR, stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  child.stdout.on('data', (d) => { output += d; });
  child.stderr.on('data', (d) => { output += d; });
  let exited = null;
  child.on('exit', (code, signal) => { exited = { code, signal }; });
  const deadline = Date.now() + 60000;
  for (;;) {
    if (exited) throw new Error(`marops serve exited (${JSON.stringify(exited)}):\n${output}`);
    try {
      if ((await fetch(`http://127.0.0.1:${port}/healthz`)).ok) break;
    } catch { /* not listening yet */ }
    if (Date.now() > deadline) { child.kill('SIGKILL'); throw new Error(`marops serve did not answer /healthz in 60 s:\n${output}`); }
    await sleep(100);
  }
  return {
    port,
    log: () => output,
    async stop() {
      if (!exited) {
        const done = new Promise((r) => child.once('exit', r));
        child.kill('SIGTERM');
        const timer = setTimeout(() => child.kill('SIGKILL'), 5000);
        await done;
        clearTimeout(timer);
      }
      fs.rmSync(runs, { recursive: true, force: true });
    },
  };
}
