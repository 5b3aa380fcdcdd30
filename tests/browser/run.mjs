// Entry point of the CTest test `browser_panel`: exits 77 (CTest SKIP_RETURN_CODE) when chromium is missing, builds
// the web client when web_client/dist is missing or older than its sources (npm ci first when node_modules is
// missing), then runs the browser and unit tests with node's own test runner and returns its exit code.
//   node tests/browser/run.mjs            (MAROPS_BIN=path/to/marops; default build/server/marops)
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const WEB = path.resolve(HERE, '..', '..', 'web_client');
const CHROMIUM = process.env.MAROPS_CHROMIUM || '/usr/bin/chromium';
const SKIP = 77;

if (!fs.existsSync(CHROMIUM)) {
  console.log(`SKIP: ${CHROMIUM} not found (install Debian's chromium package)`);
  process.exit(SKIP);
}

function newest_mtime(p) {
  const st = fs.statSync(p);
  if (!st.isDirectory()) return st.mtimeMs;
  return Math.max(0, ...fs.readdirSync(p).map((f) => newest_mtime(path.join(p, f))));
}
function run(cmd, args, cwd) {
  const r = spawnSync(cmd, args, { cwd, stdio: 'inherit' });
  if (r.status !== 0) { console.error(`${cmd} ${args.join(' ')} failed in ${cwd}`); process.exit(r.status || 1); }
}

if (!fs.existsSync(path.join(WEB, 'node_modules', 'playwright-core'))) {
  run('npm', ['ci', '--no-audit', '--no-fund', '--loglevel=error'], WEB);
}
const sources = ['index.html', 'src', 'package.json', 'package-lock.json', 'vite.config.js'].map((f) => path.join(WEB, f));
const built = path.join(WEB, 'dist', 'index.html');
if (!fs.existsSync(built) || fs.statSync(built).mtimeMs < Math.max(...sources.map(newest_mtime))) {
  run('npm', ['run', '--silent', 'build'], WEB);
}

const tests = ['units.test.mjs', 'panel.test.mjs', 'scenarios.test.mjs'].map((f) => path.join(HERE, f)).filter(fs.existsSync);
const r = spawnSync(process.execPath, ['--test', '--test-concurrency=1', '--test-reporter=spec', ...tests], { stdio: 'inherit' });
process.exit(r.status ?? 1);
