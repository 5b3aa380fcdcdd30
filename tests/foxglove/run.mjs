// Entry point of the CTest test `foxglove_protocol`: installs this folder's locked dev dependencies when they are
// missing (npm ci: @foxglove/ws-protocol, @foxglove/schemas, ajv, ws), then runs every *.test.mjs here with node's
// test runner (the protocol, the layout docs/foxglove/marops-layout.json, the publication rate).
//   MAROPS_BIN=path/to/marops node tests/foxglove/run.mjs
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
if (!fs.existsSync(path.join(HERE, 'node_modules', '@foxglove', 'ws-protocol'))) {
  const r = spawnSync('npm', ['ci', '--no-audit', '--no-fund', '--loglevel=error'], { cwd: HERE, stdio: 'inherit' });
  if (r.status !== 0) { console.error('npm ci failed in tests/foxglove'); process.exit(r.status || 1); }
}
const tests = fs.readdirSync(HERE).filter((f) => f.endsWith('.test.mjs')).sort().map((f) => path.join(HERE, f));
const r = spawnSync(process.execPath, ['--test', '--test-concurrency=1', '--test-reporter=spec', ...tests], { stdio: 'inherit' });
process.exit(r.status ?? 1);
